#include "saphari/ltm/memory.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "saphari/core/diagnostic.hpp"
#include "saphari/core/memory.hpp"
#include "test_paths.hpp"

namespace saphari::ltm {
namespace {

const std::string figure12 = "domains/pick-carry-place/seed-figure12.pl";

Term a(const std::string& name) { return Term::atom(name); }
Term i(std::int64_t value) { return Term::integer_term(value); }

// A sub-schema as the seed writes it: [Name,Emphasis,Releaser].
std::string text_of(const SubSchema& sub) {
  Term emphasis = sub.emphasis == static_cast<double>(static_cast<std::int64_t>(sub.emphasis))
                      ? i(static_cast<std::int64_t>(sub.emphasis))
                      : Term::float_term(sub.emphasis);
  return Term::list({sub.schema, emphasis, Term::list(sub.releaser)}).to_text();
}

std::vector<std::string> texts_of(const std::vector<SubSchema>& subs) {
  std::vector<std::string> texts;
  for (const SubSchema& sub : subs) texts.push_back(text_of(sub));
  return texts;
}

// The diagnostic that `action` throws, as printed.
template <typename Action>
std::string error_of(Action action) {
  try {
    action();
  } catch (const core::InputError& error) {
    return core::format(error.diagnostic());
  }
  return "(no error)";
}

Memory figure12_memory() {
  Memory memory;
  memory.load_file(figure12);
  return memory;
}

TEST(Memory, LoadsFigure12AsWritten) { EXPECT_NO_THROW(figure12_memory()); }

TEST(Memory, SearchColorGivesThreeSubSchemataWithTheColourInTheirReleaserStrings) {
  Memory memory = figure12_memory();
  auto alternatives = memory.schemata(Term::compound("searchColor", {a("red")}));
  ASSERT_EQ(alternatives.size(), 1u);
  EXPECT_EQ(texts_of(alternatives[0]),
            (std::vector<std::string>{"[avoid,1,[\"red.near\"]]", "[wander,1,[\"red.present\"]]",
                                      "[reachColor(red),1,[\"red.present\"]]"}));
  EXPECT_EQ(alternatives[0][2].releaser, (std::vector<Term>{Term::string("red.present")}));
}

TEST(Memory, GotoColorBindsTheDottedReleasersTerms) {
  Memory memory = figure12_memory();
  auto alternatives = memory.schemata(Term::compound("gotoColor", {i(1), i(2), a("red")}));
  ASSERT_EQ(alternatives.size(), 1u);
  EXPECT_EQ(texts_of(alternatives[0]),
            (std::vector<std::string>{"[explorexy(1,2),1,[-red.present]]", "[followColor(red),1,[red.present]]"}));
  const SubSchema& explore = alternatives[0][0];
  EXPECT_EQ(explore.schema, Term::compound("explorexy", {i(1), i(2)}));
  EXPECT_EQ(explore.emphasis, 1.0);
  EXPECT_EQ(explore.releaser,
            (std::vector<Term>{Term::compound("-", {Term::compound(".", {a("red"), a("present")})})}));
}

TEST(Memory, ExploreXyReleasesWanderOnArrival) {
  Memory memory = figure12_memory();
  auto alternatives = memory.schemata(Term::compound("explorexy", {i(3), i(4)}));
  ASSERT_EQ(alternatives.size(), 1u);
  EXPECT_EQ(texts_of(alternatives[0]), (std::vector<std::string>{"[avoid,1,[\"TRUE\"]]", "[gotoxy(3,4),1,[\"TRUE\"]]",
                                                                 "[wander,1,[gotoxy(3,4).arrived]]"}));
}

TEST(Memory, AliveListsItsFiveStreams) {
  Memory memory = figure12_memory();
  auto alternatives = memory.schemata(a("alive"));
  ASSERT_EQ(alternatives.size(), 1u);
  ASSERT_EQ(alternatives[0].size(), 5u);
  EXPECT_EQ(alternatives[0][4].schema, a("requestStream"));
}

TEST(Memory, UnknownInstanceHasNoSchema) {
  Memory memory = figure12_memory();
  EXPECT_TRUE(memory.schemata(a("dance")).empty());
  EXPECT_FALSE(memory.goal(a("alive")));
  EXPECT_FALSE(memory.primitive(a("avoid")));
}

TEST(Memory, PickupBodyBindsTheColourFromAnotherFile) {
  Memory memory = figure12_memory();
  memory.load_file("tests/unit/ltm/data/colors.pl");
  auto alternatives = memory.schemata(Term::compound("pickup", {a("cube2")}));
  ASSERT_EQ(alternatives.size(), 1u);
  EXPECT_EQ(texts_of(alternatives[0]), (std::vector<std::string>{"[place(cube2,blue,knapsack),1,[\"TRUE\"]]"}));
}

TEST(Memory, UnboundInstanceVariablesKeepTheirNames) {
  Memory memory = figure12_memory();
  memory.load_file("tests/unit/ltm/data/colors.pl");
  auto alternatives = memory.schemata(Term::compound("pickup", {Term::variable("Obj")}));
  ASSERT_EQ(alternatives.size(), 2u);
  EXPECT_EQ(texts_of(alternatives[0]), (std::vector<std::string>{"[place(cube1,red,knapsack),1,[\"TRUE\"]]"}));
  auto gotos = memory.schemata(Term::compound("goto", {Term::variable("X"), Term::variable("Y")}));
  ASSERT_EQ(gotos.size(), 1u);
  EXPECT_EQ(gotos[0][1].schema.to_text(), "gotoxy(X,Y)");
}

TEST(Memory, UndefinedPredicateInABodyNamesTheClause) {
  Memory memory = figure12_memory();
  EXPECT_EQ(error_of([&] { memory.schemata(Term::compound("pickup", {a("cube1")})); }),
            figure12 + ":32:1: error: schema(pickup(cube1),_): unknown procedure: color/2");
}

TEST(Memory, ExceptionInABodyNamesTheClause) {
  Memory memory;
  memory.load_text(
      "% a schema whose body fails to compute\n\nschema(go(X), [[move(Y),1,[\"TRUE\"]]]) :-\n"
      "    Y is X + 1.\n",
      "arith.pl");
  EXPECT_EQ(texts_of(memory.schemata(Term::compound("go", {i(1)}))[0]),
            (std::vector<std::string>{"[move(2),1,[\"TRUE\"]]"}));
  EXPECT_EQ(error_of([&] { memory.schemata(Term::compound("go", {a("here")})); }),
            "arith.pl:3:1: error: schema(go(here),_): is/2: Arithmetic: `here/0' is not a function");
}

TEST(Memory, ReportsTheLineAndColumnOfASyntaxError) {
  Memory memory;
  EXPECT_EQ(error_of([&] { memory.load_text("schema(a, []).\n  schema(b, [[c,1,[\"TRUE\"]]).\n", "bad.pl"); }),
            "bad.pl:2:28: error: syntax error: illegal start of term");
}

TEST(Memory, SeedsStrayBarIsASyntaxError) {
  Memory memory;
  EXPECT_EQ(error_of([&] {
              memory.load_text("schema(alive,[\n    [sonarStream,1,[\"TRUE\"]]]).|\nschema(goto(X,Y),[]).\n", "bar.pl");
            }),
            "bar.pl:2:31: error: syntax error: operand expected, unquoted comma or bar found");
}

TEST(Memory, AFileThatFailsToLoadLeavesNoClauses) {
  Memory memory;
  EXPECT_THROW(memory.load_text("schema(a, [[b,1,[\"TRUE\"]]]).\nschema(c, [.\n", "half.pl"), core::InputError);
  EXPECT_TRUE(memory.schemata(a("a")).empty());
}

TEST(Memory, ReportsAThrowingDirective) {
  Memory memory;
  EXPECT_EQ(error_of([&] { memory.load_text("a.\n\n   :- op(1201, xfx, foo).\n", "e.pl"); }),
            "e.pl:3:4: error: op/3: Domain error: `operator_priority' expected, found `1201'");
}

// A directive runs while the file loads: anything but a declaration could stop the process (halt/0), run a
// program (shell/1) or never end, so a sandboxed memory refuses it unrun, at the directive.
TEST(Memory, RefusesADirectiveThatIsNoDeclarationWithoutRunningIt) {
  Memory memory;
  const std::string allowed = " (a sandboxed LTM file may only declare op/3, dynamic/1 and discontiguous/1)";
  EXPECT_EQ(error_of([&] { memory.load_text("a.\n:- halt.\n", "d.pl"); }),
            "d.pl:2:1: error: directive not allowed: halt" + allowed);
  EXPECT_EQ(error_of([&] { memory.load_text("?- shell('touch ltm-ran-a-shell').\n", "d.pl"); }),
            "d.pl:1:1: error: directive not allowed: shell('touch ltm-ran-a-shell')" + allowed);
  EXPECT_FALSE(std::filesystem::exists("ltm-ran-a-shell"));
  EXPECT_EQ(error_of([&] { memory.load_text(":- repeat, fail.\n", "d.pl"); }),
            "d.pl:1:1: error: directive not allowed: repeat,fail" + allowed);
  EXPECT_EQ(error_of([&] { memory.load_text(":- use_module('/tmp/x.pl').\n", "d.pl"); }),
            "d.pl:1:1: error: directive not allowed: use_module('/tmp/x.pl')" + allowed);
  EXPECT_EQ(error_of([&] { memory.load_text(":- dynamic(user:foo/1).\n", "d.pl"); }),
            "d.pl:1:1: error: directive not allowed: dynamic user:foo/1 (a directive may not name a module)");
  EXPECT_EQ(error_of([&] { memory.load_text(":- use_module(library(lists)).\n", "d.pl"); }),
            "d.pl:1:1: error: directive not allowed: use_module(library(lists))" + allowed);
}

TEST(Memory, RunsTheDeclarationsALtmFileMayHold) {
  Memory memory;
  memory.load_text(
      ":- op(700, xfx, ===>).\n:- dynamic(seen/1).\n:- discontiguous(schema/2).\n"
      "schema(t, [[a,1,[\"TRUE\"]]]) :- X = (p ===> q), X \\== none, memberchk(a, [a]).\n",
      "decl.pl");
  EXPECT_EQ(memory.schemata(a("t")).size(), 1u);
}

// user:foo. would be asserted into the module user, and ltm_0:schema(...) into another memory's module.
TEST(Memory, AFilesOperatorsAreItsMemorysOwn) {
  Memory declaring;
  declaring.load_text(":- op(700, xfx, ===>).\ngoal(x, [p ===> q]).\n", "ops.pl");
  EXPECT_EQ(declaring.goal(a("x")), (std::vector<Term>{Term::compound("===>", {a("p"), a("q")})}));
  Memory other;
  EXPECT_EQ(error_of([&] { other.load_text("goal(y, [p ===> q]).\n", "plain.pl"); }).rfind("plain.pl:1:", 0), 0u);
}

TEST(Memory, AMemoryMadeAfterAnotherEndedSeesNoneOfItsClausesOrOperators) {
  for (int round = 0; round < 3; ++round) {
    {
      Memory first;
      first.load_text(":- op(700, xfx, ===>).\n:- dynamic(seen/1).\nschema(t, [[a,1,[\"TRUE\"]]]).\n", "first.pl");
      ASSERT_EQ(first.schemata(a("t")).size(), 1u);
    }
    Memory next;  // may reuse the first one's module
    EXPECT_TRUE(next.schemata(a("t")).empty());
    EXPECT_EQ(error_of([&] { next.load_text("goal(y, [p ===> q]).\n", "next.pl"); }).rfind("next.pl:1:", 0), 0u);
    next.load_text("schema(u, [[b,1,[\"TRUE\"]]]).\n", "next.pl");
    EXPECT_EQ(next.schemata(a("u")).size(), 1u);
  }
}

TEST(Memory, MemoriesMadeQueriedAndEndedOneAfterAnotherDoNotGrowTheProcess) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "under AddressSanitizer freed memory stays resident (its quarantine): the resident size says "
                  "nothing; LeakSanitizer checks the leaks there";
#endif
  // The engine's UTF-8 text buffers are released with each foreign frame, and an ended memory's module is
  // reused: without either, every memory that loaded a file and ran a query kept about 6 KB (50 MB here).
  auto make_query_and_end = [](int count) {
    for (int k = 0; k < count; ++k) {
      Memory memory;
      memory.load_text(":- dynamic(seen/1).\nschema(t(X), [[a(X),1,[\"X.near\"]]]).\nhelper(X) :- X > 1.\n", "m.pl");
      ASSERT_EQ(memory.schemata(Term::compound("t", {a("red")})).size(), 1u);
    }
  };
  make_query_and_end(500);  // the engine's own tables settle first
  const std::size_t before = core::current_rss_bytes();
  make_query_and_end(8000);
  const std::size_t after = core::current_rss_bytes();
  EXPECT_LT(after, before + (8u << 20)) << "grew by " << (after - before) << " bytes";
}

TEST(Memory, RefusesAClauseThatNamesAModule) {
  Memory memory;
  EXPECT_EQ(error_of([&] { memory.load_text("ok.\n user:term_expansion(a, b).\n", "q.pl"); }),
            "q.pl:2:2: error: a clause may not name a module: user:term_expansion(a,b)");
  EXPECT_EQ(error_of([&] { memory.load_text("ltm_0:schema(x, []) :- true.\n", "q.pl"); }),
            "q.pl:1:1: error: a clause may not name a module: ltm_0:schema(x,[])");
}

TEST(Memory, ReportsAMissingFile) {
  Memory memory;
  EXPECT_EQ(error_of([&] { memory.load_file("tests/unit/ltm/data/no-such-file.pl"); }),
            "tests/unit/ltm/data/no-such-file.pl: error: cannot open file: No such file or directory");
}

TEST(Memory, TwoMemoriesDoNotSeeEachOthersClauses) {
  Memory first = figure12_memory();
  Memory second = figure12_memory();
  Memory empty;
  second.load_text("schema(alive, [[idle,2,[\"TRUE\"]]]).\n", "more.pl");
  EXPECT_EQ(first.schemata(a("alive")).size(), 1u);
  EXPECT_EQ(second.schemata(a("alive")).size(), 2u);
  EXPECT_TRUE(empty.schemata(a("alive")).empty());
  EXPECT_EQ(second.schemata(a("alive"))[1][0].emphasis, 2.0);
}

TEST(Memory, AMovedMemoryKeepsItsClauses) {
  Memory first = figure12_memory();
  Memory second = std::move(first);
  EXPECT_EQ(second.schemata(a("alive")).size(), 1u);
  Memory third;
  third.load_text("schema(alive, [[idle,2,[\"TRUE\"]]]).\n", "more.pl");
  third = std::move(second);
  EXPECT_EQ(third.schemata(a("alive")).size(), 1u);
}

TEST(Memory, CutInABodyCommitsToItsClause) {
  Memory memory;
  memory.load_text("schema(t(X), [[first,1,[\"TRUE\"]]]) :- X > 0, !.\nschema(t(_), [[second,1,[\"TRUE\"]]]).\n",
                   "cut.pl");
  EXPECT_EQ(memory.schemata(Term::compound("t", {i(1)})).size(), 1u);
  EXPECT_EQ(memory.schemata(Term::compound("t", {i(0)})).size(), 1u);
  EXPECT_EQ(memory.schemata(Term::compound("t", {i(0)}))[0][0].schema, a("second"));
}

TEST(Memory, DirectivesAndHelperPredicatesRunInTheMemorysModule) {
  Memory memory(Trust::Trusted);  // use_module/1 is a trusted file's
  memory.load_text(
      ":- use_module(library(lists)).\n"
      "near_of(X, X.near).\n"
      "schema(tidy(Objs), [[take(O),1,[N]]]) :- member(O, Objs), near_of(O, N).\n",
      "helpers.pl");
  auto alternatives = memory.schemata(parse_term("tidy([cube1,cube2])"));
  ASSERT_EQ(alternatives.size(), 2u);
  EXPECT_EQ(texts_of(alternatives[1]), (std::vector<std::string>{"[take(cube2),1,[cube2.near]]"}));
}

// bench/wm-executive --behaviours 10000 loads one schema of 10,000 sub-schemata: a list's length is no nesting.
TEST(Memory, LoadsAndConvertsASchemaOfFiveThousandSubSchemata) {
  std::string text = "schema(many, [\n";
  for (int k = 0; k < 5000; ++k) {
    text += "  [gotoxy(" + std::to_string(k) + "," + std::to_string(k % 7) + "),1,[\"TRUE\"]]" +
            (k < 4999 ? ",\n" : "]).\n");
  }
  Memory memory;
  memory.load_text(text, "many.pl");
  auto alternatives = memory.schemata(a("many"));
  ASSERT_EQ(alternatives.size(), 1u);
  ASSERT_EQ(alternatives[0].size(), 5000u);
  EXPECT_EQ(text_of(alternatives[0][4999]), "[gotoxy(4999,1),1,[\"TRUE\"]]");
}

// SWI-Prolog's expand_term/2 walks a clause by recursion on its own stacks: a list of about 10^5 elements in a
// clause exhausts their 64 MB (a located error, "stack limit (64.0Mb) exceeded"). A list that no clause holds,
// find_all()'s solutions, may be longer.
TEST(Memory, AListsLengthIsNoNesting) {
  std::string text = "goal(t, [a";
  for (int k = 1; k < 20'000; ++k) text += ",f(a)";
  Memory memory;
  memory.load_text(text + "]).\n", "long.pl");
  auto goal = memory.goal(a("t"));
  ASSERT_TRUE(goal);
  EXPECT_EQ(goal->size(), 20'000u);
  memory.set_facts("seen", 1, std::vector<Term>(100'000, Term::compound("seen", {a("x")})));
  EXPECT_EQ(memory.find_all(parse_term("seen(X)")).size(), 100'000u);
}

// Lists are no nesting, but a term 10^5 levels deep is still refused, whether its brackets say so (checked in the
// text) or its operators do (checked in the term read).
TEST(Memory, RefusesATermAHundredThousandLevelsDeep) {
  const int deep = 100'000;
  std::string calls;
  for (int k = 0; k < deep; ++k) calls += "f(";
  Memory memory;
  EXPECT_EQ(error_of([&] { memory.load_text("a.\nb(" + calls + "x" + std::string(deep, ')') + ").\n", "deep.pl"); }),
            "deep.pl:2:2002: error: nesting deeper than 1000 levels");
  std::string lists(deep, '[');
  EXPECT_EQ(error_of([&] { memory.load_text("goal(t, " + lists + std::string(deep, ']') + ").\n", "deep.pl"); }),
            "deep.pl:1:1008: error: nesting deeper than 1000 levels");
  std::string sum = "b";
  for (int k = 0; k < deep; ++k) sum += "+b";
  EXPECT_EQ(error_of([&] { memory.load_text("a.\n\n  sum(" + sum + ").\n", "deep.pl"); }),
            "deep.pl:3:3: error: nesting deeper than 1000 levels");
  std::string body = "true";
  for (int k = 0; k < deep; ++k) body += ", true";
  EXPECT_EQ(error_of([&] { memory.load_text("schema(t, []) :- " + body + ".\n", "deep.pl"); }),
            "deep.pl:1:1: error: nesting deeper than 1000 levels");
}

TEST(Memory, GoalReturnsItsList) {
  Memory memory;
  memory.load_text("goal(take(O), [hand.O, -O.present]).\n", "goal.pl");
  auto goal = memory.goal(Term::compound("take", {a("bracket1")}));
  ASSERT_TRUE(goal);
  EXPECT_EQ(Term::list(*goal).to_text(), "[hand.bracket1,-bracket1.present]");
}

// SWI-Prolog 9.0.4's reader reads freed memory when the quote of a number is the byte at which its clause buffer
// grows (512 bytes, then 1024, ...); the sanitized build stops on it. Here a character code's quote is byte 512
// of its clause and a radix number's byte 1024 once the first is moved.
std::string clause_with_quotes_where_the_reader_grows(const std::string& code) {
  std::string text = "goal(x, [\n" + std::string(501, ' ') + code + ",\n";
  text += std::string(1023 - text.size() - 2, ' ') + "16'FF]).\n";
  return text;
}

TEST(Memory, ReadsNumbersWhoseQuoteFallsWhereTheReadersBufferGrows) {
  const std::string text = clause_with_quotes_where_the_reader_grows("0'a");
  ASSERT_EQ(text.find("0'a") + 1, 512u);
  ASSERT_EQ(text.find("16'FF") + 2, 1023u);  // 1024 once a space moves the first quote
  Memory memory;
  memory.load_text(text, "codes.pl");
  EXPECT_EQ(memory.goal(a("x")), (std::vector<Term>{i(97), i(255)}));
}

TEST(Memory, MovesAQuoteOffTheReadersBufferGrowthWithoutMovingAnotherOntoIt) {
  // One line break, then a code whose quote is byte 511 and one whose quote is byte 1024: a single space before
  // the line break would put the first on byte 512; two move both off.
  std::string text = "goal(x, [\n" + std::string(500, ' ') + "0'a, " + std::string(508, ' ') + "0'b]).\n";
  ASSERT_EQ(text.find("0'a") + 1, 511u);
  ASSERT_EQ(text.find("0'b") + 1, 1024u);
  Memory memory;
  memory.load_text(text, "codes.pl");
  EXPECT_EQ(memory.goal(a("x")), (std::vector<Term>{i(97), i(98)}));
}

TEST(Memory, CountsACommentsCharactersNotItsBytesWhereTheReadersBufferGrows) {
  // The reader keeps a comment's characters: after "% é" (é two bytes), byte 513 of the text is its 512.
  const std::string text = "goal(x, [ % \u00e9\n" + std::string(497, ' ') + "0'a]).\n";
  ASSERT_EQ(text.find("0'a") + 1, 513u);
  Memory memory;
  memory.load_text(text, "comment.pl");
  EXPECT_EQ(memory.goal(a("x")), (std::vector<Term>{i(97)}));
}

TEST(Memory, MovingAQuoteOffTheReadersBufferGrowthKeepsEveryColumn) {
  // The same syntax error after the numbers, at the same place, whether or not a quote had to be moved.
  std::string moved = clause_with_quotes_where_the_reader_grows("0'a");
  std::string unmoved = clause_with_quotes_where_the_reader_grows("97 ");
  moved.insert(moved.size() - 4, " )");
  unmoved.insert(unmoved.size() - 4, " )");
  Memory memory;
  const std::string error = error_of([&] { memory.load_text(moved, "codes.pl"); });
  EXPECT_NE(error.find("codes.pl:3:"), std::string::npos) << error;
  EXPECT_EQ(error, error_of([&] { memory.load_text(unmoved, "codes.pl"); }));
}

TEST(Memory, RefusesAOneLineClauseWhoseQuoteFallsWhereTheReadersBufferGrows) {
  const std::string text = "goal(x, [" + std::string(502, ' ') + "0'a]).\n";
  Memory memory;
  EXPECT_EQ(error_of([&] { memory.load_text(text, "line.pl"); }),
            "line.pl:1:513: error: SWI-Prolog 9.0.4's reader misreads a number whose quote follows exactly 512 bytes "
            "of its clause; break the clause's line anywhere before it");
  EXPECT_FALSE(memory.goal(a("x")));
}

TEST(Memory, MalformedSubSchemaNamesTheClause) {
  Memory memory;
  memory.load_text("\nschema(x, [[a,high,[\"TRUE\"]]]).\n", "m.pl");
  EXPECT_EQ(error_of([&] { memory.schemata(a("x")); }),
            "m.pl:2:1: error: schema(x,_): the emphasis of sub-schema 1 is not a number, in [[a,high,[\"TRUE\"]]]");
}

TEST(Memory, LoadsTheAirbusLtmThatHatpPlanWrites) {
  Memory memory;
  memory.load_file("tests/data/ltm/airbus.pl");
  auto alternatives = memory.schemata(Term::compound("install-bracket", {a("b1"), a("s1")}));
  ASSERT_EQ(alternatives.size(), 2u);
  EXPECT_TRUE(alternatives[0].empty());
  EXPECT_TRUE(memory.primitive(parse_term("clean(human,s1,slot1)")));
  EXPECT_FALSE(memory.primitive(parse_term("'install-bracket'(b1,s1)")));
  EXPECT_EQ(texts_of(alternatives[1]),
            (std::vector<std::string>{"['clean-slot'(s1),1,[\"TRUE\"]]", "['glue-slot'(s1),1,[\"TRUE\"]]",
                                      "['fix-bracket'(b1,s1),1,[\"TRUE\"]]"}));
}

TEST(Memory, FindsAMethodByItsNameWithoutRunningItsBody) {
  Memory memory;
  memory.load_text(
      ":- op(500, xfy, '.').\n"
      "method(by_hand, fetch(A, O), [[take(A, O, L), 1, [A.at(L)]]]) :- holds(at(O, L)).\n"
      "method(by_cart, fetch(A, O), [[push(A, O), 2, [\"TRUE\"]]]).\n"
      "schema(fetch(_, _), [[wait, 1, [\"TRUE\"]]]).\n",
      "m.pl");
  auto by_hand = memory.method_schemata("by_hand", parse_term("fetch(r1, cup)"));
  ASSERT_EQ(by_hand.size(), 1u) << "holds/1 is defined nowhere: the body must not run";
  EXPECT_EQ(texts_of(by_hand[0]), (std::vector<std::string>{"[take(r1,cup,_1),1,[r1.at(_1)]]"}));
  EXPECT_TRUE(memory.method_schemata("by_air", parse_term("fetch(r1, cup)")).empty());
  // schema/2 sees the methods too, first, bodies run (by_hand's throws here: holds/1 is unknown).
  EXPECT_THROW(memory.schemata(parse_term("fetch(r1, cup)")), core::InputError);
  memory.load_text("holds(at(cup, shelf)).\n", "state.pl");
  EXPECT_EQ(memory.schemata(parse_term("fetch(r1, cup)")).size(), 3u);
}

}  // namespace
}  // namespace saphari::ltm

namespace saphari::ltm {
namespace {

TEST(MemoryFacts, RulesReadTheFactsTheExecutiveSets) {
  Memory memory;
  memory.load_text(
      ":- op(500, xfy, '.').\n"
      "holds(visible(A)) :- wmv(A.present).\n"
      "holds(free(A)) :- object(A, agent), \\+ wmv(_.A).\n",
      "state.pl");
  memory.set_facts("wmv", 1, {parse_term("wmv(red.present)"), parse_term("wmv(blue.present)")});
  memory.set_facts("object", 2, {parse_term("object(robot1, agent)"), parse_term("object(human1, agent)")});
  EXPECT_EQ(memory.find_all(parse_term("holds(X)")),
            (std::vector<Term>{parse_term("holds(visible(red))"), parse_term("holds(visible(blue))"),
                               parse_term("holds(free(robot1))"), parse_term("holds(free(human1))")}));
  memory.set_facts("wmv", 1, {parse_term("wmv(red.robot1)")});
  EXPECT_EQ(memory.find_all(parse_term("holds(X)")), (std::vector<Term>{parse_term("holds(free(human1))")}))
      << "set_facts replaces the old facts";
  EXPECT_THROW(memory.set_facts("wmv", 1, {parse_term("object(a, b)")}), std::invalid_argument);
}

TEST(MemoryFacts, AnUndefinedPredicateInARuleIsAnInputErrorNamingIt) {
  Memory memory;
  memory.load_text("holds(x) :- nowhere(1).\n", "state.pl");
  try {
    memory.find_all(parse_term("holds(X)"));
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(e.diagnostic().message.find("nowhere/1"), std::string::npos) << e.diagnostic().message;
  }
}

}  // namespace
}  // namespace saphari::ltm

namespace saphari::ltm {
namespace {

// An LTM is Prolog: a clause body may run a program, stop the process or write files when a query runs it. A
// sandboxed memory checks each clause as it loads, with SWI-Prolog's library(sandbox), and refuses it at its
// first line, naming the predicate.
TEST(MemorySandbox, RefusesAClauseWhoseBodyCallsShellAtTheClauseNamingThePredicate) {
  Memory memory;
  EXPECT_EQ(error_of([&] {
              memory.load_text(
                  "schema(alive, [[a,1,[\"TRUE\"]]]).\n\n  schema(t, [[b,1,[\"TRUE\"]]]) :-\n"
                  "    X = 1, shell('touch ltm-sandbox-ran-a-shell'), X > 0.\n",
                  "s.pl");
            }),
            "s.pl:3:3: error: unsafe clause: it calls shell/1, which the LTM sandbox refuses (only a trusted LTM may)");
  EXPECT_FALSE(std::filesystem::exists("ltm-sandbox-ran-a-shell"));
  EXPECT_TRUE(memory.schemata(a("alive")).empty()) << "a file that fails to load leaves none of its clauses";
}

TEST(MemorySandbox, ChecksHelperPredicatesAndWhatTheyReachNotOnlySchemata) {
  Memory memory;
  EXPECT_EQ(error_of([&] { memory.load_text("p :- q.\nq :- halt.\n", "h.pl"); }),
            "h.pl:2:1: error: unsafe clause: it calls halt/0, which the LTM sandbox refuses (only a trusted LTM may)");
  EXPECT_EQ(error_of([&] { memory.load_text("p :- forall(member(X, [a]), assertz((X :- true))).\n", "h.pl"); }),
            "h.pl:1:1: error: unsafe clause: it calls assertz/1, which the LTM sandbox refuses (only a trusted LTM "
            "may)");
  EXPECT_EQ(error_of([&] { memory.load_text("p :- process_create(path(ls), [], []).\n", "h.pl"); }),
            "h.pl:1:1: error: unsafe clause: it calls process_create/3, which the LTM sandbox refuses (only a trusted "
            "LTM may)");
}

TEST(MemorySandbox, LetsABodyCallLibraryPredicatesAndTheFilesOwnEvenBeforeTheyAreDefined) {
  Memory memory;
  memory.load_text(
      "schema(tidy(Objs), [[take(O),1,[\"TRUE\"]]]) :- later(Objs, Sorted), member(O, Sorted).\n"
      "later(Objs, Sorted) :- msort(Objs, Sorted), \\+ seen(Sorted), findall(X, member(X, Sorted), _).\n"
      "seen(none).\n",
      "ok.pl");
  ASSERT_EQ(memory.schemata(parse_term("tidy([b,a])")).size(), 2u);
  EXPECT_EQ(memory.schemata(parse_term("tidy([b,a])"))[0][0].schema, Term::compound("take", {a("a")}));
}

TEST(MemorySandbox, RefusesAnUnsafeFindAllGoal) {
  Memory memory;
  EXPECT_EQ(
      error_of([&] { memory.find_all(parse_term("shell('true')")); }),
      "error: shell(true): unsafe goal: it calls shell/1, which the LTM sandbox refuses (only a trusted LTM may)");
  EXPECT_EQ(memory.find_all(parse_term("member(X, [a])")), (std::vector<Term>{parse_term("member(a,[a])")}));
  memory.load_text("believes(h, at(b, l)).\n", "b.pl");
  const Term defined = Term::compound("current_predicate", {Term::compound("/", {a("believes"), i(2)})});
  EXPECT_EQ(memory.find_all(defined).size(), 1u) << "as lib/wm asks it";
}

// The sandbox refuses these files (tests/bad-input/ltm): trusted, they load, their bodies run and their
// initialization goals run once the file is in.
TEST(MemorySandbox, ATrustedMemoryLoadsWhatTheSandboxRefusesAndRunsIt) {
  Memory memory(Trust::Trusted);
  memory.load_file("tests/bad-input/ltm/unsafe-body-shell.pl");
  memory.load_file("tests/bad-input/ltm/unsafe-body-call-of-a-variable.pl");
  memory.load_file("tests/bad-input/ltm/directive-shell.pl");  // runs `echo ran >&2`
  EXPECT_EQ(memory.schemata(parse_term("tidy(cube)")).size(), 1u) << "its body ran shell('true')";
  EXPECT_EQ(memory.find_all(parse_term("shell('true')")).size(), 1u);
  memory.load_text(":- dynamic(ran/0).\n:- initialization(assertz(ran)).\n", "init.pl");
  EXPECT_EQ(memory.find_all(a("ran")).size(), 1u);
}

TEST(MemorySandboxDeathTest, ATrustedMemoryRunsAnInitializationHalt) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // the engine has threads of its own
  EXPECT_EXIT(
      {
        Memory memory(Trust::Trusted);
        memory.load_file("tests/bad-input/ltm/directive-initialization-halt.pl");
      },
      ::testing::ExitedWithCode(0), "");
}

// What ships with saphari must load and run sandboxed.
TEST(MemorySandbox, LoadsAndRunsEveryShippedLtmSandboxed) {
  const std::vector<std::string> files = {"domains/airbus/ltm.pl", "domains/pick-carry-place/ltm.pl",
                                          "domains/pick-carry-place/seed-figure12.pl", "tests/data/ltm/airbus.pl",
                                          "tests/unit/ltm/data/colors.pl"};
  for (const std::string& file : files) {
    Memory memory;
    EXPECT_NO_THROW(memory.load_file(file)) << file;
  }
  Memory airbus;
  airbus.load_file("domains/airbus/ltm.pl");
  airbus.set_facts("object", 2, {parse_term("object(r, agent)"), parse_term("object(l, location)")});
  airbus.set_facts("wmv", 1, {parse_term("wmv(r.at(l))")});
  airbus.set_facts("init", 1, {});
  EXPECT_EQ(airbus.find_all(parse_term("holds(at(A,L))")), (std::vector<Term>{parse_term("holds(at(r,l))")}));
  Memory seed;
  seed.load_file(figure12);
  seed.load_file("tests/unit/ltm/data/colors.pl");
  EXPECT_EQ(seed.schemata(parse_term("pickup(cube1)")).size(), 1u);
}

}  // namespace
}  // namespace saphari::ltm
