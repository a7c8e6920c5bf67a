#include "portfolio.hpp"

namespace saphari::hatp::detail {

bool MemoryShedding::fit(std::vector<std::unique_ptr<Engine>>& engines, std::vector<std::string>& shed) {
  if (allowed_ == 0) return true;
  for (;;) {
    MemoryUse total;
    for (const auto& engine : engines) total.add(engine->memory_use());
    if (total.peak() <= allowed_) return true;
    if (engines.size() == 1 && (!engines[0]->complete() || waiting_.empty())) return false;
    if (engines.size() == 1) {
      shed.push_back(engines[0]->name());
      engines = std::move(waiting_);
      waiting_.clear();
      continue;
    }
    auto sheds_before = [](const Engine& a, const Engine& b) {
      if (a.complete() != b.complete()) return !a.complete();
      return a.memory_use().held > b.memory_use().held;
    };
    std::size_t dropped = 0;
    for (std::size_t i = 1; i < engines.size(); ++i) {
      if (sheds_before(*engines[i], *engines[dropped])) dropped = i;
    }
    shed.push_back(engines[dropped]->name());
    if (!engines[dropped]->complete()) waiting_.push_back(engines[dropped]->restarted());
    engines.erase(engines.begin() + std::ptrdiff_t(dropped));
  }
}

}  // namespace saphari::hatp::detail
