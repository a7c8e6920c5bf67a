#pragma once
/// Interning: names become dense integer ids once, so that signatures `{id, args}` compare and hash cheaply.

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace saphari::core {

/// A dense id given by an Interner, from 0 in order of first appearance.
using Symbol = std::uint32_t;

class Interner {
 public:
  /// The id of name, creating it at the end when new.
  Symbol intern(std::string_view name);
  /// The id of name if it was interned.
  std::optional<Symbol> find(std::string_view name) const;
  /// The name as it was first interned. Precondition: symbol < size().
  std::string_view name(Symbol symbol) const { return names_[symbol]; }
  std::size_t size() const noexcept { return names_.size(); }

 private:
  std::deque<std::string> names_;  // a deque keeps the views in ids_ valid as it grows
  std::unordered_map<std::string_view, Symbol> ids_;
};

}  // namespace saphari::core
