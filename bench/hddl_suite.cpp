// hddl-suite: runs hatp-plan on every HDDL benchmark problem, checks every plan with `hatp-plan --validate`, and
// prints one table row per domain (see bench/README.md).
//
// The planner runs as a child process, never as a library call, so that wall time and resident memory are those of
// the tool a user runs, and a planner that hangs or crashes cannot take the suite with it. This program links only fmt
// and CLI11 on purpose.

#include <fcntl.h>
#include <fmt/core.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The suite's exit statuses: the numbers of saphari::core::ExitCode, repeated here because this program links only
// fmt and CLI11. 128 + signal after SIGINT, SIGTERM or SIGHUP, as a shell reports it.
constexpr int exit_success = 0;
constexpr int exit_bad_input = 30;
constexpr int exit_bad_usage = 31;
constexpr int exit_internal_error = 40;

// hatp-plan's statuses that a benchmark run expects (man/hatp-plan.1).
constexpr int planner_success = 0;
constexpr int planner_no_result = 10;
constexpr int planner_limit_reached = 20;
constexpr int planner_bad_input = 30;

// exec failed in the child (the shell's number for "command not found or not executable").
constexpr int child_exec_failed = 127;

// The planner gets --timeout S; the suite kills its process group at S plus this, in case it does not stop itself.
constexpr double hard_kill_grace_seconds = 5.0;
// A planner that reports "limit reached" this much later than its --timeout is reported as late.
constexpr double late_stop_seconds = 1.0;

constexpr std::string_view feature_tests_name = "feature-tests";
constexpr std::string_view domain_file_name = "domain.hddl";
constexpr std::string_view domain_suffix = "-domain";

// A message from a child's log is cut to this many characters in the report.
constexpr std::size_t note_width = 200;

struct Options {
  std::string planner;
  std::string benchmarks;
  double timeout_seconds = 20;
  double memory_mib = 1024;  // the ceiling: no problem above 1 GiB
  std::vector<std::string> domains;
  std::string csv_path;
  std::string format = "ipc";
  unsigned jobs = 1;
  bool progress = false;
};

struct Problem {
  std::string domain;  ///< the domain folder's name
  std::string name;    ///< path below the domain folder, without ".hddl"
  fs::path domain_file;
  fs::path problem_file;
};

struct Domain {
  std::string name;
  bool feature_tests = false;  ///< reported after the IPC domains and left out of the total
  std::vector<Problem> problems;
};

/// Thrown when the benchmarks folder cannot be read (exit status 30).
struct UnreadableBenchmarks : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------------------------------------------------------
// Problem discovery

bool is_hddl(const fs::path& path) { return path.extension() == ".hddl"; }

bool ends_with_domain_suffix(const fs::path& path) { return path.stem().string().ends_with(domain_suffix); }

fs::path paired_domain_file(const fs::path& problem) {
  return problem.parent_path() / (problem.stem().string() + std::string(domain_suffix) + ".hddl");
}

bool is_file(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

std::vector<fs::path> sorted_entries(const fs::path& folder) {
  std::error_code error;
  fs::directory_iterator it(folder, error);
  if (error) throw UnreadableBenchmarks(fmt::format("cannot read {}: {}", folder.string(), error.message()));
  std::vector<fs::path> entries;
  for (fs::directory_iterator end; it != end; it.increment(error)) entries.push_back(it->path());
  if (error) throw UnreadableBenchmarks(fmt::format("cannot read {}: {}", folder.string(), error.message()));
  std::sort(entries.begin(), entries.end());
  return entries;
}

void warn_skipped(const fs::path& problem) {
  fmt::print(stderr, "hddl-suite: warning: {}: no domain file found; skipped\n", problem.string());
}

// feature-tests/ pairs X.hddl with X-domain.hddl; its plans/ folder holds reference plans, not problems.
void collect_feature_tests(const fs::path& folder, Domain& domain) {
  for (const fs::path& path : sorted_entries(folder)) {
    if (!is_file(path) || !is_hddl(path) || ends_with_domain_suffix(path)) continue;
    fs::path domain_file = paired_domain_file(path);
    if (!is_file(domain_file)) {
      warn_skipped(path);
      continue;
    }
    domain.problems.push_back({domain.name, path.stem().string(), domain_file, path});
  }
}

// An IPC domain folder: every .hddl file below it except domain files is a problem. Its domain is X-domain.hddl
// beside it (Entertainment) or the nearest domain.hddl from its folder up to the domain folder (Woodworking keeps
// ten problems in a subfolder that uses the parent's domain).
void collect_ipc_domain(const fs::path& root, const fs::path& folder, Domain& domain) {
  for (const fs::path& path : sorted_entries(folder)) {
    std::error_code error;
    if (path.filename().string().starts_with(".")) continue;
    if (fs::is_directory(path, error)) {
      collect_ipc_domain(root, path, domain);
      continue;
    }
    if (!is_file(path) || !is_hddl(path)) continue;
    if (path.filename() == domain_file_name || ends_with_domain_suffix(path)) continue;
    fs::path domain_file = paired_domain_file(path);
    for (fs::path up = folder; !is_file(domain_file); up = up.parent_path()) {
      domain_file = up / domain_file_name;
      if (up == root) break;
    }
    if (!is_file(domain_file)) {
      warn_skipped(path);
      continue;
    }
    fs::path name = path.lexically_relative(root);
    name.replace_extension();
    domain.problems.push_back({domain.name, name.generic_string(), domain_file, path});
  }
}

/// Every domain below root with at least one problem: IPC domains by name, then feature-tests.
std::vector<Domain> discover(const fs::path& root) {
  std::vector<Domain> domains;
  std::optional<Domain> feature_tests;
  for (const fs::path& path : sorted_entries(root)) {
    std::error_code error;
    std::string name = path.filename().string();
    if (name.starts_with(".") || !fs::is_directory(path, error)) continue;
    Domain domain{name, name == feature_tests_name, {}};
    if (domain.feature_tests) {
      collect_feature_tests(path, domain);
    } else {
      collect_ipc_domain(path, path, domain);
    }
    std::sort(domain.problems.begin(), domain.problems.end(),
              [](const Problem& a, const Problem& b) { return a.name < b.name; });
    if (domain.problems.empty()) continue;
    if (domain.feature_tests) {
      feature_tests = std::move(domain);
    } else {
      domains.push_back(std::move(domain));
    }
  }
  if (feature_tests) domains.push_back(std::move(*feature_tests));
  return domains;
}

// ---------------------------------------------------------------------------------------------------------------
// Child processes

/// A program to run with its standard output and error in log_path and standard input from /dev/null.
struct Command {
  std::vector<std::string> argv;
  fs::path log_path;
  double hard_limit_seconds = 0;  ///< kill the process group after this long; 0: never
};

/// How a child ended.
struct ChildExit {
  pid_t pid = 0;
  int status = 0;  ///< exit status, or minus the signal that ended it
  bool signalled = false;
  bool killed = false;  ///< the suite killed it at its hard limit
  double wall_seconds = 0;
  double max_rss_mib = 0;
};

/// The running children, each the leader of its own process group. Blocks SIGCHLD and the stop signals for as long
/// as it lives, so that waiting is one sigtimedwait with the nearest deadline as timeout: no polling, and a child's
/// wall time ends when it ends.
class ChildProcesses {
 public:
  ChildProcesses() {
    sigemptyset(&signals_);
    for (int signal : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&signals_, signal);
    sigprocmask(SIG_BLOCK, &signals_, &previous_mask_);
  }
  ChildProcesses(const ChildProcesses&) = delete;
  ChildProcesses& operator=(const ChildProcesses&) = delete;
  ~ChildProcesses() {
    kill_all();
    sigprocmask(SIG_SETMASK, &previous_mask_, nullptr);
  }

  /// Starts command; throws std::system_error when fork fails.
  pid_t start(const Command& command);

  /// Waits until a child ends. std::nullopt when a stop signal arrived: every child is then killed and reaped, and
  /// stop_signal() says which signal it was.
  std::optional<ChildExit> wait_any();

  std::size_t running() const { return running_.size(); }
  int stop_signal() const { return stop_signal_; }

 private:
  struct Running {
    Clock::time_point start;
    std::optional<Clock::time_point> deadline;
    bool killed = false;
  };

  void kill_all();

  std::map<pid_t, Running> running_;
  sigset_t signals_{};
  sigset_t previous_mask_{};
  int stop_signal_ = 0;
};

pid_t ChildProcesses::start(const Command& command) {
  // Everything the child needs is prepared before fork: between fork and exec only async-signal-safe calls.
  std::vector<char*> argv;
  for (const std::string& argument : command.argv) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  const std::string log = command.log_path.string();
  sigset_t no_signals;
  sigemptyset(&no_signals);

  Clock::time_point start = Clock::now();
  pid_t pid = fork();
  if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
  if (pid == 0) {
    setpgid(0, 0);
    int input = open("/dev/null", O_RDONLY);
    int output = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (input < 0 || output < 0 || dup2(input, STDIN_FILENO) < 0 || dup2(output, STDOUT_FILENO) < 0 ||
        dup2(output, STDERR_FILENO) < 0) {
      _exit(child_exec_failed);
    }
    if (input > STDERR_FILENO) close(input);
    if (output > STDERR_FILENO) close(output);
    sigprocmask(SIG_SETMASK, &no_signals, nullptr);  // a signal mask survives exec
    execv(argv[0], argv.data());
    constexpr std::string_view message = "hddl-suite: cannot execute the program\n";
    [[maybe_unused]] ssize_t written = write(STDERR_FILENO, message.data(), message.size());
    _exit(child_exec_failed);
  }
  setpgid(pid, pid);  // in the parent too, so that the group exists before any kill
  Running running{start, std::nullopt, false};
  if (command.hard_limit_seconds > 0) {
    running.deadline =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(command.hard_limit_seconds));
  }
  running_.emplace(pid, running);
  return pid;
}

std::optional<ChildExit> ChildProcesses::wait_any() {
  for (;;) {
    int status = 0;
    rusage usage{};
    pid_t pid = wait4(-1, &status, WNOHANG, &usage);
    Clock::time_point now = Clock::now();
    if (pid > 0) {
      auto found = running_.find(pid);
      if (found == running_.end()) continue;
      ChildExit exit;
      exit.pid = pid;
      exit.signalled = WIFSIGNALED(status);
      exit.status = exit.signalled ? -WTERMSIG(status) : WEXITSTATUS(status);
      // A child that ended by itself just as its deadline passed was not killed.
      exit.killed = found->second.killed && exit.signalled && WTERMSIG(status) == SIGKILL;
      exit.wall_seconds = std::chrono::duration<double>(now - found->second.start).count();
      exit.max_rss_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: KiB
      running_.erase(found);
      return exit;
    }
    if (pid < 0 && errno != EINTR) throw std::system_error(errno, std::generic_category(), "wait4");

    // Nobody has ended yet: kill the groups past their deadline (reaped on a later round), then sleep until a signal
    // or the nearest deadline.
    std::optional<Clock::time_point> next_deadline;
    for (auto& [child, running] : running_) {
      if (!running.deadline || running.killed) continue;
      if (*running.deadline <= now) {
        kill(-child, SIGKILL);
        running.killed = true;
      } else if (!next_deadline || *running.deadline < *next_deadline) {
        next_deadline = running.deadline;
      }
    }
    int signal = 0;
    if (next_deadline) {
      auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(*next_deadline - now).count();
      timespec timeout{static_cast<time_t>(left / 1'000'000'000), static_cast<long>(left % 1'000'000'000)};
      signal = sigtimedwait(&signals_, nullptr, &timeout);
    } else {
      signal = sigwaitinfo(&signals_, nullptr);
    }
    if (signal == SIGINT || signal == SIGTERM || signal == SIGHUP) {
      stop_signal_ = signal;
      kill_all();
      return std::nullopt;
    }
  }
}

void ChildProcesses::kill_all() {
  for (const auto& [child, running] : running_) kill(-child, SIGKILL);
  for (const auto& [child, running] : running_) {
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
  }
  running_.clear();
}

/// A fresh directory under $TMPDIR (or /tmp), removed with everything in it when this goes away.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = (fs::path(base != nullptr && *base != '\0' ? base : "/tmp") / "hddl-suite-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::system_error(errno, std::generic_category(), "cannot create a temporary directory " + pattern);
    }
    path_ = pattern;
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  ~TemporaryDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// ---------------------------------------------------------------------------------------------------------------
// Outcomes

enum class Status { Solved, NoPlan, Limit, BadInput, Crash, Error };

std::string_view status_name(Status status) {
  switch (status) {
    case Status::Solved: return "solved";
    case Status::NoPlan: return "no-plan";
    case Status::Limit: return "limit";
    case Status::BadInput: return "bad-input";
    case Status::Crash: return "crash";
    case Status::Error: return "error";
  }
  return "error";
}

enum class Validation { NotRun, Valid, Invalid };

struct Outcome {
  Status status = Status::Error;
  int exit_code = 0;    ///< the planner's exit status, or minus the signal that ended it
  bool killed = false;  ///< killed by the suite at the hard limit
  double wall_seconds = 0;
  double max_rss_mib = 0;
  std::optional<std::size_t> plan_length;
  Validation validation = Validation::NotRun;
  std::vector<std::string> notes;  ///< whatever was unexpected, for the report
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    std::size_t end = text.find('\n');
    lines.push_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

// The line of a child's log that explains it best: the first one with "error", else the last one.
std::string log_summary(const fs::path& log) {
  std::string text = read_text(log);
  std::string_view chosen;
  for (std::string_view line : lines_of(text)) {
    line = trim(line);
    if (line.empty()) continue;
    if (line.find("error") != std::string_view::npos) {
      chosen = line;
      break;
    }
    chosen = line;
  }
  if (chosen.empty()) return "(no output)";
  std::string summary(chosen.substr(0, note_width));
  if (chosen.size() > note_width) summary += "...";
  return summary;
}

/// The number of primitive actions in a plan file: the lines before `root` in the IPC block between `==>` and `<==`,
/// or the `action` lines of the native format. std::nullopt for JSON or when the block is missing.
std::optional<std::size_t> plan_length(const fs::path& plan, std::string_view format) {
  std::string text = read_text(plan);
  std::size_t actions = 0;
  if (format == "native") {
    for (std::string_view line : lines_of(text)) actions += trim(line).starts_with("action ") ? 1 : 0;
    return actions;
  }
  if (format != "ipc") return std::nullopt;
  bool inside = false;
  for (std::string_view line : lines_of(text)) {
    line = trim(line);
    if (!inside) {
      inside = line == "==>";
      continue;
    }
    if (line.starts_with("root") || line == "<==") return actions;
    if (!line.empty()) ++actions;
  }
  return std::nullopt;
}

std::string signal_text(int signal) {
  const char* name = strsignal(signal);
  return fmt::format("signal {} ({})", signal, name != nullptr ? name : "unknown");
}

Outcome planner_outcome(const ChildExit& exit, const fs::path& plan, const fs::path& log, const Options& options) {
  Outcome outcome;
  outcome.exit_code = exit.status;
  outcome.wall_seconds = exit.wall_seconds;
  outcome.max_rss_mib = exit.max_rss_mib;
  outcome.killed = exit.killed;
  if (exit.killed) {
    outcome.status = Status::Limit;
    outcome.notes.push_back(fmt::format("killed at the hard limit ({:g} s): the planner did not stop at --timeout {:g}",
                                        options.timeout_seconds + hard_kill_grace_seconds, options.timeout_seconds));
    return outcome;
  }
  if (exit.signalled) {
    outcome.status = Status::Crash;
    outcome.notes.push_back(fmt::format("ended by {}: {}", signal_text(-exit.status), log_summary(log)));
    return outcome;
  }
  switch (exit.status) {
    case planner_success:
      if (!is_file(plan)) {
        outcome.status = Status::Error;
        outcome.notes.push_back("exit 0 but no plan file was written");
      } else {
        outcome.status = Status::Solved;
        outcome.plan_length = plan_length(plan, options.format);
        if (!outcome.plan_length && options.format == "ipc") outcome.notes.push_back("the plan has no IPC block");
      }
      break;
    case planner_no_result:
      outcome.status = Status::NoPlan;
      outcome.notes.push_back("exit 10: the planner reports that no plan exists");
      break;
    case planner_limit_reached:
      outcome.status = Status::Limit;
      if (options.timeout_seconds > 0 && exit.wall_seconds > options.timeout_seconds + late_stop_seconds) {
        outcome.notes.push_back(fmt::format("exit 20 after {:.1f} s, {:.1f} s later than --timeout {:g}",
                                            exit.wall_seconds, exit.wall_seconds - options.timeout_seconds,
                                            options.timeout_seconds));
      }
      break;
    case planner_bad_input:
      outcome.status = Status::BadInput;
      outcome.notes.push_back(fmt::format("exit 30: {}", log_summary(log)));
      break;
    default:
      outcome.status = Status::Error;
      outcome.notes.push_back(fmt::format("exit {}: {}", exit.status, log_summary(log)));
      break;
  }
  return outcome;
}

void add_validation(Outcome& outcome, const ChildExit& exit, const fs::path& log, const fs::path& plan) {
  if (!exit.signalled && exit.status == planner_success) {
    outcome.validation = Validation::Valid;
    return;
  }
  outcome.validation = Validation::Invalid;
  if (exit.killed) {
    outcome.notes.push_back("validation killed at the hard limit");
  } else if (exit.signalled) {
    outcome.notes.push_back(fmt::format("validation ended by {}: {}", signal_text(-exit.status), log_summary(log)));
  } else {
    // The plan's temporary path means nothing once the suite has ended.
    std::string message = log_summary(log);
    const std::string plan_text = plan.string();
    if (std::size_t at = message.find(plan_text); at != std::string::npos)
      message.replace(at, plan_text.size(), "plan");
    outcome.notes.push_back(fmt::format("plan failed validation (exit {}): {}", exit.status, message));
  }
}

// ---------------------------------------------------------------------------------------------------------------
// The report

struct Summary {
  std::size_t problems = 0;
  std::size_t solved = 0;
  std::size_t validated = 0;
  std::vector<double> solved_seconds;
  std::vector<double> plan_lengths;
  double max_rss_mib = 0;
  bool any_rss = false;

  void add(const Outcome& outcome) {
    ++problems;
    max_rss_mib = std::max(max_rss_mib, outcome.max_rss_mib);
    any_rss = true;
    if (outcome.status != Status::Solved) return;
    ++solved;
    if (outcome.validation == Validation::Valid) ++validated;
    solved_seconds.push_back(outcome.wall_seconds);
    if (outcome.plan_length) plan_lengths.push_back(static_cast<double>(*outcome.plan_length));
  }
};

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : (values[middle - 1] + values[middle]) / 2;
}

std::optional<double> maximum(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return *std::max_element(values.begin(), values.end());
}

std::string seconds_cell(std::optional<double> seconds) {
  return seconds ? fmt::format("{:.3f}", *seconds) : std::string("-");
}

std::string length_cell(std::optional<double> length) {
  if (!length) return "-";
  return *length == static_cast<double>(static_cast<long long>(*length)) ? fmt::format("{:.0f}", *length)
                                                                         : fmt::format("{:.1f}", *length);
}

std::string share(std::size_t part, std::size_t whole) {
  return whole == 0 ? std::string("-")
                    : fmt::format("{:.1f}%", 100.0 * static_cast<double>(part) / static_cast<double>(whole));
}

std::vector<std::string> summary_row(std::string_view name, const Summary& summary) {
  return {std::string(name),
          std::to_string(summary.problems),
          std::to_string(summary.solved),
          std::to_string(summary.validated),
          share(summary.solved, summary.problems),
          seconds_cell(median(summary.solved_seconds)),
          seconds_cell(maximum(summary.solved_seconds)),
          length_cell(median(summary.plan_lengths)),
          length_cell(maximum(summary.plan_lengths)),
          summary.any_rss ? fmt::format("{:.1f}", summary.max_rss_mib) : std::string("-")};
}

// Rows of cells; an empty row is a rule. The first column is left-aligned, the others right-aligned.
void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
  }
  std::size_t total_width = 0;
  for (std::size_t width : widths) total_width += width + 2;
  for (const auto& row : rows) {
    if (row.empty()) {
      fmt::print("{}\n", std::string(total_width - 2, '-'));
      continue;
    }
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) line += "  ";
      line += i == 0 ? fmt::format("{:<{}}", row[i], widths[i]) : fmt::format("{:>{}}", row[i], widths[i]);
    }
    fmt::print("{}\n", trim(line));
  }
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string_view validation_name(Validation validation) {
  switch (validation) {
    case Validation::NotRun: return "";
    case Validation::Valid: return "yes";
    case Validation::Invalid: return "no";
  }
  return "";
}

// Written to a temporary file beside the target and renamed: never a partial CSV.
void write_csv(const fs::path& path, const std::vector<const Problem*>& problems,
               const std::vector<Outcome>& outcomes) {
  std::string text = "domain,problem,status,exit_code,wall_seconds,max_rss_mib,plan_length,validated\n";
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Outcome& outcome = outcomes[i];
    text +=
        fmt::format("{},{},{},{},{:.3f},{:.1f},{},{}\n", csv_field(problems[i]->domain), csv_field(problems[i]->name),
                    status_name(outcome.status), outcome.exit_code, outcome.wall_seconds, outcome.max_rss_mib,
                    outcome.plan_length ? std::to_string(*outcome.plan_length) : std::string(),
                    validation_name(outcome.validation));
  }
  fs::path temporary = path;
  temporary += fmt::format(".tmp.{}", getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", temporary.string()));
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary, error);
    throw std::runtime_error(fmt::format("cannot write {}", path.string()));
  }
}

std::string duration_text(double seconds) {
  auto whole = static_cast<long long>(seconds);
  if (whole < 60) return fmt::format("{:.1f} s", seconds);
  return fmt::format("{} min {} s", whole / 60, whole % 60);
}

// ---------------------------------------------------------------------------------------------------------------
// Configuration

std::optional<fs::path> planner_beside_this_program() {
  std::error_code error;
  fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  fs::path folder = self.parent_path();
  // Installed side by side, or in a build tree: build/bench/hddl-suite and build/apps/hatp-plan/hatp-plan.
  for (const fs::path& candidate : {folder / "hatp-plan", folder / ".." / "apps" / "hatp-plan" / "hatp-plan"}) {
    if (access(candidate.c_str(), X_OK) == 0) return candidate.lexically_normal();
  }
  return std::nullopt;
}

// ../shared/benchmarks/hddl from the repository root when the source tree is still where it was built, else from
// the current directory.
fs::path default_benchmarks() {
  fs::path relative = fs::path("..") / "shared" / "benchmarks" / "hddl";
#ifdef SAPHARI_SOURCE_DIR
  std::error_code error;
  fs::path root = SAPHARI_SOURCE_DIR;
  if (fs::is_directory(root, error)) return (root / relative).lexically_normal();
#endif
  return relative;
}

std::string planner_version(ChildProcesses& children, const std::string& planner, const fs::path& scratch) {
  Command command{{planner, "--version"}, scratch / "version.log", 30};
  children.start(command);
  std::optional<ChildExit> exit = children.wait_any();
  if (!exit || exit->signalled || exit->status != 0) return "version unknown";
  std::string version(trim(read_text(command.log_path)));
  return version.empty() ? std::string("version unknown") : version;
}

Command planner_command(const Options& options, const Problem& problem, const fs::path& plan, const fs::path& log) {
  return {{options.planner, problem.domain_file.string(), problem.problem_file.string(), "-o", plan.string(),
           "--format", options.format, "--timeout", fmt::format("{:g}", options.timeout_seconds), "--memory",
           fmt::format("{:g}", options.memory_mib), "-q"},
          log,
          options.timeout_seconds > 0 ? options.timeout_seconds + hard_kill_grace_seconds : 0};
}

Command validation_command(const Options& options, const Problem& problem, const fs::path& plan, const fs::path& log) {
  return {
      {options.planner, problem.domain_file.string(), problem.problem_file.string(), "--validate", plan.string(), "-q"},
      log,
      options.timeout_seconds > 0 ? options.timeout_seconds + hard_kill_grace_seconds : 0};
}

std::string progress_text(const Outcome& outcome) {
  std::string text(status_name(outcome.status));
  if (outcome.status == Status::Solved) {
    text += outcome.validation == Validation::Valid ? " (valid)" : " (NOT VALID)";
  } else if (outcome.killed) {
    text += " (killed)";
  } else if (outcome.exit_code != planner_success) {
    text += fmt::format(" (exit {})", outcome.exit_code);
  }
  return fmt::format("{} {:.3f} s", text, outcome.wall_seconds);
}

int run(Options options, bool benchmarks_given) {
  fs::path root = benchmarks_given ? fs::path(options.benchmarks) : default_benchmarks();
  std::error_code error;
  if (!benchmarks_given && !fs::exists(root, error)) {
    fmt::print("hddl-suite: no benchmarks: {} does not exist (../shared is absent); nothing to run\n", root.string());
    return exit_success;
  }
  if (!fs::is_directory(root, error)) {
    fmt::print(stderr, "hddl-suite: error: {} is not a readable folder\n", root.string());
    return exit_bad_input;
  }

  if (options.planner.empty()) {
    std::optional<fs::path> beside = planner_beside_this_program();
    if (!beside) {
      fmt::print(stderr, "hddl-suite: error: no hatp-plan beside this program; name one with --planner\n");
      return exit_bad_usage;
    }
    options.planner = beside->string();
  } else if (access(options.planner.c_str(), X_OK) != 0) {
    fmt::print(stderr, "hddl-suite: error: --planner {}: not an executable file\n", options.planner);
    return exit_bad_usage;
  }
  if (!options.csv_path.empty()) {
    fs::path folder = fs::path(options.csv_path).parent_path();
    if (!folder.empty() && !fs::is_directory(folder, error)) {
      fmt::print(stderr, "hddl-suite: error: --csv {}: no folder {}\n", options.csv_path, folder.string());
      return exit_bad_usage;
    }
  }

  std::vector<Domain> domains;
  try {
    domains = discover(root);
  } catch (const UnreadableBenchmarks& unreadable) {
    fmt::print(stderr, "hddl-suite: error: {}\n", unreadable.what());
    return exit_bad_input;
  }
  if (!options.domains.empty()) {
    for (const std::string& wanted : options.domains) {
      if (std::none_of(domains.begin(), domains.end(), [&](const Domain& d) { return d.name == wanted; })) {
        std::string known;
        for (const Domain& domain : domains) known += (known.empty() ? "" : ", ") + domain.name;
        fmt::print(stderr, "hddl-suite: error: --domain {}: no such domain in {} (known: {})\n", wanted, root.string(),
                   known);
        return exit_bad_usage;
      }
    }
    std::erase_if(domains, [&](const Domain& domain) {
      return std::find(options.domains.begin(), options.domains.end(), domain.name) == options.domains.end();
    });
  }
  std::vector<const Problem*> problems;
  for (const Domain& domain : domains) {
    for (const Problem& problem : domain.problems) problems.push_back(&problem);
  }
  if (problems.empty()) {
    fmt::print("hddl-suite: no problems found in {}; nothing to run\n", root.string());
    return exit_success;
  }

  TemporaryDirectory scratch;
  ChildProcesses children;
  const bool progress = options.progress || isatty(STDERR_FILENO) == 1;
  fmt::print("hddl-suite: {} ({}), {} problems in {}\n", options.planner,
             planner_version(children, options.planner, scratch.path()), problems.size(), root.string());
  if (children.stop_signal() != 0) return 128 + children.stop_signal();
  std::string time_limit = options.timeout_seconds > 0
                               ? fmt::format("{:g} s (killed at {:g} s)", options.timeout_seconds,
                                             options.timeout_seconds + hard_kill_grace_seconds)
                               : std::string("none");
  fmt::print("limits: --timeout {}, --memory {:g} MiB; --format {}; {} job{}\n\n", time_limit, options.memory_mib,
             options.format, options.jobs, options.jobs == 1 ? "" : "s");
  std::fflush(stdout);

  struct Job {
    std::size_t problem;
    bool validation;
  };
  auto plan_path = [&](std::size_t i) { return scratch.path() / fmt::format("{:04}.plan", i); };
  auto log_path = [&](std::size_t i, bool validation) {
    return scratch.path() / fmt::format("{:04}{}.log", i, validation ? ".validate" : "");
  };

  std::vector<Outcome> outcomes(problems.size());
  std::map<pid_t, Job> active;
  std::deque<Job> validations;
  std::size_t next = 0;
  std::size_t finished = 0;
  const std::size_t count_width = std::to_string(problems.size()).size();
  auto report_progress = [&](std::size_t i) {
    // The plan and the logs are read by now; a large domain's plans need not pile up.
    std::error_code ignored;
    for (const fs::path& done : {plan_path(i), log_path(i, false), log_path(i, true)}) fs::remove(done, ignored);
    ++finished;
    if (!progress) return;
    fmt::print(stderr, "[{:>{}}/{}] {}/{} {}\n", finished, count_width, problems.size(), problems[i]->domain,
               problems[i]->name, progress_text(outcomes[i]));
  };

  Clock::time_point started = Clock::now();
  while (next < problems.size() || !validations.empty() || children.running() > 0) {
    // A solved problem's validation goes first, so that a problem's plan file does not wait long.
    while (children.running() < options.jobs && (!validations.empty() || next < problems.size())) {
      Job job{next, false};
      if (!validations.empty()) {
        job = validations.front();
        validations.pop_front();
      } else {
        ++next;
      }
      const Problem& problem = *problems[job.problem];
      fs::path log = log_path(job.problem, job.validation);
      Command command = job.validation ? validation_command(options, problem, plan_path(job.problem), log)
                                       : planner_command(options, problem, plan_path(job.problem), log);
      active.emplace(children.start(command), job);
    }
    std::optional<ChildExit> exit = children.wait_any();
    if (!exit) {
      fmt::print(stderr, "hddl-suite: stopped by {} after {} of {} problems\n", signal_text(children.stop_signal()),
                 finished, problems.size());
      return 128 + children.stop_signal();
    }
    auto found = active.find(exit->pid);
    if (found == active.end()) continue;
    Job job = found->second;
    active.erase(found);
    Outcome& outcome = outcomes[job.problem];
    if (job.validation) {
      add_validation(outcome, *exit, log_path(job.problem, true), plan_path(job.problem));
      report_progress(job.problem);
      continue;
    }
    outcome = planner_outcome(*exit, plan_path(job.problem), log_path(job.problem, false), options);
    if (outcome.status == Status::Solved) {
      validations.push_back({job.problem, true});
    } else {
      report_progress(job.problem);
    }
  }
  double elapsed = std::chrono::duration<double>(Clock::now() - started).count();

  // The table: IPC domains, their total, then feature-tests.
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"domain", "problems", "solved", "valid", "share", "med s", "max s", "med len", "max len", "max MiB"});
  rows.emplace_back();
  Summary total;
  std::optional<std::vector<std::string>> feature_tests_row;
  std::size_t index = 0;
  for (const Domain& domain : domains) {
    Summary summary;
    for (std::size_t k = 0; k < domain.problems.size(); ++k, ++index) {
      summary.add(outcomes[index]);
      if (!domain.feature_tests) total.add(outcomes[index]);
    }
    if (domain.feature_tests) {
      feature_tests_row = summary_row(domain.name, summary);
    } else {
      rows.push_back(summary_row(domain.name, summary));
    }
  }
  if (total.problems > 0) {
    rows.emplace_back();
    rows.push_back(summary_row("total", total));
  }
  if (feature_tests_row) {
    if (total.problems > 0) rows.emplace_back();
    rows.push_back(*feature_tests_row);
  }
  print_table(rows);
  if (total.problems > 0) {
    fmt::print("\ntotal: {} of {} problems solved ({}), {} validated{}\n", total.solved, total.problems,
               share(total.solved, total.problems), total.validated,
               feature_tests_row ? "; feature-tests not counted" : "");
  }
  fmt::print("ran in {} with {} job{}\n", duration_text(elapsed), options.jobs, options.jobs == 1 ? "" : "s");

  std::vector<std::string> unexpected;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    for (const std::string& note : outcomes[i].notes) {
      unexpected.push_back(fmt::format("  {}/{}: {}", problems[i]->domain, problems[i]->name, note));
    }
  }
  if (unexpected.empty()) {
    fmt::print("\nnothing unexpected: every exit status was 0 or 20, every plan validated\n");
  } else {
    fmt::print("\nunexpected ({}):\n", unexpected.size());
    for (const std::string& line : unexpected) fmt::print("{}\n", line);
  }

  if (!options.csv_path.empty()) {
    try {
      write_csv(options.csv_path, problems, outcomes);
      fmt::print("\nCSV: {}\n", options.csv_path);
    } catch (const std::exception& failure) {
      fmt::print(stderr, "hddl-suite: error: {}\n", failure.what());
      return exit_bad_usage;
    }
  }
  return exit_success;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{
      "hddl-suite: runs hatp-plan on every HDDL benchmark problem, validates every plan, prints a table per domain "
      "(see bench/README.md)"};
  app.add_option("--planner", options.planner, "hatp-plan to run (default: the one built beside this program)");
  auto* benchmarks =
      app.add_option("--benchmarks", options.benchmarks,
                     "folder of domain folders (default: ../shared/benchmarks/hddl from the repository root)");
  app.add_option("--timeout", options.timeout_seconds,
                 "seconds per problem, passed to hatp-plan; killed 5 s later (0: no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--memory", options.memory_mib, "MiB per problem, passed to hatp-plan (0: no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--domain", options.domains, "run only this domain (repeatable)");
  app.add_option("--csv", options.csv_path, "also write one row per problem to this CSV file");
  app.add_option("--format", options.format, "plan format asked of hatp-plan")
      ->check(CLI::IsMember({"native", "json", "ipc"}))
      ->capture_default_str();
  app.add_option("-j,--jobs", options.jobs, "problems run in parallel")
      ->check(CLI::Range(1U, 1024U))
      ->capture_default_str();
  app.add_flag("--progress", options.progress, "print a line per problem to stderr even when it is not a terminal");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    int status = app.exit(error);
    return status == 0 ? exit_success : exit_bad_usage;
  }
  try {
    return run(options, benchmarks->count() > 0);
  } catch (const std::exception& failure) {
    fmt::print(stderr, "hddl-suite: internal error: {}\n", failure.what());
    return exit_internal_error;
  }
}
