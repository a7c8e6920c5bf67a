#pragma once
/// What every saphari tool does with its command line: the same number checks and the same one-line usage
/// errors. A tool parses with `usage::parse`; a wrong flag, a bad value or a missing argument is reported as
///
///     hatp-plan: error: unknown option '--verbsoe' (did you mean '--verbose'?); see hatp-plan --help
///
/// with exit status 31 (core::ExitCode::BadUsage), and --help or --version exit 0.

#include <CLI/CLI.hpp>
#include <optional>
#include <ostream>
#include <string_view>

namespace saphari::usage {

/// A real number >= 0 ("'abc' is not a number >= 0").
CLI::Validator non_negative_number();
/// A real number > 0.
CLI::Validator positive_number();
/// A whole number >= 0, written without sign or fraction: what an unsigned option takes.
CLI::Validator whole_number();
/// A whole number >= 1.
CLI::Validator positive_whole_number();

/// Parses argv into `app`. Returns nothing when the tool goes on, or the exit status it must end with: 0 after
/// --help or --version (printed to standard output), 31 after a usage error (one line on `err`).
std::optional<int> parse(CLI::App& app, int argc, char** argv, std::string_view tool, std::ostream& err);

}  // namespace saphari::usage
