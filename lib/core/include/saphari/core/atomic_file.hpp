#pragma once
/// Output files that appear whole or not at all.
///
/// AtomicOutput writes into a temporary file beside the target and renames it over the target on commit(),
/// so a crash, a signal or an error never leaves a partial file. Without commit() the temporary file is
/// removed. The path "-" (or an empty path) means standard output, written directly; so is a target that exists
/// and is no regular file (/dev/null, a FIFO), which a rename would replace.
///
///     core::AtomicOutput out(options.output_path);
///     write_plan(out.stream(), plan);
///     out.commit();

#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace saphari::core {

/// The output could not be created or written (a directory that does not exist, a full disk, ...).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicOutput {
 public:
  /// Creates the temporary file at once, so that an unwritable target fails before any work is done.
  /// Throws OutputError.
  explicit AtomicOutput(std::string path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  std::ostream& stream();
  /// Flushes and renames the temporary file over the target. Throws OutputError.
  void commit();
  /// Commits with the first line written replaced by `line` (a header that announced more than was written:
  /// a run stopped early). False when the output is written in place (standard output, a device, a pipe): that
  /// one is committed as written, its first line unchanged. Throws OutputError.
  bool commit_with_first_line(const std::string& line);
  bool is_stdout() const noexcept { return to_stdout_; }
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  std::string temporary_path_;
  std::ofstream file_;
  bool to_stdout_ = false;
  bool direct_ = false;  // the target is a device or a pipe: written in place
  bool committed_ = false;
  int registration_ = -1;  // its slot among the temporary files a signal handler removes
};

/// Removes the temporary file of every AtomicOutput not yet committed. Async-signal-safe: for the handler of a
/// signal that ends the process, which runs no destructor (install_exit_signal_handlers in budget.hpp).
void remove_uncommitted_outputs() noexcept;

/// Reads a whole input file ("-" reads standard input). Throws InputError when it cannot be opened or
/// fails check_text.
std::string read_text_file(const std::string& path);

/// Throws InputError, at `file`'s line and column (counted in bytes), for the first NUL byte (a binary file is
/// never a saphari input) or the first bytes that are not UTF-8: names read from the text are written to JSON
/// plans and traces and to Prolog, which take only UTF-8.
void check_text(std::string_view text, const std::string& file);

}  // namespace saphari::core
