#include "saphari/plan/validator.hpp"

#include <gtest/gtest.h>

#include "saphari/core/atomic_file.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/reader.hpp"
#include "test_paths.hpp"

namespace saphari::plan {
namespace {

// Every diagnostic of a report, as printed.
std::vector<std::string> printed(const ValidationReport& report) {
  std::vector<std::string> lines;
  for (const core::Diagnostic& d : report.diagnostics) lines.push_back(core::format(d));
  return lines;
}

// Only the messages, for tests about what is found rather than where.
std::vector<std::string> messages(const ValidationReport& report) {
  std::vector<std::string> lines;
  for (const core::Diagnostic& d : report.diagnostics) lines.push_back(d.message);
  return lines;
}

std::string replaced(std::string text, std::string_view from, std::string_view to) {
  std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A domain and problem read from text, and plans validated against them.
struct Task {
  htn::Domain domain;
  htn::Problem problem;

  Task(const std::string& domain_text, const std::string& problem_text)
      : domain(htn::read_domain(domain_text, "domain.hddl")),
        problem(htn::read_problem(problem_text, "problem.hddl", domain)) {}

  ValidationReport check(const std::string& plan_text, const ValidationOptions& options = {}) const {
    return validate(domain, problem, read_plan(plan_text, "p.plan"), options);
  }
  ValidationReport check(const Plan& plan, const ValidationOptions& options = {}) const {
    return validate(domain, problem, plan, options);
  }
};

// ---- the courier fixtures (tests/data/plans) ------------------------------------------------------------

std::string fixture(const std::string& name) { return test::source_path("tests/data/plans/" + name); }
std::string fixture_text(const std::string& name) { return core::read_text_file(fixture(name)); }

struct Courier {
  std::string domain_text = fixture_text("courier-domain.hddl");
  std::string problem_text = fixture_text("courier-p1.hddl");
  std::string plan_text = fixture_text("courier-p1.plan");

  ValidationReport check() const {
    Task task(domain_text, problem_text);
    return task.check(plan_text);
  }
};

TEST(Validator, AcceptsAPlanWithAnEmptySubtreeAndSubtasksInAnotherOrderThanTheMethods) {
  htn::Domain domain = htn::read_domain_file(fixture("courier-domain.hddl"));
  htn::Problem problem = htn::read_problem_file(fixture("courier-p1.hddl"), domain);
  ValidationReport report = validate(domain, problem, read_plan_file(fixture("courier-p1.plan")));
  EXPECT_TRUE(report.valid()) << testing::PrintToString(printed(report));
  EXPECT_TRUE(report.diagnostics.empty());
  EXPECT_EQ(report.executed_actions, 7u);
}

TEST(Validator, AcceptsTheSamePlanInEveryFormat) {
  htn::Domain domain = htn::read_domain_file(fixture("courier-domain.hddl"));
  htn::Problem problem = htn::read_problem_file(fixture("courier-p1.hddl"), domain);
  Plan plan = read_plan_file(fixture("courier-p1.plan"));
  for (PlanFormat format : {PlanFormat::Native, PlanFormat::Json, PlanFormat::Ipc}) {
    EXPECT_TRUE(validate(domain, problem, read_plan(plan_to_string(plan, format), "p")).valid());
  }
}

TEST(Validator, AcceptsAPlanThatBindsTheInitialTaskNetworksParameters) {
  htn::Domain domain = htn::read_domain_file(fixture("courier-domain.hddl"));
  htn::Problem problem = htn::read_problem_file(fixture("courier-p2.hddl"), domain);
  ValidationReport report = validate(domain, problem, read_plan_file(fixture("courier-p2.plan")));
  EXPECT_TRUE(report.valid()) << testing::PrintToString(printed(report));
}

TEST(Validator, ReportsAFailedPreconditionWithTheFalseAtomAndStopsExecuting) {
  Courier courier;
  courier.problem_text = replaced(courier.problem_text, "(padded t)", "");
  ValidationReport report = courier.check();
  EXPECT_FALSE(report.valid());
  EXPECT_EQ(printed(report),
            std::vector<std::string>{
                "p.plan:11:1: error: action 4 (load t b p2): precondition (padded t) does not hold\n"
                "note: the plan is not executed further: the actions after it and the goal are not checked"});
  EXPECT_EQ(report.executed_actions, 4u);
}

TEST(Validator, ReportsActionsInTheWrongOrder) {
  Courier courier;
  courier.plan_text = replaced(courier.plan_text, "action 0 load t b p1\naction 1 drive t b a\n",
                               "action 1 drive t b a\naction 0 load t b p1\n");
  EXPECT_EQ(messages(courier.check()),
            (std::vector<std::string>{
                "task 8 (deliver p1 a): subtasks 10 0 11 2 are not in an order that method m-deliver allows",
                "action 0 (load t b p1): precondition (at t b) does not hold"}));
}

TEST(Validator, ReportsAMethodWithOtherSubtasks) {
  Courier courier;
  courier.plan_text = replaced(courier.plan_text, "task 11 get-to t a -> m-drive 1", "task 11 get-to t a -> m-here 1");
  EXPECT_EQ(printed(courier.check()),
            std::vector<std::string>{"p.plan:19:1: error: task 11 (get-to t a): method m-here does not decompose it "
                                     "into subtask 1\ndomain.hddl:35:12: note: method m-here has 0 subtasks"});
}

TEST(Validator, ReportsAMethodOfAnotherTask) {
  Courier courier;
  courier.plan_text =
      replaced(courier.plan_text, "task 11 get-to t a -> m-drive 1", "task 11 get-to t a -> m-deliver 1");
  EXPECT_EQ(printed(courier.check()),
            std::vector<std::string>{"p.plan:19:1: error: task 11 (get-to t a): method m-deliver is for task "
                                     "deliver, not get-to\ndomain.hddl:29:12: note: method m-deliver is declared "
                                     "here"});
}

TEST(Validator, ReportsAMethodWhoseSubtasksDoNotUnify) {
  Courier courier;
  // m-via drives first and then gets to the destination; the plan gives it one drive only.
  courier.plan_text = replaced(courier.plan_text, "task 11 get-to t a -> m-drive 1", "task 11 get-to t a -> m-via 1");
  EXPECT_EQ(messages(courier.check()), std::vector<std::string>{"task 11 (get-to t a): method m-via does not "
                                                                "decompose it into subtask 1"});
  Courier other;
  other.plan_text = replaced(other.plan_text, "task 8 deliver p1 a -> m-deliver 10 0 11 2",
                             "task 8 deliver p1 a -> m-deliver 10 0 11 6");
  other.plan_text = replaced(other.plan_text, "task 9 deliver p2 a -> m-deliver 12 4 13 6",
                             "task 9 deliver p2 a -> m-deliver 12 4 13 2");
  EXPECT_EQ(printed(other.check()),
            (std::vector<std::string>{
                "p.plan:16:1: error: task 8 (deliver p1 a): method m-deliver does not decompose it into subtasks 10 0 "
                "11 6\ndomain.hddl:33:81: note: no subtask matches (unload ?v a p1)",
                "p.plan:17:1: error: task 9 (deliver p2 a): method m-deliver does not decompose it into subtasks 12 4 "
                "13 2\ndomain.hddl:33:81: note: no subtask matches (unload ?v a p2)"}));
}

TEST(Validator, ReportsAMissingAction) {
  Courier courier;
  courier.plan_text = replaced(courier.plan_text, "length 7\n", "");
  courier.plan_text = replaced(courier.plan_text, "action 2 unload t a p1\n", "");
  courier.plan_text = replaced(courier.plan_text, "m-deliver 10 0 11 2", "m-deliver 10 0 11");
  EXPECT_EQ(messages(courier.check()),
            (std::vector<std::string>{"task 8 (deliver p1 a): method m-deliver does not decompose it into subtasks "
                                      "10 0 11",
                                      "goal (at p1 a) does not hold in the final state"}));
}

TEST(Validator, ReportsAnActionOutsideTheDecomposition) {
  Courier courier;
  courier.plan_text = replaced(courier.plan_text, "length 7\n", "");
  courier.plan_text = replaced(courier.plan_text, "root 7\n", "action 14 drive t a b\nroot 7\n");
  EXPECT_EQ(printed(courier.check()),
            std::vector<std::string>{"p.plan:13:1: error: action 14 (drive t a b): not part of the decomposition "
                                     "(neither in root nor a subtask of any task)"});
}

TEST(Validator, ReportsAGoalThatDoesNotHold) {
  Courier courier;
  courier.problem_text = replaced(courier.problem_text, "(travelled p2))", "(travelled p2) (at t c))");
  EXPECT_EQ(printed(courier.check()),
            std::vector<std::string>{"p.plan: error: goal (at t c) does not hold in the final state\n"
                                     "problem.hddl:15:10: note: the goal is defined here"});
}

TEST(Validator, ReportsArgumentsOfTheWrongType) {
  Courier courier;
  courier.plan_text = replaced(courier.plan_text, "action 0 load t b p1", "action 0 load p1 b p1");
  courier.plan_text = replaced(courier.plan_text, "task 10 get-to t b", "task 10 get-to b b");
  EXPECT_EQ(messages(courier.check()),
            (std::vector<std::string>{"action 0 (load p1 b p1): argument 1 (p1) is not of type vehicle",
                                      "task 10 (get-to b b): argument 1 (b) is not of type vehicle"}));
}

TEST(Validator, ReportsNamesTheDomainDoesNotDeclare) {
  Courier courier;
  courier.plan_text = replaced(courier.plan_text, "action 1 drive t b a", "action 1 fly t b a");
  courier.plan_text = replaced(courier.plan_text, "action 3 drive t a b", "action 3 drive t a x");
  courier.plan_text = replaced(courier.plan_text, "action 5 drive t b a", "action 5 drive t b");
  courier.plan_text = replaced(courier.plan_text, "task 10 get-to t b -> m-here", "task 10 get-to t b -> m-there");
  courier.plan_text = replaced(courier.plan_text, "task 12 get-to", "task 12 go-to");
  EXPECT_EQ(messages(courier.check()),
            (std::vector<std::string>{
                "action 1 (fly t b a): unknown action 'fly'", "action 3 (drive t a x): unknown object 'x'",
                "action 5 (drive t b): action drive takes 3 arguments, given 2",
                "task 10 (get-to t b): unknown method 'm-there'", "task 12 (go-to t b): unknown task 'go-to'"}));
}

TEST(Validator, ReportsTasksAndActionsInTheWrongPlace) {
  Courier courier;
  courier.plan_text = replaced(courier.plan_text, "action 1 drive t b a", "action 1 deliver p1 a");
  courier.plan_text =
      replaced(courier.plan_text, "task 11 get-to t a -> m-drive 1", "task 11 drive t b a -> m-drive 1");
  EXPECT_EQ(messages(courier.check()),
            (std::vector<std::string>{"action 1 (deliver p1 a): deliver is a compound task, not an action",
                                      "task 11 (drive t b a): drive is an action, not a compound task"}));
}

TEST(Validator, ReportsIdsUsedTwiceAndTasksUsedTwice) {
  Task task(fixture_text("courier-domain.hddl"), fixture_text("courier-p1.hddl"));
  Plan plan = read_plan(fixture_text("courier-p1.plan"), "p.plan");
  plan.decompositions[5].id = 2;            // task 12 takes the id of action 2
  plan.decompositions[1].subtasks[2] = 13;  // task 8 uses task 13 for its second get-to, as does task 9
  // The duplicate task's subtasks are not linked, and references to 12 now find nothing. Task 9 is not
  // matched with a subtask missing; task 8 is, and its borrowed get-to comes too late.
  EXPECT_EQ(messages(task.check(plan)),
            (std::vector<std::string>{
                "task 2 (get-to t b): id 2 is already used by action 2 (unload t a p1)",
                "task 9 (deliver p2 a): unknown subtask id 12",
                "action 3 (drive t a b): not part of the decomposition (neither in root nor a subtask of any task)",
                "task 11 (get-to t a): not part of the decomposition (neither in root nor a subtask of any task)",
                "task 13 (get-to t a): used 2 times (in task 8 and in task 9); each action and task must be used once",
                "task 8 (deliver p1 a): subtasks 10 0 13 2 are not in an order that method m-deliver allows"}));
}

TEST(Validator, ReportsACycleOfSubtasks) {
  Task task(fixture_text("courier-domain.hddl"), fixture_text("courier-p1.hddl"));
  Plan plan = read_plan(fixture_text("courier-p1.plan"), "p.plan");
  plan.decompositions[3].subtasks = {8};  // task 10 (an empty get-to) now has task 8, its parent, below it
  ValidationReport report = task.check(plan);
  EXPECT_FALSE(report.valid());
  EXPECT_EQ(messages(report).at(1),
            "task 10 (get-to t b): subtask 8 is also one of its ancestors (a cycle of subtasks)");
  EXPECT_EQ(messages(report).at(0),
            "task 8 (deliver p1 a): used 2 times (in task 7 and in task 10); each action and task must be used once");
}

TEST(Validator, ReportsUnknownIdsOfAPlanBuiltInMemory) {
  Task task(fixture_text("courier-domain.hddl"), fixture_text("courier-p1.hddl"));
  Plan plan = read_plan(fixture_text("courier-p1.plan"), "p.plan");
  plan.root = {7, 99};
  plan.decompositions[4].subtasks = {1, 98};
  EXPECT_EQ(messages(task.check(plan)),
            (std::vector<std::string>{"root: unknown task id 99", "task 11 (get-to t a): unknown subtask id 98"}));
}

TEST(Validator, ReportsAMethodPreconditionThatDoesNotHoldAtItsPosition) {
  Courier courier;
  courier.problem_text = replaced(courier.problem_text, "(at t b)", "(at t c)");
  EXPECT_EQ(messages(courier.check()),
            (std::vector<std::string>{"task 10 (get-to t b): precondition (at t b) of method m-here does not hold",
                                      "action 0 (load t b p1): precondition (at t b) does not hold"}));
}

TEST(Validator, AcceptsAnEmptySubtreeBetweenTwoActionsWhereverItIsListed) {
  // deliver p1 from b to b: get-to b (drive there), load, get-to b (already there), unload. The two get-to
  // tasks are the same task, so listing the empty one first only changes which subtask of m-deliver it is.
  Task task(fixture_text("courier-domain.hddl"), fixture_text("courier-p2.hddl"));
  for (const char* subtasks : {"4 1 5 2", "5 1 4 2"}) {
    std::string plan = "==>\n0 drive t c b\n1 load t b p1\n2 unload t b p1\nroot 3\n3 deliver p1 b -> m-deliver " +
                       std::string(subtasks) + "\n4 get-to t b -> m-drive 0\n5 get-to t b -> m-here\n<==\n";
    EXPECT_TRUE(task.check(plan).valid()) << testing::PrintToString(printed(task.check(plan)));
  }
}

TEST(Validator, ReportsAConstraintOfTheInitialTaskNetworkThatDoesNotHold) {
  htn::Domain domain = htn::read_domain_file(fixture("courier-domain.hddl"));
  htn::Problem problem = htn::read_problem_file(fixture("courier-p2.hddl"), domain);
  Plan plan = read_plan(fixture_text("courier-p2.plan"), "p2.plan");
  plan.actions[2].arguments = {"t", "b", "c"};
  plan.actions[3].arguments = {"t", "c", "p1"};
  plan.decompositions[0].arguments = {"p1", "c"};
  plan.decompositions[2].arguments = {"t", "c"};
  EXPECT_EQ(printed(validate(domain, problem, plan)),
            std::vector<std::string>{"p2.plan:6:1: error: root: constraint (not (= c c)) of the initial task network "
                                     "does not hold"});
}

TEST(Validator, ReportsARootThatDoesNotMatchTheInitialTaskNetwork) {
  Courier courier;
  courier.plan_text = replaced(courier.plan_text, "task 7 deliver-both p1 p2 a", "task 7 deliver-both p2 p1 a");
  EXPECT_EQ(printed(courier.check()),
            std::vector<std::string>{"p.plan:14:1: error: root: task 7 does not match the initial task network\n"
                                     "problem.hddl:10:27: note: no task matches (deliver-both p1 p2 a)"});
  Courier empty;
  empty.plan_text = replaced(empty.plan_text, "root 7", "root");
  EXPECT_EQ(messages(empty.check()),
            (std::vector<std::string>{"task 7 (deliver-both p1 p2 a): not part of the decomposition (neither in root "
                                      "nor a subtask of any task)",
                                      "root: an empty root does not match the initial task network"}));
}

// ---- formula semantics, on small domains written here ---------------------------------------------------

const char* lights_domain = R"(
(define (domain lights)
  (:requirements :typing :equality :negative-preconditions :disjunctive-preconditions
                 :universal-preconditions :existential-preconditions :conditional-effects)
  (:types room switch)
  (:predicates (on ?s - switch) (lit ?r - room) (wired ?s - switch ?r - room))
  (:action toggle
    :parameters (?s - switch)
    :effect (and (when (on ?s) (not (on ?s)))
                 (when (not (on ?s)) (on ?s))
                 (forall (?r - room) (when (and (wired ?s ?r) (not (on ?s))) (lit ?r)))
                 (forall (?r - room) (when (and (wired ?s ?r) (on ?s)) (not (lit ?r))))))
  (:action reset
    :parameters (?s - switch)
    :effect (and (not (on ?s)) (on ?s)))
  (:action all-lit :parameters () :precondition (forall (?r - room) (lit ?r)))
  (:action some-on :parameters () :precondition (exists (?s - switch) (on ?s)))
  (:action same-or-off
    :parameters (?a - switch ?b - switch)
    :precondition (or (= ?a ?b) (not (on ?a))))
  (:action wired-lit
    :parameters (?s - switch)
    :precondition (forall (?r - room) (imply (wired ?s ?r) (lit ?r)))))
)";

const char* lights_problem = R"(
(define (problem lights-1)
  (:domain lights)
  (:objects r1 r2 - room s1 s2 - switch)
  (:init (wired s1 r1) (wired s2 r2))
  (:goal (and (on s1) (lit r1))))
)";

std::string ipc(const std::string& actions) { return "==>\n" + actions + "root\n<==\n"; }

TEST(ValidatorSemantics, EvaluatesEveryEffectConditionInTheStateBeforeTheAction) {
  Task lights(lights_domain, lights_problem);
  // Sequentially applied, the second `when` would switch s1 back on after the first switched it off.
  EXPECT_TRUE(lights.check(ipc("0 toggle s1\n")).valid());
  EXPECT_EQ(messages(lights.check(ipc("0 toggle s1\n1 toggle s1\n"))),
            std::vector<std::string>{"goal (on s1) does not hold in the final state"});
}

TEST(ValidatorSemantics, AppliesDeletesBeforeAdds) {
  Task lights(lights_domain, replaced(lights_problem, "(:goal (and (on s1) (lit r1)))", "(:goal (on s1))"));
  EXPECT_TRUE(lights.check(ipc("0 reset s1\n")).valid());
}

TEST(ValidatorSemantics, NamesTheFalseInstanceOfAForall) {
  Task lights(lights_domain, lights_problem);
  EXPECT_EQ(messages(lights.check(ipc("0 toggle s1\n1 all-lit\n"))).at(0),
            "action 1 (all-lit): precondition (lit r2) does not hold");
  EXPECT_TRUE(lights.check(ipc("0 toggle s1\n1 toggle s2\n2 all-lit\n3 toggle s2\n")).valid());
}

TEST(ValidatorSemantics, ShowsAFalseExistsOrDisjunctionWhole) {
  Task lights(lights_domain, lights_problem);
  EXPECT_EQ(messages(lights.check(ipc("0 some-on\n"))).at(0),
            "action 0 (some-on): precondition (exists (?s - switch) (on ?s)) does not hold");
  EXPECT_EQ(messages(lights.check(ipc("0 toggle s1\n1 same-or-off s1 s2\n"))).at(0),
            "action 1 (same-or-off s1 s2): precondition (or (= s1 s2) (not (on s1))) does not hold");
  EXPECT_TRUE(lights.check(ipc("0 toggle s1\n1 same-or-off s1 s1\n2 some-on\n")).valid());
}

TEST(ValidatorSemantics, NamesTheConsequentOfAFalseImplication) {
  Task lights(lights_domain, lights_problem);
  EXPECT_EQ(messages(lights.check(ipc("0 wired-lit s1\n"))).at(0),
            "action 0 (wired-lit s1): precondition (lit r1) does not hold");
  EXPECT_TRUE(lights.check(ipc("0 toggle s1\n1 wired-lit s1\n")).valid());
}

TEST(ValidatorSemantics, WarnsThatADecompositionIsNotCheckedWithoutHtn) {
  Task lights(lights_domain, lights_problem);
  ValidationReport report = lights.check("==>\n0 toggle s1\nroot 1\n1 nothing -> nothing 0\n<==\n");
  EXPECT_TRUE(report.valid());
  EXPECT_EQ(printed(report), std::vector<std::string>{"p.plan: warning: the problem has no ':htn' section: the "
                                                      "plan's decomposition is not checked"});
}

const char* steps_domain = R"(
(define (domain steps)
  (:requirements :typing :hierarchy)
  (:types item)
  (:predicates (done))
  (:task step :parameters ())
  (:task pair :parameters ())
  (:task many :parameters ())
  (:task wait :parameters ())
  (:task tick-then-wait :parameters ())
  (:task wait-then-tick :parameters ())
  (:method m-down :parameters () :task (step) :subtasks (step))
  (:method m-leaf :parameters () :task (step) :subtasks (tick))
  (:method m-pair :parameters () :task (pair) :ordered-subtasks (and (tick) (tock)))
  (:method m-many :parameters () :task (many)
    :subtasks (and (tick) (tick) (tick) (tick) (tick) (tick) (tick) (tick) (tock)))
  (:method m-wait :parameters () :task (wait) :precondition (done) :subtasks ())
  (:method m-tick-wait :parameters () :task (tick-then-wait) :ordered-subtasks (and (tick) (wait)))
  (:method m-wait-tick :parameters () :task (wait-then-tick) :ordered-subtasks (and (wait) (tick)))
  (:action tick :parameters () :effect (done))
  (:action tock :parameters ()))
)";

std::string steps_problem(const std::string& task) {
  return "(define (problem s) (:domain steps) (:htn :subtasks (" + task + ")) (:init))";
}

TEST(Validator, ReportsChildrenWhoseActionsBreakTheMethodsOrder) {
  Task steps(steps_domain, steps_problem("pair"));
  EXPECT_TRUE(steps.check("==>\n0 tick\n1 tock\nroot 2\n2 pair -> m-pair 1 0\n<==\n").valid());
  EXPECT_EQ(printed(steps.check("==>\n0 tock\n1 tick\nroot 2\n2 pair -> m-pair 1 0\n<==\n")),
            std::vector<std::string>{"p.plan:5:1: error: task 2 (pair): subtasks 1 0 are not in an order that method "
                                     "m-pair allows\ndomain.hddl:14:12: note: subtask 1 must come before subtask 0"});
}

TEST(Validator, ChecksTheMethodPreconditionOfATaskWithoutActionsAfterItsOrderedPredecessors) {
  // m-wait needs (done), which tick adds: the empty wait is judged in the state after the tick.
  Task after(steps_domain, steps_problem("tick-then-wait"));
  EXPECT_TRUE(after.check("==>\n0 tick\nroot 1\n1 tick-then-wait -> m-tick-wait 2 0\n2 wait -> m-wait\n<==\n").valid());
  Task before(steps_domain, steps_problem("wait-then-tick"));
  EXPECT_EQ(printed(before.check("==>\n0 tick\nroot 1\n1 wait-then-tick -> m-wait-tick 2 0\n2 wait -> m-wait\n<==\n")),
            std::vector<std::string>{"p.plan:5:1: error: task 2 (wait): precondition (done) of method m-wait does not "
                                     "hold"});
}

TEST(Validator, ReportsAMethodPreconditionThatHoldsForNoValueOfAParameterOnlyItBinds) {
  const char* domain = R"(
    (define (domain guard)
      (:requirements :typing :hierarchy :method-preconditions)
      (:types room)
      (:predicates (safe ?r - room) (open ?r - room))
      (:task patrol :parameters ())
      (:method m-patrol :parameters (?r - room) :task (patrol) :precondition (and (safe ?r) (open ?r))
        :subtasks (walk))
      (:action walk :parameters ())))";
  const char* problem = R"(
    (define (problem g) (:domain guard) (:objects r1 r2 - room) (:htn :subtasks (patrol)) (:init (safe r1) INIT)))";
  std::string plan = "==>\n0 walk\nroot 1\n1 patrol -> m-patrol 0\n<==\n";
  EXPECT_EQ(messages(Task(domain, replaced(problem, "INIT", "(open r2)")).check(plan)),
            std::vector<std::string>{"task 1 (patrol): precondition (and (safe ?r) (open ?r)) of method m-patrol does "
                                     "not hold for any ?r"});
  EXPECT_TRUE(Task(domain, replaced(problem, "INIT", "(open r1)")).check(plan).valid());
}

TEST(Validator, NamesTheFirstTasksOfALongRootAndOneBrokenOrder) {
  // The initial task network is 14 pairs and then a tick; the plan does the tick (action 30) first.
  std::string tasks, root, actions = "30 tick\n", decompositions;
  for (int i = 0; i < 14; ++i) {
    tasks += " (pair)";
    actions += std::to_string(2 * i) + " tick\n" + std::to_string(2 * i + 1) + " tock\n";
    root += " " + std::to_string(100 + i);
    decompositions +=
        std::to_string(100 + i) + " pair -> m-pair " + std::to_string(2 * i) + " " + std::to_string(2 * i + 1) + "\n";
  }
  Task steps(steps_domain,
             "(define (problem s) (:domain steps) (:htn :ordered-subtasks (and" + tasks + " (tick))) (:init))");
  ValidationReport report = steps.check("==>\n" + actions + "root" + root + " 30\n" + decompositions + "<==\n");
  EXPECT_EQ(printed(report),
            std::vector<std::string>{"p.plan:31:1: error: root: tasks 100 101 102 103 104 105 106 107 108 109 110 111 "
                                     "... (15 in all) are not in an order that the initial task network allows\n"
                                     "problem.hddl:1:1: note: task 100 must come before task 30"});
}

TEST(Validator, WalksAHundredThousandNestedTasksWithoutRecursion) {
  Task steps(steps_domain, steps_problem("step"));
  const StepId depth = 100000;
  Plan plan;
  plan.actions = {{0, "tick", {}, {}}};
  plan.root = {1};
  for (StepId id = 1; id <= depth; ++id) {
    plan.decompositions.push_back({id, "step", {}, id == depth ? "m-leaf" : "m-down", {id == depth ? 0 : id + 1}, {}});
  }
  EXPECT_TRUE(steps.check(plan).valid());
  Plan read = read_plan(plan_to_string(plan, PlanFormat::Native), "deep.plan");
  EXPECT_TRUE(steps.check(read).valid());
  // Closed into a cycle: task depth lists task 1 again.
  plan.decompositions.back() = {depth, "step", {}, "m-down", {1}, {}};
  plan.actions.clear();
  EXPECT_EQ(messages(steps.check(plan)),
            (std::vector<std::string>{
                "task 1 (step): used 2 times (in root and in task 100000); each action and task must be used once",
                "task 100000 (step): subtask 1 is also one of its ancestors (a cycle of subtasks)"}));
}

TEST(Validator, GivesUpOnABindingSearchBeyondItsBudget) {
  Task steps(steps_domain, steps_problem("many"));
  std::string plan = "==>\n";
  std::string subtasks;
  for (int i = 0; i < 9; ++i) {
    plan += std::to_string(i) + " tick\n";
    subtasks += " " + std::to_string(i);
  }
  plan += "root 9\n9 many -> m-many" + subtasks + "\n<==\n";
  ValidationOptions options;
  options.max_binding_steps = 1000;
  EXPECT_EQ(messages(steps.check(plan, options)),
            std::vector<std::string>{"task 9 (many): gave up matching method m-many after 1000 candidate bindings"});
}

TEST(Validator, ListsAtMostTheConfiguredNumberOfErrors) {
  Task steps(steps_domain, steps_problem("pair"));
  std::string plan = "==>\n";
  for (int i = 0; i < 5; ++i) plan += std::to_string(i) + " tick\n";
  plan += "root\n<==\n";
  ValidationOptions options;
  options.max_errors = 2;
  ValidationReport report = steps.check(plan, options);
  EXPECT_EQ(report.error_count, 6u);
  EXPECT_EQ(printed(report),
            (std::vector<std::string>{"p.plan:2:1: error: action 0 (tick): not part of the decomposition (neither in "
                                      "root nor a subtask of any task)",
                                      "p.plan:3:1: error: action 1 (tick): not part of the decomposition (neither in "
                                      "root nor a subtask of any task)",
                                      "note: 4 more errors not listed"}));
}

// ---- beliefs (HATP perspective taking): methods decided by a believer --------------------------------------

// The cup is on the shelf; the human believes it is on the table, and sees what lies where it walks to. Where to
// fetch it from, and where to buy one, are the fetching and buying agent's own choices.
const char* errands_domain = R"(
(define (domain errands)
  (:requirements :typing :hierarchy :negative-preconditions :method-preconditions)
  (:types robot human - agent item place)
  (:predicates (at ?x - item ?p - place) (in ?a - agent ?p - place) (holding ?a - agent ?x - item)
               (sells ?p - place ?x - item))
  (:task fetch :parameters (?a - agent ?x - item))
  (:task buy :parameters (?a - agent ?x - item))
  (:method fetch-from :parameters (?a - agent ?x - item ?p - place) :task (fetch ?a ?x) :decided-by ?a
    :precondition (at ?x ?p) :ordered-subtasks (and (walk ?a ?p) (take ?a ?x ?p)))
  (:method buy-somewhere :parameters (?a - agent ?x - item ?p - place) :task (buy ?a ?x) :decided-by ?a
    :precondition (sells ?p ?x) :ordered-subtasks (pay ?a ?x))
  (:action walk :parameters (?a - agent ?p - place) :effect (in ?a ?p))
  (:action take :parameters (?a - agent ?x - item ?p - place) :precondition (and (in ?a ?p) (at ?x ?p))
    :effect (and (not (at ?x ?p)) (holding ?a ?x)))
  (:action pay :parameters (?a - agent ?x - item) :effect (holding ?a ?x))
  (:action tell :parameters (?r - robot ?h - human ?x - item) :actors (?r ?h) :informs (?h ?x))
  (:observe sees-items :parameters (?o - agent ?x - item ?p - place) :fact (at ?x ?p) :condition (in ?o ?p)))
)";

std::string errands_problem(const std::string& task, const std::string& beliefs) {
  const char* problem = R"(
    (define (problem cup) (:domain errands)
      (:objects robot1 - robot human1 - human cup - item table shelf - place)
      (:htn :parameters () :subtasks (and (t0 (TASK))))
      (:init (at cup shelf) (sells table cup) (sells shelf cup))
      (:beliefs human1 BELIEFS)))";
  return replaced(replaced(problem, "TASK", task), "BELIEFS", beliefs);
}

const char* cup_on_the_table = "(at cup table) (not (at cup shelf))";

TEST(ValidatorBeliefs, RefusesAMethodItsDeciderDoesNotBelieveThoughItsActionsAreBelievedWhenDone) {
  Task errands(errands_domain, errands_problem("fetch human1 cup", cup_on_the_table));
  std::string untold =
      "==>\n0 walk human1 shelf\n1 take human1 cup shelf\nroot 2\n2 fetch human1 cup -> fetch-from 0 1\n<==\n";
  EXPECT_EQ(printed(errands.check(untold)),
            std::vector<std::string>{"p.plan:5:1: error: task 2 (fetch human1 cup): its decider does not believe the "
                                     "precondition of method fetch-from: human1 believes not (at cup shelf)"});
  // The human sees the cup once on the shelf: the check of its actions alone accepts the plan.
  Task undecided(replaced(errands_domain, ":decided-by ?a", ""), errands_problem("fetch human1 cup", cup_on_the_table));
  EXPECT_TRUE(undecided.check(untold).valid()) << testing::PrintToString(printed(undecided.check(untold)));
  ValidationOptions truth_only;
  truth_only.beliefs = false;
  EXPECT_TRUE(errands.check(untold, truth_only).valid());
}

TEST(ValidatorBeliefs, ChecksADecidedMethodInTheBeliefsJustBeforeItsFirstAction) {
  Task errands(errands_domain, errands_problem("fetch human1 cup", cup_on_the_table));
  ValidationReport told = errands.check(
      "==>\n0 tell robot1 human1 cup\n1 walk human1 shelf\n2 take human1 cup shelf\nroot 3\n"
      "3 fetch human1 cup -> fetch-from 1 2\n<==\n");
  EXPECT_TRUE(told.valid()) << testing::PrintToString(printed(told));
  // Told on the way, the human chose the shelf before it knew.
  EXPECT_EQ(messages(errands.check("==>\n0 walk human1 shelf\n1 tell robot1 human1 cup\n2 take human1 cup shelf\n"
                                   "root 3\n3 fetch human1 cup -> fetch-from 0 2\n<==\n")),
            std::vector<std::string>{"task 3 (fetch human1 cup): its decider does not believe the precondition of "
                                     "method fetch-from: human1 believes not (at cup shelf)"});
}

TEST(ValidatorBeliefs, ChecksNoBeliefsOfADeciderWithoutABeliefState) {
  Task errands(errands_domain, errands_problem("fetch robot1 cup", cup_on_the_table));
  ValidationReport report = errands.check(
      "==>\n0 walk robot1 shelf\n1 take robot1 cup shelf\nroot 2\n2 fetch robot1 cup -> fetch-from 0 1\n<==\n");
  EXPECT_TRUE(report.valid()) << testing::PrintToString(printed(report));
}

TEST(ValidatorBeliefs, AcceptsADecidedMethodForAnyValueOfAPreconditionParameterThatIsTrueAndBelieved) {
  // Both places sell cups; the human believes only the shelf does. The plan does not say where it buys.
  std::string plan = "==>\n0 pay human1 cup\nroot 1\n1 buy human1 cup -> buy-somewhere 0\n<==\n";
  Task shelf(errands_domain, errands_problem("buy human1 cup", "(not (sells table cup))"));
  EXPECT_TRUE(shelf.check(plan).valid()) << testing::PrintToString(printed(shelf.check(plan)));
  Task nowhere(errands_domain,
               errands_problem("buy human1 cup", "(not (sells table cup)) (unknown (sells shelf cup))"));
  EXPECT_EQ(messages(nowhere.check(plan)),
            std::vector<std::string>{"task 1 (buy human1 cup): its decider does not believe the precondition of "
                                     "method buy-somewhere for any ?p: human1 believes not (sells table cup)"});
}

TEST(ValidatorBeliefs, RefusesTheAirbusPlanMadeWithoutBeliefsWhereTheHumanChoosesTheShelfUntold) {
  htn::Domain domain = htn::read_domain_file(test::source_path("domains/airbus/domain.hddl"));
  htn::Problem problem = htn::read_problem_file(test::source_path("problems/airbus/p1-beliefs.hddl"), domain);
  Plan believed = read_plan_file(test::source_path("tests/golden/plans/airbus-p1-beliefs-optimal.plan"));
  ValidationReport report = validate(domain, problem, believed);
  EXPECT_TRUE(report.valid()) << testing::PrintToString(printed(report));
  Plan untold = read_plan_file(test::source_path("tests/golden/plans/airbus-p1-beliefs-no-beliefs.plan"));
  // Walking to the shelf shows the human the bottle before it takes it: only the choice of the shelf is wrong.
  EXPECT_EQ(messages(validate(domain, problem, untold)),
            std::vector<std::string>{"task 13 (fetch human1 glue-bottle): its decider does not believe the "
                                     "precondition of method fetch-take: human1 believes not (at glue-bottle "
                                     "shelf)"});
  ValidationOptions truth_only;
  truth_only.beliefs = false;
  EXPECT_TRUE(validate(domain, problem, untold, truth_only).valid());
}

// ---- the IPC feature tests and their reference plans ----------------------------------------------------

struct Benchmark {
  htn::Domain domain;
  htn::Problem problem;

  Benchmark(const std::string& domain_file, const std::string& problem_file,
            const std::string& (*edit)(std::string&) = nullptr)
      : domain(htn::read_domain_file(test::benchmark_path("hddl/" + domain_file))), problem(read(problem_file, edit)) {}

  htn::Problem read(const std::string& problem_file, const std::string& (*edit)(std::string&)) const {
    std::string text = core::read_text_file(test::benchmark_path("hddl/" + problem_file));
    if (edit != nullptr) edit(text);
    return htn::read_problem(text, problem_file, domain);
  }

  ValidationReport check_file(const std::string& plan_file) const {
    return validate(domain, problem, read_plan_file(test::benchmark_path("hddl/" + plan_file)));
  }
  ValidationReport check(const std::string& plan_text) const {
    return validate(domain, problem, read_plan(plan_text, "variant.plan"));
  }
};

TEST(ValidatorBenchmarks, AcceptsTheFourReferencePlansOfTheFeatureTests) {
  SAPHARI_REQUIRE_BENCHMARKS();
  struct Case {
    const char *domain, *problem, *plan;
  };
  for (const Case& c :
       {Case{"feature-tests/forall-domain.hddl", "feature-tests/forall.hddl", "feature-tests/plans/forall.plan"},
        Case{"feature-tests/sortof-domain.hddl", "feature-tests/sortof.hddl", "feature-tests/plans/sortof.hddl"},
        Case{"feature-tests/only-primitive-domain.hddl", "feature-tests/only-primitive.hddl",
             "feature-tests/plans/only-primitive.plan"},
        Case{"feature-tests/empty-methods-empty-plan-domain.hddl", "feature-tests/empty-methods-empty-plan.hddl",
             "feature-tests/plans/empty-methods-empty-plan.plan"}}) {
    SCOPED_TRACE(c.plan);
    Benchmark benchmark(c.domain, c.problem);
    ValidationReport report = benchmark.check_file(c.plan);
    EXPECT_TRUE(report.valid()) << testing::PrintToString(printed(report));
    EXPECT_TRUE(report.diagnostics.empty());
  }
}

const std::string& without_foo_c(std::string& text) {
  text = replaced(text, "(foo c)", "");
  return text;
}

TEST(ValidatorBenchmarks, RejectsTheForallPlanWhenAnInstanceIsFalse) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Benchmark benchmark("feature-tests/forall-domain.hddl", "feature-tests/forall.hddl", without_foo_c);
  ValidationReport report = benchmark.check_file("feature-tests/plans/forall.plan");
  ASSERT_FALSE(report.diagnostics.empty());
  EXPECT_EQ(core::format(report.diagnostics[0]),
            test::benchmark_path("hddl/feature-tests/plans/forall.plan") +
                ":2:1: error: action 1 (noop): precondition (foo c) does not hold\n"
                "note: the plan is not executed further: the actions after it and the goal are not checked");
}

TEST(ValidatorBenchmarks, RejectsTheForallPlanWithoutItsAction) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Benchmark benchmark("feature-tests/forall-domain.hddl", "feature-tests/forall.hddl");
  EXPECT_EQ(printed(benchmark.check("==>\nroot 0\n0 task1 -> donothing\n<==\n")),
            std::vector<std::string>{"variant.plan:3:1: error: task 0 (task1): method donothing does not decompose it "
                                     "without subtasks\n" +
                                     test::benchmark_path("hddl/feature-tests/forall-domain.hddl") +
                                     ":12:11: note: method donothing has 1 subtask"});
}

const std::string& with_a_goal(std::string& text) {
  text = replaced(text, "\t(:init", "\t(:goal (and (foo a) (not (foo b))))\n\t(:init");
  return text;
}

TEST(ValidatorBenchmarks, RejectsTheForallPlanWhenAGoalAddedToItsProblemFails) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Benchmark benchmark("feature-tests/forall-domain.hddl", "feature-tests/forall.hddl", with_a_goal);
  EXPECT_EQ(messages(benchmark.check_file("feature-tests/plans/forall.plan")),
            std::vector<std::string>{"goal (not (foo b)) does not hold in the final state"});
}

TEST(ValidatorBenchmarks, RejectsAMethodThatNeedsOtherSubtasks) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Benchmark benchmark("feature-tests/abort-iteration-domain.hddl", "feature-tests/abort-iteration.hddl");
  EXPECT_TRUE(benchmark.check("==>\n0 noop a\nroot 1\n1 task1 -> dosomething 0\n<==\n").valid());
  EXPECT_EQ(messages(benchmark.check("==>\n0 noop a\nroot 1\n1 task1 -> iterate 0\n<==\n")),
            std::vector<std::string>{"task 1 (task1): method iterate does not decompose it into subtask 0"});
}

TEST(ValidatorBenchmarks, RejectsTheSortofPlanWithAnObjectOfTheWiderType) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Benchmark benchmark("feature-tests/sortof-domain.hddl", "feature-tests/sortof.hddl");
  EXPECT_EQ(messages(benchmark.check("==>\n1 noop b\nroot 0\n0 task1 -> donothing 1\n<==\n")),
            std::vector<std::string>{"task 0 (task1): method donothing does not decompose it into subtask 1"});
  EXPECT_EQ(messages(benchmark.check("==>\n1 noop c\nroot 0\n0 task1 -> donothing 1\n<==\n")),
            std::vector<std::string>{"action 1 (noop c): unknown object 'c'"});
}

TEST(ValidatorBenchmarks, AcceptsAForall2PlanForTheRightObjectOnly) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Benchmark benchmark("feature-tests/forall2-domain.hddl", "feature-tests/forall2.hddl");
  EXPECT_TRUE(benchmark.check("==>\n0 noop f\nroot 1\n1 task1 -> donothing 0\n<==\n").valid());
  EXPECT_EQ(messages(benchmark.check("==>\n0 noop e\nroot 1\n1 task1 -> donothing 0\n<==\n")),
            std::vector<std::string>{"action 0 (noop e): precondition (foo a e) does not hold"});
  EXPECT_EQ(messages(benchmark.check("==>\n0 noop a\nroot 1\n1 task1 -> donothing 0\n<==\n")),
            std::vector<std::string>{"action 0 (noop a): argument 1 (a) is not of type B"});
}

TEST(ValidatorBenchmarks, RejectsVariantsOfTheOnlyPrimitivePlan) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Benchmark benchmark("feature-tests/only-primitive-domain.hddl", "feature-tests/only-primitive.hddl");
  EXPECT_EQ(messages(benchmark.check("==>\n0 noop\n1 noop\nroot 0\n<==\n")),
            std::vector<std::string>{"action 1 (noop): not part of the decomposition (neither in root nor a subtask "
                                     "of any task)"});
  EXPECT_EQ(messages(benchmark.check("==>\nroot\n<==\n")),
            std::vector<std::string>{"root: an empty root does not match the initial task network"});
  EXPECT_EQ(messages(benchmark.check("==>\n0 noop x\nroot 0\n<==\n")),
            std::vector<std::string>{"action 0 (noop x): action noop takes 0 arguments, given 1"});
}

TEST(ValidatorBenchmarks, RejectsVariantsOfTheEmptyMethodPlan) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Benchmark benchmark("feature-tests/empty-methods-empty-plan-domain.hddl",
                      "feature-tests/empty-methods-empty-plan.hddl");
  EXPECT_EQ(messages(benchmark.check("==>\nroot 0\n0 task1 -> dosomething\n<==\n")),
            std::vector<std::string>{"task 0 (task1): unknown method 'dosomething'"});
  EXPECT_EQ(messages(benchmark.check("==>\nroot 0\n0 task1 -> donothing\n1 task1 -> donothing\n<==\n")),
            std::vector<std::string>{"task 1 (task1): not part of the decomposition (neither in root nor a subtask "
                                     "of any task)"});
}

TEST(ValidatorBenchmarks, AcceptsAHandWrittenTransportPlanAndRejectsItsVariants) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Benchmark benchmark("Transport/domain.hddl", "Transport/pfile01.hddl");
  std::string plan = fixture_text("transport-pfile01.plan");
  ValidationReport report = benchmark.check(plan);
  EXPECT_TRUE(report.valid()) << testing::PrintToString(printed(report));
  EXPECT_EQ(
      messages(benchmark.check(replaced(plan, "action 5 pick_up truck_0 city_loc_1 package_1 capacity_0 capacity_1",
                                        "action 5 pick_up truck_0 city_loc_1 package_1 capacity_1 capacity_0"))),
      std::vector<std::string>{"action 5 (pick_up truck_0 city_loc_1 package_1 capacity_1 capacity_0): "
                               "precondition (capacity_predecessor capacity_1 capacity_0) does not hold"});
  EXPECT_EQ(messages(benchmark.check(replaced(plan, "action 2 drive truck_0 city_loc_1 city_loc_0",
                                              "action 2 drive truck_0 city_loc_1 package_0"))),
            std::vector<std::string>{"action 2 (drive truck_0 city_loc_1 package_0): argument 3 (package_0) is not of "
                                     "type location"});
}

// ---- the annotations a plan states: costs, penalties and the schedule --------------------------------------

struct Airbus {
  htn::Domain domain = htn::read_domain_file(test::source_path("domains/airbus/domain.hddl"));

  htn::Problem problem(const std::string& name) const {
    return htn::read_problem_file(test::source_path("problems/airbus/" + name + ".hddl"), domain);
  }
  static std::string golden(const std::string& name) {
    return core::read_text_file(test::source_path("tests/golden/plans/" + name + ".plan"));
  }
  ValidationReport check(const std::string& problem_name, const std::string& plan_text) const {
    return validate(domain, problem(problem_name), read_plan(plan_text, "p.plan"));
  }
};

TEST(ValidatorAnnotations, AcceptsTheCostsAndScheduleOfEveryAirbusGoldenPlanAsWritten) {
  Airbus airbus;
  for (auto [problem, plan] : {std::pair{"p1", "airbus-p1-optimal"}, std::pair{"p2", "airbus-p2-optimal"},
                               std::pair{"p3", "airbus-p3-optimal"}, std::pair{"p3", "airbus-p3-first"},
                               std::pair{"p3", "airbus-p3-optimal-json"}, std::pair{"p4", "airbus-p4-optimal"},
                               std::pair{"p1-beliefs", "airbus-p1-beliefs-optimal"}}) {
    ValidationReport report = airbus.check(problem, Airbus::golden(plan));
    EXPECT_TRUE(report.diagnostics.empty()) << plan << ": " << testing::PrintToString(printed(report));
  }
}

TEST(ValidatorAnnotations, RefusesAStatedCostThatTheActionsAndPenaltiesDoNotAddUpTo) {
  Airbus airbus;
  std::string plan = replaced(Airbus::golden("airbus-p1-optimal"), "cost 23.6\n", "cost 1\n");
  EXPECT_EQ(printed(airbus.check("p1", plan)),
            std::vector<std::string>{"p.plan:5:1: error: the plan states cost 1 but its actions and penalties cost "
                                     "23.6"});
}

TEST(ValidatorAnnotations, RefusesEveryStatedNumberThatDiffersAtTheLineThatStatesIt) {
  Airbus airbus;
  std::string plan = Airbus::golden("airbus-p1-optimal");
  plan = replaced(plan, "action-cost 20\n", "action-cost 19\n");
  plan = replaced(plan, "penalty balance-effort 3.5\n", "penalty balance-effort 0\n");
  plan = replaced(plan, "makespan 28\n", "makespan 27.5\n");
  plan = replaced(plan, "cost=3 duration=6 start=1 end=7", "cost=3 duration=6 start=1 end=7.5");
  plan = replaced(plan, "cost=1 duration=1 start=17 end=18", "cost=0.5 duration=2 start=16 end=18");
  EXPECT_EQ(printed(airbus.check("p1", plan)),
            (std::vector<std::string>{
                "p.plan:6:1: error: the plan states action-cost 19 but its actions cost 20",
                "p.plan:9:1: error: the plan states penalty 0 for social rule balance-effort but its actions incur "
                "3.5",
                "p.plan:11:1: error: the plan states makespan 27.5 but its earliest schedule ends at 28",
                "p.plan:17:74: error: action 2 (move robot1 table work1): the plan states end=7.5 but the earliest "
                "schedule ends it at 7",
                "p.plan:21:51: error: action 6 (take robot1 bracket1 table): the plan states cost=0.5 but the action "
                "costs 1",
                "p.plan:21:60: error: action 6 (take robot1 bracket1 table): the plan states duration=2 but the "
                "action lasts 1",
                "p.plan:21:71: error: action 6 (take robot1 bracket1 table): the plan states start=16 but the "
                "earliest schedule starts it at 17"}));
}

TEST(ValidatorAnnotations, AcceptsNumbersWithinTheRoundingOfTheirSixDecimals) {
  Airbus airbus;
  std::string plan = replaced(Airbus::golden("airbus-p1-optimal"), "cost 23.6\n", "cost 23.6000004\n");
  EXPECT_TRUE(airbus.check("p1", plan).diagnostics.empty());
  plan = replaced(plan, "cost 23.6000004\n", "cost 23.600002\n");
  EXPECT_EQ(messages(airbus.check("p1", plan)),
            std::vector<std::string>{"the plan states cost 23.600002 but its actions and penalties cost 23.6"});
}

TEST(ValidatorAnnotations, LocatesAJsonPlansNumbersAtTheirValues) {
  Airbus airbus;
  std::string plan = replaced(Airbus::golden("airbus-p3-optimal-json"), "\"cost\": 65.175,", "\"cost\": 65,");
  EXPECT_EQ(printed(airbus.check("p3", plan)),
            std::vector<std::string>{"p.plan:9:11: error: the plan states cost 65 but its actions and penalties "
                                     "cost 65.175"});
}

TEST(ValidatorAnnotations, ComparesOnlyWhatThePlanStates) {
  Airbus airbus;
  // An IPC plan states no annotation; a native plan without its cost line states the others.
  Plan plan = read_plan(Airbus::golden("airbus-p1-optimal"), "p.plan");
  EXPECT_TRUE(airbus.check("p1", plan_to_string(plan, PlanFormat::Ipc)).diagnostics.empty());
  std::string without_cost = replaced(Airbus::golden("airbus-p1-optimal"), "cost 23.6\n", "");
  EXPECT_TRUE(airbus.check("p1", without_cost).diagnostics.empty());
  EXPECT_EQ(messages(airbus.check("p1", replaced(without_cost, "makespan 28\n", "makespan 2\n"))),
            std::vector<std::string>{"the plan states makespan 2 but its earliest schedule ends at 28"});
}

TEST(ValidatorAnnotations, RefusesAPenaltyForARuleTheDomainDoesNotHave) {
  Airbus airbus;
  std::string plan =
      replaced(Airbus::golden("airbus-p1-optimal"), "penalty human-waits 0\n", "penalty human-rests 0\n");
  EXPECT_EQ(printed(airbus.check("p1", plan)),
            std::vector<std::string>{"p.plan:8:1: error: the plan states a penalty for 'human-rests', which is not a "
                                     "social rule of domain airbus"});
}

}  // namespace
}  // namespace saphari::plan
