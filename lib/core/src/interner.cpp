#include "saphari/core/interner.hpp"

namespace saphari::core {

Symbol Interner::intern(std::string_view name) {
  if (auto found = ids_.find(name); found != ids_.end()) return found->second;
  auto symbol = static_cast<Symbol>(names_.size());
  const std::string& stored = names_.emplace_back(name);
  ids_.emplace(stored, symbol);
  return symbol;
}

std::optional<Symbol> Interner::find(std::string_view name) const {
  if (auto found = ids_.find(name); found != ids_.end()) return found->second;
  return std::nullopt;
}

}  // namespace saphari::core
