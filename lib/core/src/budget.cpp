#include "saphari/core/budget.hpp"

#include <csignal>

#include "saphari/core/atomic_file.hpp"
#include "saphari/core/memory.hpp"

namespace saphari::core {
namespace {

volatile std::sig_atomic_t stop_flag = 0;

// Ends the process as the signal would, without the temporary files of its uncommitted outputs.
extern "C" void handle_exit_signal(int signal) {
  remove_uncommitted_outputs();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// The first signal asks the work to stop; a second one (the user insists) ends the process at once.
extern "C" void handle_stop_signal(int signal) {
  if (stop_flag != 0) handle_exit_signal(signal);
  stop_flag = 1;
}

// How many exhausted() calls pass between two looks at the clock and the memory.
constexpr std::uint32_t check_interval = 1024;

}  // namespace

std::string_view describe(StopReason reason) {
  switch (reason) {
    case StopReason::None: return "";
    case StopReason::Timeout: return "time limit";
    case StopReason::Memory: return "memory limit";
    case StopReason::Interrupted: return "interrupted";
  }
  return "";
}

Budget::Budget(BudgetLimits limits) : limits_(limits), start_(std::chrono::steady_clock::now()) {}

double Budget::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool Budget::exhausted() {
  if (reason_ != StopReason::None) return true;
  if (calls_until_check_ > 0) {
    --calls_until_check_;
    return false;
  }
  calls_until_check_ = check_interval;
  return exhausted_now();
}

bool Budget::exhausted_now() {
  if (stop_flag != 0) {
    reason_ = StopReason::Interrupted;
  } else if (limits_.timeout_seconds > 0 && elapsed_seconds() >= limits_.timeout_seconds) {
    reason_ = StopReason::Timeout;
  } else if (limits_.memory_bytes > 0 && current_rss_bytes() >= limits_.memory_bytes) {
    reason_ = StopReason::Memory;
  }
  return reason_ != StopReason::None;
}

void request_stop() noexcept { stop_flag = 1; }
void clear_stop_request() noexcept { stop_flag = 0; }
bool stop_requested() noexcept { return stop_flag != 0; }

void install_stop_signal_handlers() {
  std::signal(SIGINT, handle_stop_signal);
  std::signal(SIGTERM, handle_stop_signal);
}

void install_exit_signal_handlers() {
  std::signal(SIGINT, handle_exit_signal);
  std::signal(SIGTERM, handle_exit_signal);
}

}  // namespace saphari::core
