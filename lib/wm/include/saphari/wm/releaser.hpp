#pragma once
/// Working-memory variables (WMV) and releasers (DESIGN §4).
///
/// The WMV map names (`hand.bracket1`, `dist(robot,human)`, `bracket1.present`) to numbers; situation
/// assessment and behaviours write them. A releaser is an AND of literals over them, written in the LTM as a
/// list: `v` holds when v is true (non-zero), `-v` when it is not, an unknown variable is false, comparisons
/// `==`, `<`, `<=`, `>`, `>=` hold against a constant, and the string "TRUE" always holds. A variable's name
/// is its term as the LTM prints it (`gotoxy(1,2).arrived`); a string such as "red.near" names the variable
/// it spells.
///
///     wm::Variables wmv;
///     wmv.set("red.present", 1);
///     wm::Releaser r = wm::Releaser::from_terms(sub_schema.releaser, "ltm.pl");
///     bool released = r.holds(wmv);

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "saphari/core/diagnostic.hpp"
#include "saphari/ltm/term.hpp"

namespace saphari::wm {

/// A slot of a Variables map: names are interned once, then read and written by index.
using VariableId = std::uint32_t;

class Variables {
 public:
  /// The slot of `name`, created unknown when it is new.
  VariableId intern(const std::string& name);
  void set(const std::string& name, double value) { set(intern(name), value); }
  /// Returns true when the value changed (an unknown variable becoming known counts).
  bool set(VariableId id, double value);
  void erase(const std::string& name);
  /// Makes the variable unknown again.
  void erase(VariableId id) { known_[id] = 0; }
  std::optional<double> get(const std::string& name) const;
  std::optional<double> get(VariableId id) const {
    return known_[id] ? std::optional<double>(values_[id]) : std::nullopt;
  }
  /// True when the variable is known and non-zero.
  bool truth(const std::string& name) const;
  bool truth(VariableId id) const { return known_[id] && values_[id] != 0; }
  const std::string& name(VariableId id) const { return names_[id]; }
  /// The number of slots (known or not): ids run from 0 to count() - 1.
  VariableId count() const { return static_cast<VariableId>(names_.size()); }
  /// The number of known variables.
  std::size_t size() const;

 private:
  std::unordered_map<std::string, VariableId> ids_;
  std::vector<std::string> names_;
  std::vector<double> values_;
  std::vector<char> known_;
};

struct Literal {
  enum class Test { Truth, Equal, Less, LessOrEqual, Greater, GreaterOrEqual };
  std::string variable;
  Test test = Test::Truth;
  double constant = 0;
  bool negated = false;  ///< `-v`: for a truth test, v is false or unknown; for a comparison, it fails
  /// The variable's slot once Releaser::bind() ran; unbound literals look the name up.
  std::optional<VariableId> id;
  bool holds(const Variables& wmv) const;
  /// As the LTM writes it: `red.present`, `-red.present`, `dist(robot,human)<1.5`.
  std::string text() const;
};

class Releaser {
 public:
  /// The releaser that always holds.
  Releaser() = default;
  /// From a sub-schema's releaser list (ltm::SubSchema::releaser). Throws core::InputError naming `source`
  /// for a term that is no literal (e.g. a number, or a comparison without a constant on its right).
  static Releaser from_terms(const std::vector<ltm::Term>& terms, const std::string& source);
  /// As above, with the diagnostic at `where` (the LTM clause) and `context` (e.g. "the schema of carry(c,b)")
  /// in its message.
  static Releaser from_terms(const std::vector<ltm::Term>& terms, const core::SourceLocation& where,
                             const std::string& context);
  bool holds(const Variables& wmv) const;
  /// Resolves the literals' variables to slots of `wmv` (interning them), so that holds(wmv) reads by index.
  void bind(Variables& wmv);
  const std::vector<Literal>& literals() const { return literals_; }
  /// `TRUE` for the empty conjunction, else the literals joined by `, `.
  std::string text() const;

 private:
  std::vector<Literal> literals_;
};

}  // namespace saphari::wm
