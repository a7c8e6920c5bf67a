#pragma once
// The portfolio's parts: the interface of its resumable searches, and the rule by which they make way for
// each other when their memory outgrows the limit.

#include <memory>
#include <string>
#include <vector>

#include "search_space.hpp"

namespace saphari::hatp::detail {

/// One search of the portfolio, resumable.
class Engine {
 public:
  virtual ~Engine() = default;
  virtual StepResult run(std::uint64_t nodes) = 0;
  virtual plan::Plan solution() const = 0;
  virtual const char* name() const = 0;
  /// Whether running out of nodes proves that no plan exists (no pruning that could lose plans).
  virtual bool complete() const = 0;
  /// What its own structures hold (see MemoryUse: counted, not measured, so that shedding an engine on it
  /// keeps the output deterministic, which the resident size would not).
  virtual MemoryUse memory_use() const = 0;
  /// The same search from its start (searches are deterministic: it will retrace the same nodes).
  virtual std::unique_ptr<Engine> restarted() const = 0;
};

/// Keeps the searches' counted memory (MemoryUse::peak, the most they hold while one of them grows) within
/// an allowance. Beyond it, the incomplete searches are dropped first, the largest first, so that the
/// complete one goes on (Transport 39 is solved by best first within 920 MiB, and was lost when it made way
/// for depth-first searches that never ended); each dropped one waits, as a fresh copy. When the complete
/// search alone outgrows the allowance, it is dropped and the waiting ones start again from scratch, which
/// costs their nodes once more but needs little memory (Entertainment 6 is solved by depth first after best
/// first has failed in 700 MiB). A search alone that outgrows it, with none waiting, means the limit is
/// reached: stopping then, on the counts, keeps the process within the limit, where a doubling vector would
/// have passed it.
class MemoryShedding {
 public:
  /// allowed_bytes: 0 for no limit.
  explicit MemoryShedding(std::size_t allowed_bytes) : allowed_(allowed_bytes) {}
  /// Drops or swaps engines until they fit, appending the names of those dropped to `shed`. False when a
  /// search alone does not fit (the engines are then left as they are).
  bool fit(std::vector<std::unique_ptr<Engine>>& engines, std::vector<std::string>& shed);

 private:
  std::size_t allowed_;
  std::vector<std::unique_ptr<Engine>> waiting_;  // dropped incomplete searches, from their start
};

}  // namespace saphari::hatp::detail
