#include "saphari/trace/check.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_paths.hpp"

namespace saphari::trace {
namespace {

NodeEvent node(double t, const std::string& op, std::uint64_t id, std::uint64_t parent = 0) {
  return NodeEvent{.t = t, .op = op, .node = id, .parent = parent, .schema = "s", .kind = "concrete"};
}

// A trial made of `events`, ending with `outcome`, every event at line index + 2.
Trace trial(std::vector<Event> events, const std::string& outcome = "achieved") {
  Trace trace;
  trace.file = "t.trace";
  trace.events.push_back(TrialBegin{.t = 0, .trial = 0, .seed = 1});
  for (Event& e : events) trace.events.push_back(std::move(e));
  trace.events.push_back(TrialEnd{.t = 100, .trial = 0, .outcome = outcome});
  for (std::size_t i = 0; i < trace.events.size(); ++i) trace.lines.push_back(static_cast<std::uint32_t>(i + 2));
  return trace;
}

std::vector<std::string> errors(const Trace& trace) {
  std::vector<std::string> texts;
  for (const core::Diagnostic& d : check(trace).errors) texts.push_back(core::format(d));
  return texts;
}

using Texts = std::vector<std::string>;

TEST(TraceCheck, FindsTheSampleTraceConsistent) {
  CheckReport report = check_file(saphari::test::source_path("tests/data/trace/two-trials.trace"));
  EXPECT_TRUE(report.consistent());
  EXPECT_EQ(report.trials, 2u);
  EXPECT_EQ(report.events, 25u);
}

TEST(TraceCheck, RefusesTimeThatGoesBackWithinATrial) {
  EXPECT_EQ(errors(trial({WmvChange{.t = 2, .name = "x"}, WmvChange{.t = 1.5, .name = "x"}})),
            (Texts{"t.trace:4:1: error: time goes back: t 1.5 after t 2\nt.trace:3:1: note: t 2 here"}));
}

TEST(TraceCheck, LetsTimeStartAgainInTheNextTrial) {
  Trace trace = trial({WmvChange{.t = 5, .name = "x"}});
  Trace second = trial({WmvChange{.t = 1, .name = "x"}});
  trace.events.insert(trace.events.end(), second.events.begin(), second.events.end());
  trace.lines.clear();
  for (std::size_t i = 0; i < trace.events.size(); ++i) trace.lines.push_back(static_cast<std::uint32_t>(i + 2));
  EXPECT_EQ(errors(trace), Texts{});
}

TEST(TraceCheck, RefusesANodeThatWasNotAllocated) {
  EXPECT_EQ(errors(trial({Dispatch{.t = 1, .behaviour = "go(a)", .node = 4},
                          Completion{.t = 2, .behaviour = "go(a)", .node = 4, .outcome = "done"}})),
            (Texts{"t.trace:3:1: error: the dispatch of go(a) names node 4, which was not allocated",
                   "t.trace:4:1: error: the completion of go(a) names node 4, which was not allocated"}));
}

TEST(TraceCheck, RefusesANodeUsedAfterItsRemoval) {
  EXPECT_EQ(
      errors(trial({node(0, "allocated", 1), node(1, "removed", 1),
                    Activation{.t = 2, .behaviour = "b", .node = 1, .released = true},
                    Contention{.t = 2, .resource = "r", .candidates = {{"b", 1, 1, true, false}}, .winner = "b"}})),
      (Texts{"t.trace:5:1: error: the activation of b names node 1, which was removed\n"
             "t.trace:4:1: note: node 1 is removed here",
             "t.trace:6:1: error: contention candidate b names node 1, which was removed\n"
             "t.trace:4:1: note: node 1 is removed here"}));
}

TEST(TraceCheck, RefusesAnIdAllocatedTwiceOrOutOfOrderAndAnUnknownParent) {
  EXPECT_EQ(errors(trial({node(0, "allocated", 2), node(0, "allocated", 2), node(0, "allocated", 1),
                          node(0, "allocated", 3, 9)})),
            (Texts{"t.trace:4:1: error: node 2 is allocated again: ids are never reused\n"
                   "t.trace:3:1: note: node 2 is allocated here",
                   "t.trace:5:1: error: node 1 is allocated after node 2: ids are allocated in increasing order",
                   "t.trace:6:1: error: the allocation of node 3 names node 9, which was not allocated"}));
}

TEST(TraceCheck, AllowsAnActivationOfNoReleasedNode) {
  EXPECT_EQ(errors(trial({Activation{.t = 1, .behaviour = "b", .node = 0}})), Texts{});
}

TEST(TraceCheck, RefusesADispatchWithoutCompletionInATrialThatWasAchieved) {
  std::vector<Event> events{node(0, "allocated", 1), Dispatch{.t = 1, .behaviour = "go(a)", .node = 1}};
  EXPECT_EQ(errors(trial(events)),
            (Texts{"t.trace:5:1: error: trial 0 ends \"achieved\" while go(a) (node 1) has no completion\n"
                   "t.trace:4:1: note: it is dispatched here"}));
  EXPECT_EQ(errors(trial(events, "time-limit")), Texts{});
  EXPECT_EQ(errors(trial(events, "stuck")), Texts{});
}

TEST(TraceCheck, RefusesACompletionWithoutDispatchOrOfAnotherBehaviour) {
  EXPECT_EQ(errors(trial({node(0, "allocated", 1), Completion{.t = 1, .behaviour = "go(a)", .node = 1},
                          Dispatch{.t = 2, .behaviour = "go(a)", .node = 1},
                          Completion{.t = 3, .behaviour = "go(b)", .node = 1}})),
            (Texts{"t.trace:4:1: error: completion of go(a) (node 1), which was not dispatched",
                   "t.trace:6:1: error: completion of go(b) for node 1, which was dispatched as go(a)\n"
                   "t.trace:5:1: note: the dispatch is here"}));
}

TEST(TraceCheck, RefusesASelectionOrWinnerOutsideTheCandidates) {
  EXPECT_EQ(errors(trial({Decision{.t = 1, .selected = "x", .candidates = {{"y", "red:1", 1, true, true}}},
                          Contention{.t = 1, .resource = "r", .candidates = {}, .winner = "x"}})),
            (Texts{"t.trace:3:1: error: decision selects x, which is not among its candidates",
                   "t.trace:4:1: error: contention won by x, which is not among its candidates"}));
}

TEST(TraceCheck, RefusesATaskOnADialogueMoveThatIsNoExecute) {
  EXPECT_EQ(errors(trial({DialogueMove{.t = 1, .move = "confirm/bring-glue", .task = "bring(glue,operator)"}})),
            (Texts{"t.trace:3:1: error: dialogue move confirm/bring-glue allocates task bring(glue,operator): only an "
                   "execute/ move allocates one"}));
}

TEST(TraceCheck, AcceptsDialogueMovesWithATaskOnlyOnAnExecute) {
  EXPECT_EQ(errors(trial({DialogueMove{.t = 0, .move = "ask"}, DialogueMove{.t = 1, .move = "confirm/bring-glue"},
                          DialogueMove{.t = 2, .move = "execute/bring-glue", .task = "bring(glue,operator)"},
                          DialogueMove{.t = 3, .move = "execute/bring-glue"}})),
            Texts{});
}

TEST(TraceCheck, RefusesADialogueMoveWhoseTimeGoesBack) {
  EXPECT_EQ(errors(trial({WmvChange{.t = 2, .name = "x"}, DialogueMove{.t = 1.5, .move = "ask"}})),
            (Texts{"t.trace:4:1: error: time goes back: t 1.5 after t 2\nt.trace:3:1: note: t 2 here"}));
}

TEST(TraceCheck, RefusesAnAchievedTrialWhosePlanIsNeitherDoneNorReplaced) {
  EXPECT_EQ(errors(trial({Supervision{.t = 0, .kind = "goal", .detail = "plan red (4 steps)"}})),
            (Texts{"t.trace:4:1: error: trial 0 ends \"achieved\" while plan red is neither done nor replaced\n"
                   "t.trace:3:1: note: plan red is announced here"}));
  EXPECT_EQ(errors(trial({Supervision{.t = 0, .kind = "goal", .detail = "plan red (0 steps)"},
                          Supervision{.t = 5, .kind = "plan-done", .detail = "red"}})),
            Texts{});
  EXPECT_EQ(errors(trial({Supervision{.t = 0, .kind = "goal", .detail = "plan red (4 steps)"},
                          Supervision{.t = 5, .kind = "plan-repair", .detail = "a plan step failed"}})),
            Texts{});
  EXPECT_EQ(errors(trial({Supervision{.t = 0, .kind = "goal", .detail = "plan red (4 steps)"}}, "stuck")), Texts{});
}

// traces/airbus/p1-replan.trace had `plan-done replan1` at 22.04 s, its only step (the human's) observed at 29.00 s.
TEST(TraceCheck, RefusesAPlanDoneBeforeItsStepsAreFinished) {
  const Event goal = Supervision{.t = 0, .kind = "goal", .detail = "plan red (2 steps)"};
  NodeEvent step1 = node(0, "allocated", 1);
  step1.detail = "red:1";
  NodeEvent step2 = node(0, "allocated", 2);
  step2.detail = "red:2";
  NodeEvent accomplished = node(1, "removed", 1);
  accomplished.detail = "accomplished";
  const Event done = Supervision{.t = 9, .kind = "plan-done", .detail = "red"};
  EXPECT_EQ(errors(trial({goal, step1, step2, accomplished, done})),
            (Texts{"t.trace:7:1: error: plan red is done before its step red:2 is finished (completed, observed, "
                   "implied or substituted)\n"
                   "t.trace:3:1: note: plan red is announced here"}));
  // A step another's observed step implied is finished too, node or not.
  const Event implied =
      Supervision{.t = 2, .kind = "observed", .detail = "move(h,a,b) node 2 red:2, implied by take(h,o) node 3"};
  EXPECT_EQ(errors(trial({goal, step1, step2, accomplished, implied, done})), Texts{});
  NodeEvent removed2 = node(2, "removed", 2);
  removed2.detail = "parent-accomplished";
  EXPECT_EQ(errors(trial({goal, step1, step2, accomplished, removed2, done})), Texts{});
}

TEST(TraceCheck, RefusesAPlanStepOutsideItsPlan) {
  const Event goal = Supervision{.t = 0, .kind = "goal", .detail = "plan red (2 steps)"};
  const Event done = Supervision{.t = 9, .kind = "plan-repair", .detail = "a plan step failed"};
  EXPECT_EQ(errors(trial({goal, node(0, "allocated", 1),
                          Dispatch{.t = 1, .behaviour = "go(a)", .node = 1, .plan_step = "red:3"},
                          Completion{.t = 2, .behaviour = "go(a)", .node = 1, .outcome = "done"}, done})),
            (Texts{"t.trace:5:1: error: the dispatch of go(a) names plan step red:3, but plan red has 2 steps\n"
                   "t.trace:3:1: note: plan red is announced here"}));
  EXPECT_EQ(errors(trial({goal, Supervision{.t = 1, .kind = "observed", .detail = "take(h,o) node 4 red:0"}, done})),
            (Texts{"t.trace:4:1: error: an observed action names plan step red:0, but plan red has 2 steps\n"
                   "t.trace:3:1: note: plan red is announced here"}));
}

TEST(TraceCheck, StopsAtTheErrorLimit) {
  std::vector<Event> events;
  for (int i = 0; i < 10; ++i) events.push_back(Dispatch{.t = 1, .behaviour = "b", .node = 5});
  Trace trace = trial(events, "stuck");
  CheckReport report = check(trace, 3);
  EXPECT_EQ(report.errors.size(), 3u);
  EXPECT_TRUE(report.truncated);
}

TEST(TraceCheck, ReportsEveryInconsistencyOfAFile) {
  std::ifstream in(saphari::test::source_path("tests/data/trace/inconsistent.trace"));
  CheckReport report = check(read_trace(in, "tests/data/trace/inconsistent.trace"));
  std::string text;
  for (const core::Diagnostic& d : report.errors) text += core::format(d) + "\n";
  std::ifstream expected(saphari::test::source_path("tests/data/trace/inconsistent.check.expected"));
  std::stringstream contents;
  contents << expected.rdbuf();
  EXPECT_EQ(text, contents.str());
}

}  // namespace
}  // namespace saphari::trace
