#pragma once
/// Terms of the long-term memory, independent of Prolog.
///
/// A Term is what an LTM clause talks about: a schema instance (`gotoxy(1,2)`), a sub-schema name, a
/// releaser literal (`-red.present`, `gotoxy(1,2).arrived`, `"TRUE"`). The LTM is read in SWI-Prolog's
/// traditional mode, where `X.present` is the term '.'(X, present), the same cell as the list
/// `[X|present]`; to_text() therefore prints a '.'-chain that ends in `[]` as a list and any other one in
/// dot notation, which reads back as the same term.
///
///     ltm::Term instance = ltm::Term::compound("gotoColor", {ltm::Term::integer_term(1), ltm::Term::integer_term(2),
///                                                             ltm::Term::atom("red")});
///     instance.to_text();                 // "gotoColor(1,2,red)"
///     ltm::parse_term("gotoColor(1,2,red)") == instance;  // true
///
/// parse_term() reads the same syntax back (`take(bracket1)`, `goto(3,4)`, `-red.present`). Both know no
/// operator but the LTM's two (`.` xfy 500, prefix `-` fx 600): other compounds print and read in
/// canonical form, `<(d,1)`.
///
/// A list of n elements is n '.' cells, each nested in the tail of the one before. Copying, comparing and
/// destroying a Term walk such a chain of last arguments in a loop, never by recursion, so a list of 10^5
/// sub-schemata costs no stack: only the nesting of other arguments (an element, f(g(...))) is recursion, and
/// readers bound that (1000 levels).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace saphari::ltm {

struct Term {
  enum class Kind { Atom, Integer, Float, String, Variable, Compound };

  Kind kind = Kind::Atom;
  /// The atom, the functor of a compound, the text of a string (UTF-8), the name of a variable.
  std::string name;
  std::int64_t integer = 0;  ///< Kind::Integer only.
  double real = 0.0;         ///< Kind::Float only.
  std::vector<Term> args;    ///< Kind::Compound only, never empty.

  Term() = default;
  Term(const Term& other);
  Term(Term&&) noexcept = default;
  Term& operator=(const Term& other);
  Term& operator=(Term&&) noexcept = default;
  ~Term();

  static Term atom(std::string name);
  static Term integer_term(std::int64_t value);
  static Term float_term(double value);
  static Term string(std::string text);
  static Term variable(std::string name);
  /// A compound; with no arguments it is the atom `name`.
  static Term compound(std::string name, std::vector<Term> args);
  /// The list [e1, ..., en]: '.'(e1, '.'(..., '[]')) as in traditional mode.
  static Term list(std::vector<Term> elements);

  /// The elements when this is a proper list (`[]` gives an empty vector), nullopt otherwise.
  std::optional<std::vector<Term>> list_elements() const;
  bool is_atom(const std::string& atom_name) const { return kind == Kind::Atom && name == atom_name; }

  /// The term in the LTM's syntax: `gotoxy(1,2).arrived`, `-red.present`, `"TRUE"`, `'install-bracket'(b1,s1)`,
  /// `[explorexy(1,2),1,[-red.present]]`. Atoms are quoted when they would not read back as themselves.
  std::string to_text() const;

  friend bool operator==(const Term& x, const Term& y);
};

/// Reads one term in the LTM's syntax, optionally ended by `.`: atoms (plain, quoted, symbolic), integers,
/// floats, strings, variables, compounds, lists (`[a,b|T]`), `X.present` and `-X`. `source` names the
/// text in diagnostics. Throws core::InputError at the line and column of the first thing it cannot read.
Term parse_term(std::string_view text, const std::string& source = "<term>");

}  // namespace saphari::ltm
