#pragma once
/// The Levenshtein distance between two names, and the readers' "did you mean" hints ranked by it.
///
///     core::edit_distance("clen", "clean") == 1
///     core::did_you_mean("prsent", {"present", "near"}) == " (did you mean 'present'?)"

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace saphari::core {

inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The candidate nearest `wanted` within a third of its length (at least 2 edits), the first of equals; empty
/// when none is that near or the nearest is `wanted` itself (a hint must never repeat what was typed).
template <typename Range>
std::string nearest_name(std::string_view wanted, const Range& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, wanted.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    const std::string_view name(candidate);
    const std::size_t distance = edit_distance(name, wanted);
    if (distance > 0 && distance < best_distance) {
      best_distance = distance;
      best = std::string(name);
    }
  }
  return best;
}

/// " (did you mean 'x'?)" for the nearest candidate, or "" when none is near.
template <typename Range>
std::string did_you_mean(std::string_view wanted, const Range& candidates) {
  const std::string best = nearest_name(wanted, candidates);
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

}  // namespace saphari::core
