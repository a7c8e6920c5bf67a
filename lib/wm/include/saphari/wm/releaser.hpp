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

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "saphari/ltm/term.hpp"

namespace saphari::wm {

class Variables {
 public:
  void set(const std::string& name, double value) { values_[name] = value; }
  void erase(const std::string& name) { values_.erase(name); }
  std::optional<double> get(const std::string& name) const;
  /// True when the variable is known and non-zero.
  bool truth(const std::string& name) const;
  std::size_t size() const { return values_.size(); }

 private:
  std::unordered_map<std::string, double> values_;
};

struct Literal {
  enum class Test { Truth, Equal, Less, LessOrEqual, Greater, GreaterOrEqual };
  std::string variable;
  Test test = Test::Truth;
  double constant = 0;
  bool negated = false;  ///< `-v`: for a truth test, v is false or unknown; for a comparison, it fails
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
  bool holds(const Variables& wmv) const;
  const std::vector<Literal>& literals() const { return literals_; }
  /// `TRUE` for the empty conjunction, else the literals joined by `, `.
  std::string text() const;

 private:
  std::vector<Literal> literals_;
};

}  // namespace saphari::wm
