#include "saphari/trace/summary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "saphari/core/diagnostic.hpp"
#include "test_paths.hpp"

namespace saphari::trace {
namespace {

std::string text_of(const Summary& summary, const SummaryOptions& options = {}) {
  std::ostringstream out;
  write_summary(out, summary, options);
  return out.str();
}

std::string expected(const char* name) {
  std::ifstream in(test::source_path(name), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Summary hand_written() { return summarize(read_trace_file(test::source_path("tests/data/trace/summary.trace"))); }

TEST(Summary, OfAHandWrittenTraceIsPinnedWordForWord) {
  EXPECT_EQ(text_of(hand_written()), expected("tests/data/trace/summary.expected"));
}

TEST(Summary, CountsEachPlanStepOnceByWhoDidIt) {
  Summary s = hand_written();
  ASSERT_EQ(s.trials.size(), 2u);
  ASSERT_EQ(s.trials[0].plans.size(), 1u);
  const PlanSummary& p = s.trials[0].plans[0];
  EXPECT_EQ(p.name, "assembly");
  EXPECT_EQ(p.steps, 5u);
  EXPECT_EQ(p.by_robot, 3u) << "steps 1 and 5 dispatched, step 2 substituted; the failed attach not counted";
  EXPECT_EQ(p.substituted, 1u);
  EXPECT_EQ(p.by_others, 2u) << "steps 3 and 4; the human's take is no plan step";
  EXPECT_EQ(p.left(), 0u);
  EXPECT_EQ(p.done_at, 10.1);
  EXPECT_EQ(s.trials[1].plans[0].left(), 4u);
  EXPECT_FALSE(s.trials[1].plans[0].done_at.has_value());
}

TEST(Summary, SaysWhatTheHumansCameToBelieveAndWhatTheyCouldNotDo) {
  Summary s = summarize(read_trace_file(test::source_path("traces/airbus/p1-beliefs-untold.trace")));
  ASSERT_EQ(s.trials.size(), 1u);
  std::vector<std::string> said;
  for (const SummaryItem& i : s.trials[0].humans) said.push_back(i.what + " " + i.detail);
  auto has = [&](const std::string& text) { return std::find(said.begin(), said.end(), text) != said.end(); };
  EXPECT_TRUE(has("human1 does not know where glue-bottle is"));
  EXPECT_TRUE(has("human1 blocked: glue-bottle"));
  EXPECT_TRUE(has("human1 believes robot1 holds glue-bottle")) << "it sees the robot bring the bottle";
  EXPECT_TRUE(has("human1 believes glue-bottle at work1"));
  EXPECT_NE(text_of(s).find("  humans: "), std::string::npos);
  EXPECT_EQ(text_of(hand_written()).find("humans:"), std::string::npos) << "a trace without them has no line";
}

TEST(Summary, SplitsASubstitutionIntoItsActionsAndNotesWhenTheStepWasDone) {
  Summary summary = hand_written();
  const TrialSummary& trial = summary.trials[0];
  ASSERT_EQ(trial.substitutions.size(), 1u);
  const Substitution& s = trial.substitutions[0];
  EXPECT_EQ(s.t, 4);
  EXPECT_EQ(s.substitute, "place(robot1,glue,bench)");
  EXPECT_EQ(s.replaced, "handover(robot1,glue,human1)");
  EXPECT_EQ(s.plan_step, "assembly:2");
  EXPECT_EQ(s.watching, "take(human1,glue,bench)");
  EXPECT_EQ(s.done_at, 5);
}

TEST(Summary, KeepsASubstitutionDetailOfAnotherFormWhole) {
  SummaryBuilder builder;
  builder.add(TrialBegin{}, "t");
  builder.add(Supervision{.t = 1, .kind = "substitution", .detail = "something new"}, "t");
  builder.add(TrialEnd{.t = 2, .outcome = "achieved"}, "t");
  ASSERT_EQ(builder.result().trials.at(0).substitutions.size(), 1u);
  EXPECT_EQ(builder.result().trials[0].substitutions[0], (Substitution{.t = 1, .substitute = "something new"}));
}

TEST(Summary, ListsInterruptionsFailuresAndTheTimelineWithOutcomes) {
  Summary s = hand_written();
  const TrialSummary& trial = s.trials[0];
  EXPECT_EQ(trial.interruptions, (std::vector<SummaryItem>{{4, "handover(robot1,glue,human1)",
                                                            "another behaviour won: place(robot1,glue,bench)"}}));
  EXPECT_EQ(trial.failures,
            (std::vector<SummaryItem>{{7, "attach(robot1,bracket,slot1,bench)", "bracket is not held"}}));
  ASSERT_EQ(trial.timeline.size(), 5u);
  EXPECT_EQ(trial.timeline[1].outcome, "interrupted");
  EXPECT_EQ(trial.timeline[2].plan_step, "");
  EXPECT_EQ(trial.timeline[3].outcome, "failed");
  EXPECT_EQ(s.trials[1].timeline.back().outcome, "") << "the trial ended stuck before it completed";
}

TEST(Summary, ListsUnknownSupervisionKindsByNameAndRepairsByKind) {
  Summary s = hand_written();
  EXPECT_EQ(s.trials[1].other.at("gaze"),
            (std::vector<SummaryItem>{{1.5, "looking at human1", ""}, {2.05, "looking at the table", ""}}));
  EXPECT_EQ(s.trials[0].repairs.at(0).detail, "action");
  EXPECT_EQ(s.trials[1].repairs.at(0).detail, "plan");
  EXPECT_EQ(s.trials[1].tasks, std::vector<std::string>{"tidy(robot1,bench)"});
}

TEST(Summary, ShowsAtMostMaxEntriesPerListThenHowManyMore) {
  std::string text = text_of(hand_written(), SummaryOptions{.max_entries = 2});
  EXPECT_NE(text.find("  timeline: 0.03 take(robot1,glue,table) \u00b7 1.06 handover(robot1,glue,human1) "
                      "(interrupted) \u00b7\n            ... and 3 more\n"),
            std::string::npos)
      << text;
  std::string all = text_of(hand_written(), SummaryOptions{.max_entries = 0, .width = 1000});
  EXPECT_NE(all.find(" \u00b7 8.10 attach(robot1,bracket,slot1,bench)\n"), std::string::npos) << all;
  EXPECT_EQ(all.find("more"), std::string::npos);
}

TEST(Summary, WrapsLinesBeforeTheWidthWithoutSplittingAnEntryOrATime) {
  std::string text = text_of(hand_written(), SummaryOptions{.width = 60});
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::size_t columns = 0;
    for (char c : line) columns += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    // A line over the width holds one piece that is longer by itself: after its indent, no break.
    if (columns > 60) {
      std::size_t start = line.find_first_not_of(' ');
      EXPECT_EQ(line.find(" \u00b7 ", start), std::string::npos) << line;
    }
  }
  EXPECT_NE(text.find("at 4.00 s"), std::string::npos) << "a time is never split";
  EXPECT_EQ(text.find("at\n"), std::string::npos);
}

TEST(Summary, OneTrialHasNoTotalsLineAndSeveralHave) {
  Summary s = hand_written();
  EXPECT_NE(text_of(s).find("\n\n2 trials: achieved 1, stuck 1, time-limit 0\n"), std::string::npos);
  s.trials.pop_back();
  EXPECT_EQ(text_of(s).find("trials:"), std::string::npos);
  s.trials.push_back(s.trials[0]);
  s.trials.back().outcome = "aborted";
  EXPECT_NE(text_of(s).find("2 trials: achieved 1, stuck 0, time-limit 0, aborted 1\n"), std::string::npos);
}

TEST(Summary, NamesTheInputBeforeEachTrialWhenAsked) {
  std::string text = text_of(hand_written(), SummaryOptions{.show_files = true});
  EXPECT_EQ(text.rfind(test::source_path("tests/data/trace/summary.trace") + ": trial 0 (seed 3): achieved", 0), 0u)
      << text;
}

TEST(Summary, OfTheAirbusHandoverToPlaceRunShowsThePlaceForTheHandover) {
  Summary s = summarize(read_trace_file(test::source_path("traces/airbus/p2-handover-to-place.trace")));
  ASSERT_EQ(s.trials.size(), 1u);
  const TrialSummary& trial = s.trials[0];
  ASSERT_EQ(trial.substitutions.size(), 1u);
  EXPECT_EQ(trial.substitutions[0].substitute, "place(robot1,'glue-bottle',work1)");
  EXPECT_EQ(trial.substitutions[0].replaced, "handover(robot1,'glue-bottle',human1)");
  ASSERT_EQ(trial.plans.size(), 1u);
  EXPECT_EQ(trial.plans[0].by_robot + trial.plans[0].by_others, trial.plans[0].steps);
  EXPECT_EQ(trial.plans[0].substituted, 1u);
  std::string text = text_of(s);
  EXPECT_NE(text.find("  substituted: place(robot1,'glue-bottle',work1) for handover(robot1,'glue-bottle',human1)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("(1 substituted)"), std::string::npos) << text;
}

// A trial of four dialogue moves: the first heard nothing, the second was a surprise, the last an execute.
Summary dialogue_trial() {
  SummaryBuilder builder;
  builder.add(TrialBegin{.t = 0, .trial = 0, .seed = 5}, "t");
  builder.add(DialogueMove{.t = 0, .belief = "idle", .probability = 1, .move = "wait"}, "t");
  builder.add(DialogueMove{.t = 0.5,
                           .heard = "point=bracket1,conf=high",
                           .belief = "idle",
                           .probability = 0.8,
                           .move = "ask",
                           .surprise = true},
              "t");
  builder.add(DialogueMove{.t = 1,
                           .heard = "speech=bring-bracket-1,conf=low",
                           .belief = "requested/bring-bracket-1",
                           .probability = 0.55,
                           .move = "confirm/bring-bracket-1"},
              "t");
  builder.add(DialogueMove{.t = 2.25,
                           .heard = "reply=yes,conf=high",
                           .belief = "confirmed/bring-bracket-1",
                           .probability = 0.9712,
                           .move = "execute/bring-bracket-1",
                           .task = "bring(bracket1,operator)"},
              "t");
  builder.add(TrialEnd{.t = 3, .trial = 0, .outcome = "achieved"}, "t");
  return builder.result();
}

TEST(Summary, ListsEveryDialogueMoveWithWhatWasHeardTheMoveAndTheLikeliestState) {
  EXPECT_EQ(text_of(dialogue_trial(), SummaryOptions{.width = 1000}),
            "trial 0 (seed 5): achieved at 3.00 s, 0 dispatches, robot drove 0.00 m\n"
            "  dialogue: 0.00 s -> wait (idle 1.00)\n"
            "  dialogue: 0.50 s heard point=bracket1,conf=high (surprise: belief restarted from b0) -> ask (idle "
            "0.80)\n"
            "  dialogue: 1.00 s heard speech=bring-bracket-1,conf=low -> confirm/bring-bracket-1 "
            "(requested/bring-bracket-1 0.55)\n"
            "  dialogue: 2.25 s heard reply=yes,conf=high -> execute/bring-bracket-1: bring(bracket1,operator) "
            "(confirmed/bring-bracket-1 0.97)\n"
            "  substituted: none\n"
            "  interrupted: none\n"
            "  failed: none\n"
            "  repaired: none\n"
            "  timeline: none\n");
}

TEST(Summary, WrapsADialogueMoveAtSpacesNeverInsideItsTimeOrItsStateAndProbability) {
  std::string text = text_of(dialogue_trial());
  EXPECT_NE(text.find("  dialogue: 0.50 s heard point=bracket1,conf=high (surprise: belief restarted from b0) -> ask\n"
                      "            (idle 0.80)\n"
                      "  dialogue: 1.00 s heard speech=bring-bracket-1,conf=low -> confirm/bring-bracket-1\n"
                      "            (requested/bring-bracket-1 0.55)\n"),
            std::string::npos)
      << text;
}

TEST(Summary, ShowsAtMostMaxEntriesDialogueMovesThenHowManyMore) {
  std::string text = text_of(dialogue_trial(), SummaryOptions{.max_entries = 2, .width = 1000});
  EXPECT_NE(text.find("  dialogue: 0.50 s heard point=bracket1,conf=high (surprise: belief restarted from b0) -> ask "
                      "(idle 0.80)\n  dialogue: ... and 2 more\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("confirm/"), std::string::npos) << text;
}

TEST(Summary, KeepsTheDialogueMovesOfEachTrialInOrder) {
  Summary s = dialogue_trial();
  ASSERT_EQ(s.trials.at(0).dialogue.size(), 4u);
  EXPECT_EQ(s.trials[0].dialogue[3].task, "bring(bracket1,operator)");
  EXPECT_TRUE(s.trials[0].dialogue[1].surprise);
}

TEST(Summary, HasNoDialogueLineForATrialWithoutDialogueMoves) {
  EXPECT_EQ(text_of(hand_written()).find("dialogue"), std::string::npos);
}

TEST(SummaryBuilder, RefusesAnEventOutsideATrial) {
  SummaryBuilder builder;
  EXPECT_THROW(builder.add(Dispatch{}, "t"), std::invalid_argument);
  builder.add(TrialBegin{}, "t");
  EXPECT_THROW(builder.add(TrialBegin{}, "t"), std::invalid_argument);
}

TEST(Summary, OfFilesRefusesABadTraceWithItsDiagnostic) {
  EXPECT_THROW(summarize_files({test::source_path("tests/data/trace/bad/trial-without-end.trace")}), core::InputError);
}

}  // namespace
}  // namespace saphari::trace
