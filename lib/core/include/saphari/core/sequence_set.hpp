#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace saphari::core {

/// Interns sequences of integers `prefix, values...` to dense ids from 0, each stored once in one arena, with
/// an open-addressing table. Grounding and lifted search key their tuples (a predicate or task and its
/// arguments) this way: a hash map keyed by vectors spent most of the time allocating and chasing nodes.
///
///     core::SequenceSet atoms;
///     auto [id, is_new] = atoms.insert(predicate, arguments.data(), arguments.size());
class SequenceSet {
 public:
  SequenceSet() : table_(1024, 0) {}

  // (id, whether it is new)
  std::pair<std::uint32_t, bool> insert(std::uint32_t prefix, const std::uint32_t* values, std::size_t count) {
    if ((size() + 1) * 4 > table_.size() * 3) grow();
    std::uint64_t hash = hash_of(prefix, values, count);
    std::size_t mask = table_.size() - 1;
    for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
      std::uint32_t slot = table_[i];
      if (slot == 0) {
        auto id = static_cast<std::uint32_t>(size());
        starts_.push_back(arena_.size());
        arena_.push_back(prefix);
        arena_.insert(arena_.end(), values, values + count);
        hashes_.push_back(hash);
        table_[i] = id + 1;
        return {id, true};
      }
      if (hashes_[slot - 1] == hash && equals(slot - 1, prefix, values, count)) return {slot - 1, false};
    }
  }

  std::optional<std::uint32_t> find(std::uint32_t prefix, const std::uint32_t* values, std::size_t count) const {
    std::uint64_t hash = hash_of(prefix, values, count);
    std::size_t mask = table_.size() - 1;
    for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
      std::uint32_t slot = table_[i];
      if (slot == 0) return std::nullopt;
      if (hashes_[slot - 1] == hash && equals(slot - 1, prefix, values, count)) return slot - 1;
    }
  }

  std::size_t size() const { return starts_.size(); }
  /// The prefix and values of sequence `id`.
  std::uint32_t prefix(std::uint32_t id) const { return arena_[starts_[id]]; }
  const std::uint32_t* values(std::uint32_t id) const { return arena_.data() + starts_[id] + 1; }
  std::size_t length(std::uint32_t id) const {
    return (id + 1 < starts_.size() ? starts_[id + 1] : arena_.size()) - starts_[id] - 1;
  }
  std::size_t memory_bytes() const {
    return arena_.capacity() * 4 + starts_.capacity() * sizeof(std::size_t) + hashes_.capacity() * 8 +
           table_.capacity() * 4;
  }

 private:
  static std::uint64_t hash_of(std::uint32_t prefix, const std::uint32_t* values, std::size_t count) {
    std::uint64_t hash = 0x9e3779b97f4a7c15ULL * (prefix + 1);
    for (std::size_t i = 0; i < count; ++i) {
      hash = (hash ^ values[i]) * 0xbf58476d1ce4e5b9ULL;
      hash ^= hash >> 31;
    }
    hash ^= count;
    hash *= 0x94d049bb133111ebULL;
    return hash ^ (hash >> 29);
  }

  bool equals(std::uint32_t id, std::uint32_t prefix, const std::uint32_t* values, std::size_t count) const {
    std::size_t start = starts_[id];
    std::size_t end = id + 1 < starts_.size() ? starts_[id + 1] : arena_.size();
    if (end - start != count + 1 || arena_[start] != prefix) return false;
    return std::equal(values, values + count, arena_.begin() + std::ptrdiff_t(start + 1));
  }

  void grow() {
    std::vector<std::uint32_t> old = std::move(table_);
    table_.assign(old.size() * 2, 0);
    std::size_t mask = table_.size() - 1;
    for (std::uint32_t slot : old) {
      if (slot == 0) continue;
      std::size_t i = hashes_[slot - 1] & mask;
      while (table_[i] != 0) i = (i + 1) & mask;
      table_[i] = slot;
    }
  }

  std::vector<std::uint32_t> arena_;
  std::vector<std::size_t> starts_;
  std::vector<std::uint64_t> hashes_;
  std::vector<std::uint32_t> table_;  // id + 1, 0 for an empty slot
};

}  // namespace saphari::core
