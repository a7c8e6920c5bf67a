#pragma once
/// SHA-256 (FIPS 180-4) of bytes and of files, as lowercase hex: traces name their inputs by it, so that a
/// trace says exactly which LTM, plan and world produced it.
///
///     core::sha256_hex("abc");  // "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"

#include <string>
#include <string_view>

namespace saphari::core {

std::string sha256_hex(std::string_view bytes);
/// Of a file's bytes; "-" is not allowed (standard input cannot be read twice). Throws InputError when the file
/// cannot be read.
std::string sha256_file_hex(const std::string& path);

}  // namespace saphari::core
