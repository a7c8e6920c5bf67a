#pragma once
/// Budgets for long-running work: wall time, memory and a stop request (SIGINT/SIGTERM), checked cheaply.
///
/// A search calls `budget.exhausted()` in its loop; the clock and the memory are looked at only every
/// `check_interval` calls, so the check costs a counter increment on the hot path.
///
///     core::Budget budget({.timeout_seconds = 20, .memory_bytes = 1 << 30});
///     while (!budget.exhausted()) expand_one_node();
///     if (budget.stop_reason() == core::StopReason::Timeout) ...

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace saphari::core {

enum class StopReason { None, Timeout, Memory, Interrupted };

/// "time limit", "memory limit", "interrupted" (none: "").
std::string_view describe(StopReason reason);

struct BudgetLimits {
  double timeout_seconds = 0;    ///< 0: no limit
  std::size_t memory_bytes = 0;  ///< resident memory; 0: no limit
};

class Budget {
 public:
  explicit Budget(BudgetLimits limits = {});
  /// True once a limit is reached or a stop was requested; stays true. Looks at the clock and the memory
  /// only every check_interval calls: for hot loops.
  bool exhausted();
  /// The same, looking at the clock and the memory now: for loops whose steps are long.
  bool exhausted_now();
  StopReason stop_reason() const noexcept { return reason_; }
  double elapsed_seconds() const;

 private:
  BudgetLimits limits_;
  std::chrono::steady_clock::time_point start_;
  std::uint32_t calls_until_check_ = 0;
  StopReason reason_ = StopReason::None;
};

/// Asks every Budget of the process to stop at its next check; safe to call from a signal handler.
void request_stop() noexcept;
/// Forgets a stop request (for a process that goes on with new work, and for tests).
void clear_stop_request() noexcept;
bool stop_requested() noexcept;
/// Installs SIGINT and SIGTERM handlers that call request_stop(): for work that stops at its next check and
/// writes what it reached. A second signal ends the process at once, as install_exit_signal_handlers does.
void install_stop_signal_handlers();
/// Installs SIGINT and SIGTERM handlers that end the process as the signal does, after removing the temporary
/// files of its uncommitted outputs (core::AtomicOutput): for work too short to stop part way.
void install_exit_signal_handlers();

}  // namespace saphari::core
