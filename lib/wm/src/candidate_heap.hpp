#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace saphari::wm {

// The released candidates for the robot, most emphasised first (ties: the earlier instance). A binary heap
// with lazy deletion: put() pushes a fresh entry and outdates the instance's older ones, which top() drops
// when they surface, so an update costs O(log n) and no allocation per node; the heap is rebuilt from the live
// entries when the outdated ones outnumber them.
class CandidateHeap {
 public:
  static constexpr std::uint32_t no_candidate = 0xffffffffu;

  void put(std::uint32_t instance, double e) {
    grow(instance);
    if (!present_[instance]) ++live_;
    present_[instance] = 1;
    emphasis_[instance] = e;
    heap_.push_back({e, instance, ++version_[instance]});
    std::push_heap(heap_.begin(), heap_.end(), less);
    if (heap_.size() > 4 * live_ + 64) rebuild();
  }
  void remove(std::uint32_t instance) {
    if (instance >= present_.size() || !present_[instance]) return;
    present_[instance] = 0;
    ++version_[instance];
    --live_;
  }
  bool empty() const { return live_ == 0; }
  std::uint32_t top() {
    while (!heap_.empty() && stale(heap_.front())) {
      std::pop_heap(heap_.begin(), heap_.end(), less);
      heap_.pop_back();
    }
    return heap_.empty() ? no_candidate : heap_.front().instance;
  }
  /// The live candidates, best first (for the trace and the oracle: O(n log n), never per cycle).
  std::vector<std::uint32_t> ordered() const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < present_.size(); ++i) {
      if (present_[i]) out.push_back(i);
    }
    std::sort(out.begin(), out.end(), [&](std::uint32_t a, std::uint32_t b) {
      return emphasis_[a] != emphasis_[b] ? emphasis_[a] > emphasis_[b] : a < b;
    });
    return out;
  }

 private:
  struct Entry {
    double e;
    std::uint32_t instance;
    std::uint64_t version;
  };
  static bool less(const Entry& a, const Entry& b) { return a.e != b.e ? a.e < b.e : a.instance > b.instance; }
  bool stale(const Entry& entry) const {
    return !present_[entry.instance] || entry.version != version_[entry.instance];
  }
  void grow(std::uint32_t instance) {
    if (instance < present_.size()) return;
    present_.resize(instance + 1, 0);
    version_.resize(instance + 1, 0);
    emphasis_.resize(instance + 1, 0);
  }
  void rebuild() {
    heap_.erase(std::remove_if(heap_.begin(), heap_.end(), [&](const Entry& e) { return stale(e); }), heap_.end());
    std::make_heap(heap_.begin(), heap_.end(), less);
  }
  std::vector<Entry> heap_;
  std::vector<char> present_;
  std::vector<std::uint64_t> version_;
  std::vector<double> emphasis_;
  std::size_t live_ = 0;
};

}  // namespace saphari::wm
