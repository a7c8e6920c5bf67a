#include "saphari/core/budget.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <csignal>
#include <cstdio>
#include <cstring>

namespace saphari::core {
namespace {

volatile std::sig_atomic_t stop_flag = 0;

extern "C" void handle_stop_signal(int) { stop_flag = 1; }

// Reads one "Name: N kB" field of /proc/self/status.
std::size_t read_status_kilobytes(const char* field) {
  std::FILE* status = std::fopen("/proc/self/status", "r");
  if (status == nullptr) return 0;
  char line[256];
  std::size_t kilobytes = 0;
  std::size_t length = std::strlen(field);
  while (std::fgets(line, sizeof line, status) != nullptr) {
    if (std::strncmp(line, field, length) == 0) {
      kilobytes = std::strtoull(line + length, nullptr, 10);
      break;
    }
  }
  std::fclose(status);
  return kilobytes * 1024;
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

std::size_t current_rss_bytes() { return read_status_kilobytes("VmRSS:"); }
std::size_t peak_rss_bytes() { return read_status_kilobytes("VmHWM:"); }

void release_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

void request_stop() noexcept { stop_flag = 1; }
void clear_stop_request() noexcept { stop_flag = 0; }
bool stop_requested() noexcept { return stop_flag != 0; }

void install_stop_signal_handlers() {
  std::signal(SIGINT, handle_stop_signal);
  std::signal(SIGTERM, handle_stop_signal);
}

}  // namespace saphari::core
