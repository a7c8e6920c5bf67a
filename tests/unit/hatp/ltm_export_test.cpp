// The LTM schemata that `hatp-plan DOMAIN PROBLEM --emit-ltm` writes for wm-run.
//
// tests/data/ltm/airbus.pl is the golden file of the Airbus domain. After a deliberate change of the output
// (or of domains/airbus/domain.hddl), regenerate it from the repository root with the hatp-plan of any build:
//
//   hatp-plan domains/airbus/domain.hddl problems/airbus/p1.hddl --emit-ltm -o tests/data/ltm/airbus.pl
//
// and read its diff before committing it.
#include "saphari/hatp/ltm_export.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "saphari/core/file_header.hpp"
#include "saphari/hatp/command.hpp"
#include "saphari/htn/hddl.hpp"
#include "scratch_test.hpp"
#include "test_paths.hpp"
#include "text_assertions.hpp"

namespace saphari::hatp {
namespace {

namespace fs = std::filesystem;

using test::contains;
using test::lacks;
std::string read_file(const fs::path& path) { return test::file_text(path); }

// Names that are not plain Prolog atoms, HDDL variables that map to one Prolog name, a body from free
// variables only, tests, quantifiers, an auxiliary method (marked below), a partial order and conditional
// effects.
const char* const mini_shop = R"(
(define (domain mini-shop)
  (:requirements :hierarchy :typing :negative-preconditions :equality :universal-preconditions
                 :existential-preconditions :conditional-effects :method-preconditions)
  (:types item place)
  (:constants Shelf home - place)
  (:predicates (at ?i - item ?p - place) (near ?p ?q - place) (is-open ?p - place) (Broken ?i - item) (ready))
  (:task Go :parameters (?i - item ?to - place))
  (:task clean-slot :parameters (?p - place))
  (:task restock :parameters ())

  (:method go-direct
    :parameters (?i - item ?to - place ?from-place - place ?from_place - place ?from-place-2 - place)
    :task (Go ?i ?to)
    :precondition (and (not (Broken ?i)) (not (= ?from-place Shelf)) (at ?i ?from-place)
                       (near ?from-place ?from_place) (near ?from_place ?from-place-2) (= ?from-place-2 ?to)
                       (not (is-open ?from_place)) (is-open ?to) (ready))
    :ordered-subtasks (and (carry ?i ?from-place ?from_place) (carry ?i ?from_place ?from-place-2)))

  (:method go-around
    :parameters (?i - item ?to - place ?via - place ?x2 - item)
    :task (Go ?i ?to)
    :precondition (and (forall (?j - item) (not (at ?j ?via))) (or (is-open ?via) (near ?via ?to))
                       (exists (?r - place) (at ?i ?r)) (imply (ready) (is-open ?to))
                       (not (= ?x2 ?i)))
    :subtasks (and (t1 (carry ?i ?via ?to)) (t2 (carry ?x2 ?via ?to)) (t3 (clean-slot ?via)))
    :ordering (and (< t1 t3) (< t2 t3)))

  (:method clean-done
    :parameters (?p - place)
    :task (clean-slot ?p)
    :precondition (is-open ?p)
    :ordered-subtasks ())

  (:method clean-near
    :parameters (?p - place ?q - place)
    :task (clean-slot ?p)
    :precondition (near ?p ?q)
    :ordered-subtasks (wipe ?p))

  (:method clean-helper
    :parameters (?p - place)
    :task (clean-slot ?p)
    :ordered-subtasks (wipe ?p))

  (:method restock-all
    :parameters ()
    :task (restock)
    :ordered-subtasks (and (wipe Shelf) (wipe home) (Wait)))

  (:action carry
    :parameters (?i - item ?from ?to - place)
    :precondition (at ?i ?from)
    :effect (and (not (at ?i ?from)) (at ?i ?to) (forall (?j - item) (when (at ?j ?from) (at ?j ?to)))))

  (:action wipe
    :parameters (?p - place)
    :effect (is-open ?p))

  (:action Wait
    :parameters ()
    :effect (not (ready))))
)";

// What follows the header of the mini shop's LTM, clause by clause.
const char* const mini_shop_ltm =
    R"(% Methods: one method/3 clause per method, in the domain's order; the methods of a task are its
% alternatives. A primitive subtask is released by its action's precondition (its fluent literals).

% method go-direct
method('go-direct','Go'(I,To),[
    [carry(I,From_place,From_place_3),1,[I.at(From_place)]],
    [carry(I,From_place_3,From_place_2),1,[I.at(From_place_3)]]]) :-
    holds(at(I,From_place)),
    holds(near(From_place,From_place_3)),
    holds(near(From_place_3,From_place_2)),
    From_place \== 'Shelf',
    From_place_2 == To,
    \+ holds('is-open'(From_place_3)).

% method go-around
% its subtasks are partially ordered: listed in one order that their orderings allow
% left out of the body: (forall (?j - item) (not (at ?j ?via)))
% left out of the body: (or (is-open ?via) (near ?via ?to))
method('go-around','Go'(I,To),[
    [carry(I,Via,To),1,[I.at(Via)]],
    [carry(X2,Via,To),1,[X2.at(Via)]],
    ['clean-slot'(Via),1,["TRUE"]]]) :-
    object(Via,place),
    object(X2,item),
    X2 \== I.

% method clean-done
method('clean-done','clean-slot'(_P),[]).

% method clean-near
method('clean-near','clean-slot'(P),[
    [wipe(P),1,["TRUE"]]]) :-
    holds(near(P,_Q)).

% method restock-all
method('restock-all',restock,[
    [wipe('Shelf'),1,["TRUE"]],
    [wipe(home),1,["TRUE"]],
    ['Wait',1,["TRUE"]]]).

% Primitive behaviours: one per action.
primitive(carry(_I,_From,_To)).
primitive(wipe(_P)).
primitive('Wait').

% Goals: what shows each action done, its unconditional additions as working-memory variables (its
% deletions, negated, when it only deletes).
% left out of the goal list of carry: (forall (?j - item) (when (at ?j ?from) (at ?j ?to)))
goal(carry(I,_From,To),[I.at(To)]).
goal(wipe(P),['is-open'(P)]).
goal('Wait',[-ready]).

% The state for replanning: wm-run tells the LTM every true working-memory variable (wmv/1) and the
% problem's objects with their types (object/2); holds/1 gives the domain's atoms from them.
holds(at(X1,X2)) :- wmv(X1.at(X2)), object(X1,item), object(X2,place).
holds(near(X1,X2)) :- wmv(near(X1,X2)), object(X1,place), object(X2,place).
holds('is-open'(X1)) :- wmv('is-open'(X1)), object(X1,place).
holds('Broken'(X1)) :- wmv('Broken'(X1)), object(X1,item).
holds(ready) :- wmv(ready).
)";

htn::Domain mini_shop_domain() {
  htn::Domain domain = htn::read_domain(mini_shop, "tests/unit/mini-shop.hddl");
  // The reader makes no auxiliary method (htn::factor_private_parameters does): mark one as if it had.
  domain.methods[*domain.find_method("clean-helper")].auxiliary = true;
  return domain;
}

std::string ltm_of(const htn::Domain& domain, const LtmOptions& options = {}) {
  std::ostringstream out;
  write_ltm(out, domain, options);
  return out.str();
}

std::string after_header(const std::string& ltm) { return ltm.substr(ltm.find("% Methods")); }

class LtmFiles : public test::ScratchTest {
 protected:
  static CommandOptions emit(const std::string& domain, const std::string& problem, const std::string& output) {
    CommandOptions options;
    options.domain_path = test::source_path(domain);
    options.problem_path = test::source_path(problem);
    options.output_path = output;
    options.emit_ltm = true;
    return options;
  }
};

TEST(LtmExport, WritesEveryMethodItsActionsGoalsAndTheStateForReplanning) {
  EXPECT_EQ(after_header(ltm_of(mini_shop_domain())), mini_shop_ltm);
}

TEST(LtmExport, QuotesTheNamesThatAreNotPlainPrologAtoms) {
  std::string ltm = ltm_of(mini_shop_domain());
  EXPECT_TRUE(contains(ltm, "method('go-direct','Go'(I,To),"));    // a capital
  EXPECT_TRUE(contains(ltm, "['clean-slot'(Via),1,[\"TRUE\"]]"));  // a hyphen
  EXPECT_TRUE(contains(ltm, "[wipe('Shelf'),1,[\"TRUE\"]],"));     // a constant
  EXPECT_TRUE(contains(ltm, "[wipe(home),1,[\"TRUE\"]],"));        // a plain one, as it is
  EXPECT_TRUE(contains(ltm, "\nprimitive('Wait').\n"));            // no parameters: an atom, not 'Wait'()
  EXPECT_TRUE(contains(ltm, "\nmethod('restock-all',restock,["));
}

TEST(LtmExport, EscapesQuotesAndBackslashesInQuotedNamesAndKeepsVariablesToLettersDigitsAndUnderscores) {
  htn::Domain domain = htn::read_domain(R"(
(define (domain odd)
  (:requirements :hierarchy :typing)
  (:types thing)
  (:task o'clock :parameters (?x'y - thing ?1st - thing))
  (:method m :parameters (?x'y - thing ?1st - thing) :task (o'clock ?x'y ?1st)
    :ordered-subtasks (back\slash ?x'y ?1st))
  (:action back\slash :parameters (?x'y - thing ?1st - thing)))
)",
                                        "odd.hddl");
  std::string ltm = ltm_of(domain);
  EXPECT_TRUE(contains(ltm, "method(m,'o\\'clock'(X_y,V1st),[\n    ['back\\\\slash'(X_y,V1st),1,[\"TRUE\"]]]).\n"));
}

TEST(LtmExport, NamesVariablesInPrologStyleAndSuffixesTwoThatWouldShareAName) {
  std::string ltm = ltm_of(mini_shop_domain());
  // ?from-place, ?from_place and ?from-place-2: the second would be From_place, whose _2 the third already is.
  EXPECT_TRUE(contains(ltm,
                       "[carry(I,From_place,From_place_3),1,[I.at(From_place)]],\n"
                       "    [carry(I,From_place_3,From_place_2),1,[I.at(From_place_3)]]]"));
  EXPECT_TRUE(contains(ltm, "[carry(X2,Via,To),1,[X2.at(Via)]]"));
}

TEST(LtmExport, MarksAVariableThatOccursOnceInAClauseAsASingleton) {
  std::string ltm = ltm_of(mini_shop_domain());
  EXPECT_TRUE(contains(ltm, "\nmethod('clean-done','clean-slot'(_P),[]).\n"));
  EXPECT_TRUE(contains(ltm, "    holds(near(P,_Q)).\n"));
  EXPECT_TRUE(contains(ltm, "\ngoal(carry(I,_From,To),[I.at(To)]).\n"));
}

TEST(LtmExport, BodyHoldsOnlyThePreconditionPartsThatMentionAVariableTheTaskLeavesFree) {
  const std::string all = ltm_of(mini_shop_domain());
  const std::string ltm = all.substr(0, all.find("% Primitive"));  // the methods
  // (not (Broken ?i)), (is-open ?to) and (ready) name no free variable; nor do go-around's exists and imply.
  EXPECT_TRUE(lacks(ltm, "'Broken'"));
  EXPECT_TRUE(lacks(ltm, "'is-open'(To)"));
  EXPECT_TRUE(lacks(ltm, "ready"));
  EXPECT_TRUE(lacks(ltm, "exists"));
  EXPECT_TRUE(lacks(ltm, "imply"));
  // A method without such parts has no body: the clause ends after its list.
  EXPECT_TRUE(contains(ltm, "    ['Wait',1,[\"TRUE\"]]]).\n"));
}

TEST(LtmExport, EqualityInequalityAndNegationBecomePrologTestsAfterTheAtomsThatBind) {
  std::string ltm = ltm_of(mini_shop_domain());
  EXPECT_TRUE(contains(ltm,
                       "    holds(near(From_place_3,From_place_2)),\n"
                       "    From_place \\== 'Shelf',\n"
                       "    From_place_2 == To,\n"
                       "    \\+ holds('is-open'(From_place_3)).\n"));
}

TEST(LtmExport, NamesTheQuantifiersAndDisjunctionsLeftOutOfABodyInACommentAboveIt) {
  std::string ltm = ltm_of(mini_shop_domain());
  EXPECT_TRUE(contains(ltm,
                       "% method go-around\n"
                       "% its subtasks are partially ordered: listed in one order that their orderings allow\n"
                       "% left out of the body: (forall (?j - item) (not (at ?j ?via)))\n"
                       "% left out of the body: (or (is-open ?via) (near ?via ?to))\n"
                       "method('go-around','Go'(I,To),[\n"));
}

TEST(LtmExport, LeavesOutAuxiliaryMethods) {
  htn::Domain domain = mini_shop_domain();
  std::string ltm = ltm_of(domain);
  EXPECT_TRUE(lacks(ltm, "clean-helper"));
  domain.methods[*domain.find_method("clean-helper")].auxiliary = false;
  EXPECT_TRUE(contains(ltm_of(domain), "% method clean-helper\n"));
}

TEST(LtmExport, GoalListsHoldTheUnconditionalAddsOrElseTheDeletionsAndNameTheConditionalOnesInAComment) {
  std::string ltm = ltm_of(mini_shop_domain());
  EXPECT_TRUE(contains(ltm,
                       "% left out of the goal list of carry: (forall (?j - item) (when (at ?j ?from) (at ?j "
                       "?to)))\ngoal(carry(I,_From,To),[I.at(To)]).\n"));
  EXPECT_TRUE(contains(ltm, "\ngoal('Wait',[-ready]).\n"));  // it only deletes: done when they are gone
}

TEST(LtmExport, OpensWithTheHeaderLineAndTheOperatorsOfTheSeedsSyntax) {
  std::string ltm = ltm_of(mini_shop_domain(), {.seed = 42});
  std::string header =
      core::header_line({"saphari-ltm", 2, "hatp-plan", std::string(core::saphari_version()), 42}, "%");
  EXPECT_EQ(ltm.substr(0, ltm.find('\n')), header);
  EXPECT_EQ(ltm.rfind("% saphari-ltm 2 hatp-plan ", 0), 0u);
  // The source by the domain's name and the file's base name: no directory, nothing machine-specific.
  EXPECT_TRUE(contains(ltm, "of the HDDL domain mini-shop (mini-shop.hddl), generated by hatp-plan --emit-ltm"));
  EXPECT_TRUE(lacks(ltm, "tests/unit"));
  EXPECT_TRUE(contains(ltm, "\n:- op(500, xfy, '.').\n:- op(600, fx, '-').\n"));
}

// tests/data/kitchen: a user's own small domain (issue 21).
std::string kitchen_ltm() { return ltm_of(htn::read_domain_file(test::source_path("tests/data/kitchen/domain.hddl"))); }

TEST(LtmExport, ReleasesAPrimitiveSubtaskByTheFluentLiteralsOfItsActionsPrecondition) {
  const std::string ltm = kitchen_ltm();
  // take's precondition (at ?a ?l) (at ?t ?l) (free ?a) (not (closed ?l)) with the subtask's arguments.
  EXPECT_TRUE(contains(ltm, "    [take(R,C,From),1,[R.at(From),C.at(From),free(R),-closed(From)]],\n"));
  EXPECT_TRUE(contains(ltm, "    [handover(R,C,H),1,[C.R,free(H)]]]) :-\n"));  // (holding ?r ?t) is T.R
  // A compound subtask is released at once: its own subtasks' releasers wait.
  EXPECT_TRUE(contains(ltm, "    [go(R,From),1,[\"TRUE\"]],\n"));
}

TEST(LtmExport, SpellsGoalsAndTheStateInWorkingMemoryVariables) {
  const std::string ltm = kitchen_ltm();
  EXPECT_TRUE(contains(ltm, "\ngoal(take(A,T,_L),[T.A]).\n"));
  EXPECT_TRUE(contains(ltm, "\ngoal(open(_R,D),[-closed(D)]).\n"));  // it only deletes
  EXPECT_TRUE(contains(ltm, "\nholds(holding(X1,X2)) :- wmv(X2.X1), object(X1,agent), object(X2,thing).\n"));
  EXPECT_TRUE(contains(ltm, "\nholds(at(X1,X2)) :- wmv(X1.at(X2)), object(X1,locatable), object(X2,location).\n"));
  EXPECT_TRUE(contains(ltm, "\nholds(poured(X1)) :- wmv(poured(X1)), object(X1,cup).\n"));
}

TEST(LtmExport, BindsTheFreeVariablesThroughHoldsAndTheRestByTheirType) {
  EXPECT_TRUE(contains(kitchen_ltm(),
                       "method('deliver-handover',deliver(C,H,L),[\n"
                       "    [go(R,From),1,[\"TRUE\"]],\n"
                       "    [take(R,C,From),1,[R.at(From),C.at(From),free(R),-closed(From)]],\n"
                       "    [go(R,L),1,[\"TRUE\"]],\n"
                       "    [handover(R,C,H),1,[C.R,free(H)]]]) :-\n"
                       "    holds(at(C,From)),\n"
                       "    object(R,robot).\n"));
}

TEST(LtmExport, WritesBelievesOnlyForADomainWithPerspectiveTaking) {
  EXPECT_TRUE(lacks(kitchen_ltm(), "\nbelieves("));
  const std::string airbus = ltm_of(htn::read_domain_file(test::source_path("domains/airbus/domain.hddl")));
  EXPECT_TRUE(contains(airbus, "\nbelieves(A,at(O,L)) :- wmv(A.diverges(O)), wmv(A.knows(O.at(L))).\n"));
}

TEST_F(LtmFiles, WritesTheGoldenLtmOfTheAirbusDomain) {
  CommandOptions options = emit("domains/airbus/domain.hddl", "problems/airbus/p1.hddl", scratch("airbus.pl"));
  std::ostringstream err;
  EXPECT_EQ(run_command(options, err), core::ExitCode::Success);
  EXPECT_EQ(err.str(), "");
  EXPECT_EQ(read_file(scratch("airbus.pl")), read_file(test::source_path("tests/data/ltm/airbus.pl")))
      << "if the change is meant, regenerate tests/data/ltm/airbus.pl (see the top of this file)";
}

TEST_F(LtmFiles, GivesTheSameBytesTwice) {
  for (const char* name : {"first.pl", "second.pl"}) {
    std::ostringstream err;
    ASSERT_EQ(run_command(emit("domains/airbus/domain.hddl", "problems/airbus/p1.hddl", scratch(name)), err),
              core::ExitCode::Success);
  }
  std::string first = read_file(scratch("first.pl"));
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, read_file(scratch("second.pl")));
}

TEST_F(LtmFiles, PlansNothingSoAProblemWithoutAPlanStillGivesTheLtm) {
  // Reachability proves this problem unsolvable: planning it exits 10.
  std::ostringstream err;
  EXPECT_EQ(
      run_command(emit("domains/transport-mini/domain.hddl", "tests/data/hatp/island.hddl", scratch("t.pl")), err),
      core::ExitCode::Success);
  EXPECT_EQ(err.str(), "");
  EXPECT_TRUE(contains(read_file(scratch("t.pl")), "% method deliver-by-truck\n"));
}

TEST_F(LtmFiles, ExitsWith30OnBadInputAndWritesNothing) {
  std::ofstream(scratch("broken.hddl")) << "(define (domain broken)\n  (:predicates (p ?x)\n";
  CommandOptions options = emit("", "problems/airbus/p1.hddl", scratch("broken.pl"));
  options.domain_path = scratch("broken.hddl");
  std::ostringstream err;
  EXPECT_EQ(run_command(options, err), core::ExitCode::BadInput);
  EXPECT_TRUE(contains(err.str(), ": error: "));
  EXPECT_FALSE(fs::exists(scratch("broken.pl")));
}

TEST_F(LtmFiles, ExitsWith31WhenTheOutputCannotBeWritten) {
  std::ostringstream err;
  EXPECT_EQ(
      run_command(emit("domains/airbus/domain.hddl", "problems/airbus/p1.hddl", scratch("no/such/dir/a.pl")), err),
      core::ExitCode::BadUsage);
  EXPECT_TRUE(contains(err.str(), "hatp-plan: error: cannot write"));
}

TEST_F(LtmFiles, RefusesToEmitAndValidateAtOnce) {
  CommandOptions options = emit("domains/airbus/domain.hddl", "problems/airbus/p1.hddl", scratch("a.pl"));
  options.validate_path = scratch("p1.plan");
  std::ostringstream err;
  EXPECT_THROW(run_command(options, err), std::invalid_argument);
}

// `swipl --traditional -q -g halt FILE`: the exit status and what it printed on stderr.
struct PrologLoad {
  int status = -1;
  std::string err;
};

PrologLoad load_in_swipl(const std::string& file, const std::string& scratch_err) {
  std::string command =
      "swipl --traditional -q -g halt '" + file + "' < /dev/null > /dev/null 2> '" + scratch_err + "'";
  int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(scratch_err)};
}

bool swipl_on_path() { return std::system("command -v swipl > /dev/null 2>&1") == 0; }

TEST_F(LtmFiles, SwiPrologLoadsTheGoldenFileWithoutErrorsOrWarnings) {
  if (!swipl_on_path()) GTEST_SKIP() << "swipl is not on PATH: the golden LTM is not loaded into SWI-Prolog";
  PrologLoad load = load_in_swipl(test::source_path("tests/data/ltm/airbus.pl"), scratch("stderr"));
  EXPECT_EQ(load.status, 0);
  EXPECT_EQ(load.err, "");
}

TEST_F(LtmFiles, SwiPrologLoadsQuotedNamesSingletonsAndTestsWithoutErrorsOrWarnings) {
  if (!swipl_on_path()) GTEST_SKIP() << "swipl is not on PATH: the mini shop's LTM is not loaded into SWI-Prolog";
  htn::Domain domain = mini_shop_domain();
  domain.methods[*domain.find_method("clean-helper")].auxiliary = false;
  std::ofstream(scratch("mini-shop.pl")) << ltm_of(domain);
  PrologLoad load = load_in_swipl(scratch("mini-shop.pl"), scratch("stderr"));
  EXPECT_EQ(load.status, 0);
  EXPECT_EQ(load.err, "");
}

}  // namespace
}  // namespace saphari::hatp
