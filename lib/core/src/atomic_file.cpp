#include "saphari/core/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <sstream>
#include <vector>

#include "saphari/core/diagnostic.hpp"

namespace saphari::core {
namespace {

// The temporary files not yet committed, for a signal handler to remove: fixed storage, so that the handler
// reads no memory a half-done allocation could be changing. A tool has a few outputs at a time.
constexpr std::size_t max_registered = 16;
constexpr std::size_t max_path = 4096;
char registered_paths[max_registered][max_path];
volatile std::sig_atomic_t registered_in_use[max_registered];

int register_temporary(const std::string& path) {
  if (path.size() >= max_path) return -1;
  for (std::size_t i = 0; i < max_registered; ++i) {
    if (registered_in_use[i] == 0) {
      std::memcpy(registered_paths[i], path.c_str(), path.size() + 1);
      registered_in_use[i] = 1;
      return static_cast<int>(i);
    }
  }
  return -1;  // more outputs at once than slots: that one is only removed by its destructor
}

void unregister_temporary(int slot) {
  if (slot >= 0) registered_in_use[slot] = 0;
}

}  // namespace

void remove_uncommitted_outputs() noexcept {
  for (std::size_t i = 0; i < max_registered; ++i) {
    if (registered_in_use[i] != 0) ::unlink(registered_paths[i]);
  }
}

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)) {
  if (path_.empty() || path_ == "-") {
    to_stdout_ = true;
    return;
  }
  std::filesystem::path target(path_);
  // A device or a pipe (/dev/null, /dev/stdout, a FIFO) cannot be replaced by a rename, and must not be:
  // renaming over /dev/null as root turns the device into a plain file. Such a target is written directly.
  std::error_code status_error;
  std::filesystem::file_status status = std::filesystem::status(target, status_error);
  if (!status_error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (std::filesystem::is_directory(status)) throw OutputError("cannot write '" + path_ + "': it is a directory");
    direct_ = true;
    file_.open(path_, std::ios::binary);
    if (!file_) throw OutputError("cannot write '" + path_ + "'");
    return;
  }
  std::string pattern = (target.has_parent_path() ? target.parent_path().string() + "/" : std::string()) + "." +
                        target.filename().string() + ".tmp.XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  int fd = ::mkstemp(buffer.data());
  if (fd < 0) throw OutputError("cannot write '" + path_ + "': " + std::strerror(errno));
  // mkstemp creates the file 0600; an output should get the permissions any new file would get.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  temporary_path_ = buffer.data();
  registration_ = register_temporary(temporary_path_);
  file_.open(temporary_path_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    std::remove(temporary_path_.c_str());
    unregister_temporary(registration_);
    throw OutputError("cannot write '" + path_ + "'");
  }
}

AtomicOutput::~AtomicOutput() {
  if (!to_stdout_ && !direct_ && !committed_) {
    file_.close();
    std::remove(temporary_path_.c_str());
  }
  unregister_temporary(registration_);
}

std::ostream& AtomicOutput::stream() { return to_stdout_ ? std::cout : static_cast<std::ostream&>(file_); }

void AtomicOutput::commit() {
  if (to_stdout_) {
    std::cout.flush();
    if (!std::cout) throw OutputError("cannot write to standard output");
    committed_ = true;
    return;
  }
  file_.flush();
  bool written = static_cast<bool>(file_);
  file_.close();
  if (!written || file_.fail()) throw OutputError("cannot write '" + path_ + "' (disk full?)");
  if (direct_) {
    committed_ = true;
    return;
  }
  if (std::rename(temporary_path_.c_str(), path_.c_str()) != 0) {
    throw OutputError("cannot write '" + path_ + "': " + std::strerror(errno));
  }
  unregister_temporary(registration_);
  registration_ = -1;
  committed_ = true;
}

bool AtomicOutput::commit_with_first_line(const std::string& line) {
  if (to_stdout_ || direct_) {
    commit();
    return false;
  }
  file_.flush();
  const bool written = static_cast<bool>(file_);
  file_.close();
  if (!written || file_.fail()) throw OutputError("cannot write '" + path_ + "' (disk full?)");
  {
    AtomicOutput rewritten(path_);
    std::ifstream in(temporary_path_, std::ios::binary);
    std::string first;
    std::getline(in, first);
    rewritten.stream() << line << '\n';
    if (in.peek() != std::ifstream::traits_type::eof()) rewritten.stream() << in.rdbuf();
    rewritten.commit();
  }
  std::remove(temporary_path_.c_str());
  unregister_temporary(registration_);
  registration_ = -1;
  committed_ = true;
  return true;
}

namespace {

// The length of the UTF-8 character that starts text[i], 0 when the bytes there are not one (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_length(std::string_view text, std::size_t i) {
  auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  auto in = [](unsigned value, unsigned low, unsigned high) { return value >= low && value <= high; };
  unsigned b0 = byte(i);
  if (b0 < 0x80) return 1;
  if (in(b0, 0xC2, 0xDF)) return in(byte(i + 1), 0x80, 0xBF) ? 2 : 0;
  if (in(b0, 0xE0, 0xEF)) {
    unsigned low = b0 == 0xE0 ? 0xA0 : 0x80;   // overlong below U+0800
    unsigned high = b0 == 0xED ? 0x9F : 0xBF;  // surrogates U+D800..DFFF
    return in(byte(i + 1), low, high) && in(byte(i + 2), 0x80, 0xBF) ? 3 : 0;
  }
  if (in(b0, 0xF0, 0xF4)) {
    unsigned low = b0 == 0xF0 ? 0x90 : 0x80;   // overlong below U+10000
    unsigned high = b0 == 0xF4 ? 0x8F : 0xBF;  // above U+10FFFF
    return in(byte(i + 1), low, high) && in(byte(i + 2), 0x80, 0xBF) && in(byte(i + 3), 0x80, 0xBF) ? 4 : 0;
  }
  return 0;
}

}  // namespace

void check_text(std::string_view text, const std::string& file) {
  std::uint32_t line = 1;
  std::uint32_t column = 1;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '\0') throw InputError({file, line, column}, "binary file: NUL byte where text was expected");
    std::size_t length = utf8_length(text, i);
    if (length == 0) {
      throw InputError({file, line, column}, fmt::format("not UTF-8 text: byte 0x{:02x} where a character was expected",
                                                         static_cast<unsigned char>(text[i])));
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      column += static_cast<std::uint32_t>(length);
    }
    i += length;
  }
}

std::string read_text_file(const std::string& path) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  } else {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw InputError({path, 0, 0}, "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError({path, 0, 0}, std::string("cannot open file: ") + std::strerror(errno));
    std::ostringstream contents;
    contents << in.rdbuf();
    text = std::move(contents).str();
  }
  check_text(text, path);
  return text;
}

}  // namespace saphari::core
