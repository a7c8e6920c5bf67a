#include "saphari/ltm/term.hpp"

#include <gtest/gtest.h>

#include "saphari/core/diagnostic.hpp"

namespace saphari::ltm {
namespace {

Term a(const std::string& name) { return Term::atom(name); }
Term i(std::int64_t value) { return Term::integer_term(value); }
Term dot(Term left, Term right) { return Term::compound(".", {std::move(left), std::move(right)}); }

TEST(Term, PrintsCompoundsWithoutSpaces) { EXPECT_EQ(Term::compound("gotoxy", {i(1), i(2)}).to_text(), "gotoxy(1,2)"); }

TEST(Term, PrintsDotChainsInTheSeedsSyntax) {
  EXPECT_EQ(dot(Term::compound("gotoxy", {i(1), i(2)}), a("arrived")).to_text(), "gotoxy(1,2).arrived");
  EXPECT_EQ(dot(a("a"), dot(a("b"), a("c"))).to_text(), "a.b.c");
  EXPECT_EQ(Term::compound("-", {dot(a("red"), a("present"))}).to_text(), "-red.present");
}

TEST(Term, PrintsProperListsAsLists) {
  Term list = Term::list({Term::compound("explorexy", {i(1), i(2)}), i(1),
                          Term::list({Term::compound("-", {dot(a("red"), a("present"))})})});
  EXPECT_EQ(list.to_text(), "[explorexy(1,2),1,[-red.present]]");
  EXPECT_EQ(Term::list({}).to_text(), "[]");
  ASSERT_TRUE(list.list_elements());
  EXPECT_EQ(list.list_elements()->size(), 3u);
  EXPECT_FALSE(dot(a("red"), a("present")).list_elements());
}

TEST(Term, QuotesAtomsThatWouldNotReadBack) {
  EXPECT_EQ(Term::compound("install-bracket", {a("b1"), a("s1")}).to_text(), "'install-bracket'(b1,s1)");
  EXPECT_EQ(a("Red").to_text(), "'Red'");
  EXPECT_EQ(a("it's").to_text(), "'it\\'s'");
  EXPECT_EQ(a("\\==").to_text(), "\\==");
  EXPECT_EQ(a(".").to_text(), "'.'");
}

TEST(Term, PrintsStringsNumbersAndVariables) {
  EXPECT_EQ(Term::string("TRUE").to_text(), "\"TRUE\"");
  EXPECT_EQ(Term::string("say \"hi\"").to_text(), "\"say \\\"hi\\\"\"");
  EXPECT_EQ(i(-3).to_text(), "-3");
  EXPECT_EQ(Term::float_term(1.5).to_text(), "1.5");
  EXPECT_EQ(Term::float_term(2.0).to_text(), "2.0");
  EXPECT_EQ(Term::variable("X").to_text(), "X");
}

TEST(Term, BracketsOperandsThatWouldReadOtherwise) {
  EXPECT_EQ(Term::compound("-", {i(1)}).to_text(), "-(1)");
  EXPECT_EQ(Term::compound("-", {Term::compound("-", {a("a")})}).to_text(), "-(-a)");
  EXPECT_EQ(dot(Term::compound("-", {a("a")}), a("b")).to_text(), "(-a).b");
  EXPECT_EQ(dot(i(1), a("b")).to_text(), "(1).b");
}

TEST(Term, CompoundWithoutArgumentsIsAnAtom) { EXPECT_EQ(Term::compound("avoid", {}), a("avoid")); }

TEST(TermParser, ReadsInstanceTerms) {
  EXPECT_EQ(parse_term("take(bracket1)"), Term::compound("take", {a("bracket1")}));
  EXPECT_EQ(parse_term(" goto(3, 4). "), Term::compound("goto", {i(3), i(4)}));
  EXPECT_EQ(parse_term("'install-bracket'(b1,s1)"), Term::compound("install-bracket", {a("b1"), a("s1")}));
  EXPECT_EQ(
      parse_term("f(X, _, \"s\", 2.5, -7)"),
      Term::compound("f", {Term::variable("X"), Term::variable("_"), Term::string("s"), Term::float_term(2.5), i(-7)}));
}

TEST(TermParser, ReadsTheSeedsOperators) {
  EXPECT_EQ(parse_term("-red.present"), Term::compound("-", {dot(a("red"), a("present"))}));
  EXPECT_EQ(parse_term("gotoxy(X,Y).arrived"),
            dot(Term::compound("gotoxy", {Term::variable("X"), Term::variable("Y")}), a("arrived")));
  EXPECT_EQ(parse_term("a.b.c"), dot(a("a"), dot(a("b"), a("c"))));
  EXPECT_EQ(parse_term("[a,b|T]"), dot(a("a"), dot(a("b"), Term::variable("T"))));
}

TEST(TermParser, ReadsBackWhatToTextWrites) {
  for (const char* text : {"[explorexy(1,2),1,[-red.present]]", "'it\\'s'(\"TRUE\")", "-(1)", "-(-a)", "(-a).b",
                           "(1).b", "[]", "f([],'[]x',\\==)", "1.5e+20"}) {
    EXPECT_EQ(parse_term(text).to_text(), text);
  }
}

TEST(TermParser, ReportsTheColumnOfWhatItCannotRead) {
  auto error_of = [](const char* text) {
    try {
      parse_term(text, "cli");
    } catch (const core::InputError& error) {
      return core::format(error.diagnostic());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error_of("take(bracket1"), "cli:1:14: error: expected ',' or ')'");
  EXPECT_EQ(error_of("take(a) b"), "cli:1:9: error: unexpected text after the term");
  EXPECT_EQ(error_of("'open"), "cli:1:1: error: unterminated quoted text");
  // Found by fuzz/ltm_term_fuzz.cpp: read as infinity, it printed as 1.0Inf, which did not read back.
  EXPECT_EQ(error_of("f(1e999)"), "cli:1:3: error: number out of range");
  EXPECT_EQ(error_of("-1.5e400"), "cli:1:2: error: number out of range");
}

// The reader, to_text(), == and the destructor all recurse, one frame per level: 10^5 levels overflowed the stack.
// Found by fuzz/ltm_term_fuzz.cpp: `..... .......` is '.'('.....', '......'), printed as twelve dots, which read
// back as one atom.
TEST(Term, BracketsSymbolAtomsBesideADot) {
  Term term = Term::compound(".", {a("....."), a("......")});
  EXPECT_EQ(term.to_text(), "(.....).(......)");
  EXPECT_EQ(parse_term(term.to_text()), term);
  EXPECT_EQ(parse_term("..... ......."), term);
  Term minus = Term::compound(".", {a("a"), a("-")});
  EXPECT_EQ(parse_term(minus.to_text()), minus);
}

// Found by fuzz/ltm_term_fuzz.cpp: the atom '{}' printed bare, which parse_term() does not read.
TEST(Term, QuotesTheCurlyAtom) {
  Term term = Term::compound("op", {i(500), a("xfy"), a("{}")});
  EXPECT_EQ(term.to_text(), "op(500,xfy,'{}')");
  EXPECT_EQ(parse_term(term.to_text()), term);
}

// Found by fuzz/ltm_term_fuzz.cpp: -((5).p) printed as `-(5).p`, which reads as '.'(-(5), p).
TEST(Term, SpacesAPrefixMinusFromABracketedOperand) {
  Term term = Term::compound("-", {Term::compound(".", {i(5), a("p")})});
  EXPECT_EQ(term.to_text(), "- (5).p");
  EXPECT_EQ(parse_term(term.to_text()), term);
}

TEST(TermParser, RefusesNestingDeeperThanAThousandLevels) {
  auto error_of = [](const std::string& text) {
    try {
      parse_term(text, "cli");
    } catch (const core::InputError& error) {
      return core::format(error.diagnostic());
    }
    return std::string("(no error)");
  };
  const int deep = 100'000;
  EXPECT_EQ(error_of(std::string(deep, '(') + "a" + std::string(deep, ')')),
            "cli:1:1001: error: nesting deeper than 1000 levels");
  std::string calls;
  for (int k = 0; k < deep; ++k) calls += "f(";
  EXPECT_EQ(error_of(calls + "a"), "cli:1:2001: error: nesting deeper than 1000 levels");
  std::string dots;
  for (int k = 0; k < deep; ++k) dots += "a.";
  EXPECT_EQ(error_of(dots + "a"), "cli:1:2001: error: nesting deeper than 1000 levels");
  EXPECT_EQ(error_of(std::string(deep, '[') + std::string(deep, ']')),
            "cli:1:1001: error: nesting deeper than 1000 levels");
}

// A list's cells are nested in their tails, but its elements are siblings: only their own nesting counts.
TEST(TermParser, ReadsAListOfAHundredThousandElements) {
  std::string list = "[a";
  for (int k = 1; k < 100'000; ++k) list += ",f(a)";
  EXPECT_EQ(parse_term(list + "]").list_elements()->size(), 100'000u);
}

TEST(Term, CopiesComparesPrintsAndDestroysAListOfAMillionElementsWithoutDeepRecursion) {
  std::vector<Term> elements(1'000'000, Term::compound("f", {a("x")}));
  Term list = Term::list(std::move(elements));
  Term copy = list;
  EXPECT_EQ(copy, list);
  copy.args[0] = a("y");
  EXPECT_NE(copy, list);
  Term chain = a("end");
  for (int k = 0; k < 1'000'000; ++k) {
    std::vector<Term> cell;
    cell.push_back(a("x"));
    cell.push_back(std::move(chain));
    chain = Term::compound(".", std::move(cell));
  }
  EXPECT_EQ(chain.to_text().size(), 2'000'003u);  // x.x. ... .end
}

}  // namespace
}  // namespace saphari::ltm
