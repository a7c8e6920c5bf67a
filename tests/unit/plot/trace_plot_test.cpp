// trace::plot_trace on the golden Airbus trace where the robot places the glue bottle instead of handing it over
// (the seed's Figure 15 C): the handover's emphasis falls as the human walks away, and place wins.

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "cli_test.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/plot/chart.hpp"
#include "saphari/trace/plot.hpp"
#include "test_paths.hpp"

namespace saphari::trace {
namespace {

const char* handover_to_place = "traces/airbus/p2-handover-to-place.trace";
const char* handover = "handover(robot1,'glue-bottle',human1)";
const char* place = "place(robot1,'glue-bottle',work1)";

TracePlot plot_of(const PlotOptions& options) { return plot_trace_file(test::source_path(handover_to_place), options); }

std::string svg_of(const plot::Chart& chart) {
  std::ostringstream out;
  plot::write_svg(out, chart);
  return out.str();
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

// The last value of `series` at or before time t.
double value_at(const plot::Series& series, double t) {
  double value = -1;
  for (const plot::Point& p : series.points) {
    if (p.x <= t) value = p.y;
  }
  return value;
}

std::string error_of(const PlotOptions& options) {
  try {
    plot_trace_file(handover_to_place, options);
  } catch (const core::InputError& error) {
    return core::format(error.diagnostic());
  }
  return "no error";
}

TEST(TextMatches, IsAGlobWithStarOrQuestionMarkElseASubstring) {
  EXPECT_TRUE(text_matches(handover, "handover*"));
  EXPECT_TRUE(text_matches(handover, "*human1)"));
  EXPECT_TRUE(text_matches(handover, "hand?ver(*,*)"));
  EXPECT_FALSE(text_matches(handover, "over*"));
  EXPECT_TRUE(text_matches(handover, "glue-bottle"));
  EXPECT_FALSE(text_matches(handover, "place"));
  EXPECT_TRUE(text_matches("", "*"));
}

TEST(PlotTrace, DrawsTheHandoversEmphasisFallingUntilPlaceWins) {
  TracePlot p = plot_of({.patterns = {"handover*", "place*"}});
  ASSERT_EQ(p.chart.panels.size(), 2u);
  const plot::Panel& inverse_e = p.chart.panels[0];
  const plot::Panel& mu = p.chart.panels[1];
  ASSERT_EQ(inverse_e.series.size(), 2u);
  EXPECT_EQ(inverse_e.series[0].name, handover);  // node 22
  EXPECT_EQ(inverse_e.series[1].name, place);     // node 23
  EXPECT_EQ(mu.series[0].name, handover);
  EXPECT_TRUE(p.notes.empty());

  // Markers: the handover dispatched at 7.10 s, then place at 9.23 s, the winner that interrupted it.
  auto marker = [&](const std::string& label) {
    return std::find_if(p.chart.markers.begin(), p.chart.markers.end(),
                        [&](const plot::Marker& m) { return m.label == label; });
  };
  ASSERT_NE(marker(handover), p.chart.markers.end());
  ASSERT_NE(marker(place), p.chart.markers.end());
  const double handover_won = marker(handover)->x;
  const double place_won = marker(place)->x;
  EXPECT_NEAR(handover_won, 7.10, 1e-9);
  EXPECT_NEAR(place_won, 9.23, 1e-9);

  // While the handover holds, its emphasis is the higher (its 1/e the lower); the human walks away, its 1/e rises
  // past place's, and place wins. Place's own 1/e stays where the table put it.
  const plot::Series& handover_inverse_e = inverse_e.series[0];
  const plot::Series& place_inverse_e = inverse_e.series[1];
  EXPECT_LT(value_at(handover_inverse_e, handover_won + 0.05), value_at(place_inverse_e, handover_won + 0.05));
  EXPECT_GT(value_at(handover_inverse_e, place_won - 0.01), value_at(place_inverse_e, place_won - 0.01));
  EXPECT_GT(handover_inverse_e.points.back().y, 4 * handover_inverse_e.points.front().y);
  EXPECT_DOUBLE_EQ(value_at(place_inverse_e, place_won), 0.025);
  // mu: the handover's plan bonus decays from 8 to 4, place's rises from 3 to 4.
  EXPECT_DOUBLE_EQ(mu.series[0].points.front().y, 8);
  EXPECT_DOUBLE_EQ(value_at(mu.series[0], place_won), 4);
  EXPECT_DOUBLE_EQ(mu.series[1].points.front().y, 3);
}

TEST(PlotTrace, WritesAnSvgWithBothSeriesInBothPanelsAndThePlaceMarker) {
  std::string svg = svg_of(plot_of({.patterns = {"handover*", "place*"}}).chart);
  EXPECT_EQ(count(svg, "<svg "), 1u);
  EXPECT_EQ(count(svg, "<g class=\"panel\""), 2u);
  EXPECT_EQ(count(svg, "<polyline class=\"series\""), 4u);
  EXPECT_EQ(count(svg, "class=\"legend-entry\""), 2u);
  EXPECT_NE(svg.find(">1/e (1 / emphasis)</text>"), std::string::npos);
  EXPECT_NE(svg.find("class=\"marker-label\""), std::string::npos);
  std::string markers = svg.substr(svg.find("<g class=\"markers\">"));
  EXPECT_LT(markers.find(">handover(robot1,&apos;glue-bottle&apos;,human1)</text>"),
            markers.find(">place(robot1,&apos;glue-bottle&apos;,work1)</text>"));
}

TEST(PlotTrace, GivesTheSameBytesTwiceAndTheCommittedFigure) {
  std::string first = svg_of(plot_of({.patterns = {"handover*", "place*"}}).chart);
  // EXPECT_TRUE, not EXPECT_EQ: a difference would print two whole SVG documents.
  EXPECT_TRUE(first == svg_of(plot_of({.patterns = {"handover*", "place*"}}).chart));
  EXPECT_TRUE(first == test::read_file(test::source_path("docs/figures/handover-to-place.svg")))
      << "docs/figures/handover-to-place.svg is out of date: regenerate it with\n  trace-replay plot "
      << handover_to_place << " --match 'handover*' --match 'place*' -o docs/figures/handover-to-place.svg";
}

// In the hostile run, take(bracket1) (node 23) is activated once, at 22.02 s, and take(glue-bottle) (node 14)
// twice, 0.02 s apart over a 22 s axis: less than a pixel. trace-replay(1) promises a point at each activation.
TEST(PlotTrace, DrawsADotAtEachActivationSoThatANodeActivatedOnceShows) {
  TracePlot p = plot_trace_file(test::source_path("traces/airbus/p1-hostile.trace"),
                                {.nodes = {23, 14}, .value = PlotValue::Emphasis});
  ASSERT_EQ(p.chart.panels.size(), 1u);
  ASSERT_EQ(p.chart.panels[0].series.size(), 2u);
  EXPECT_EQ(p.chart.panels[0].series[0].points.size(), 1u);
  EXPECT_EQ(p.chart.panels[0].series[1].points.size(), 2u);
  const std::string svg = svg_of(p.chart);
  for (const auto& [series, dots] : {std::pair{"0", 1u}, std::pair{"1", 2u}}) {
    const std::string open = std::string("<g class=\"dots\" data-series=\"") + series + "\"";
    const std::size_t at = svg.find(open);
    ASSERT_NE(at, std::string::npos) << "series " << series << " has no dots:\n" << svg;
    EXPECT_EQ(count(svg.substr(at, svg.find("</g>", at) - at), "<circle "), dots) << "series " << series;
  }
}

TEST(PlotTrace, PlotsTheNodesGivenByIdInTheirOrderNamingSharedTextsById) {
  TracePlot p = plot_of({.nodes = {35, 23, 25}, .value = PlotValue::Emphasis});
  ASSERT_EQ(p.chart.panels.size(), 1u);
  ASSERT_EQ(p.chart.panels[0].series.size(), 3u);
  EXPECT_EQ(p.chart.panels[0].series[0].name, "move(robot1,table,work1) #35");
  EXPECT_EQ(p.chart.panels[0].series[1].name, place);
  EXPECT_EQ(p.chart.panels[0].series[2].name, "move(robot1,table,work1) #25");
}

TEST(PlotTrace, PlotsMuAloneWhenAsked) {
  TracePlot p = plot_of({.nodes = {22}, .value = PlotValue::Mu});
  ASSERT_EQ(p.chart.panels.size(), 1u);
  EXPECT_EQ(p.chart.panels[0].y_label, "\u03bc (magnitude)");
}

TEST(PlotTrace, DefaultsToTheFirstWinnersCappedWithANote) {
  TracePlot p = plot_of({});
  ASSERT_EQ(p.chart.panels[0].series.size(), 8u);
  EXPECT_EQ(p.chart.panels[0].series[0].name, "take(robot1,'glue-bottle',table)");
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_EQ(p.notes[0],
            "plotting the first 8 of the 12 nodes that won a contention in trial 0; choose others with --nodes or "
            "--match");
  TracePlot all = plot_of({.max_default_series = 20});
  EXPECT_EQ(all.chart.panels[0].series.size(), 12u);
  EXPECT_EQ(all.notes, std::vector<std::string>{"plotting the 12 nodes that won a contention in trial 0"});
}

TEST(PlotTrace, KeepsANodeWithoutActivationsGivenByIdWithANote) {
  TracePlot p = plot_of({.nodes = {1, 22}});
  ASSERT_EQ(p.chart.panels[0].series.size(), 2u);
  EXPECT_TRUE(p.chart.panels[0].series[0].points.empty());
  EXPECT_EQ(p.notes, std::vector<std::string>{"node 1 (alive) has no activation in trial 0"});
}

TEST(PlotTrace, RefusesATrialWithoutWinnersWhenNoNodeIsChosen) {
  try {
    plot_trace_file("tests/data/trace/two-trials.trace", {.trial = 1});
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_EQ(core::format(error.diagnostic()),
              "tests/data/trace/two-trials.trace: error: no node won a contention in trial 1: choose nodes with "
              "--nodes or --match");
  }
}

TEST(PlotTrace, RefusesAnUnknownNodeAPatternMatchingNothingAndAnAbsentTrial) {
  EXPECT_EQ(error_of({.nodes = {99}}),
            "traces/airbus/p2-handover-to-place.trace: error: node 99 is not allocated in trial 0");
  EXPECT_EQ(error_of({.patterns = {"give*"}}),
            "traces/airbus/p2-handover-to-place.trace: error: no node of trial 0 matches 'give*'");
  EXPECT_EQ(error_of({.patterns = {"take(human1"}}),
            "traces/airbus/p2-handover-to-place.trace: error: the 2 nodes of trial 0 that match 'take(human1' have no "
            "activation to plot");
  EXPECT_EQ(error_of({.trial = 4}), "traces/airbus/p2-handover-to-place.trace: error: trial 4 is not in the trace");
}

// The command line, as a user runs it.
class TraceReplayPlotCli : public test::CliTest {
 protected:
  test::ToolRun trace_replay(const std::string& arguments) { return run(TRACE_REPLAY_EXECUTABLE, arguments); }
};

TEST_F(TraceReplayPlotCli, WritesTheSvgFile) {
  test::ToolRun run = trace_replay(std::string("plot ") + handover_to_place +
                                   " --match 'handover*' --match 'place*' -o " + scratch("f.svg"));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(test::read_file(scratch("f.svg")),
            test::read_file(test::source_path("docs/figures/handover-to-place.svg")));
}

TEST_F(TraceReplayPlotCli, SaysOnStderrWhichNodesItChoseUnlessQuiet) {
  test::ToolRun run = trace_replay(std::string("plot ") + handover_to_place + " -o " + scratch("f.svg"));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err,
            "trace-replay: note: plotting the first 8 of the 12 nodes that won a contention in trial 0; choose others "
            "with --nodes or --match\n");
  test::ToolRun quiet = trace_replay(std::string("-q plot ") + handover_to_place + " -o " + scratch("g.svg"));
  EXPECT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

TEST_F(TraceReplayPlotCli, ExitsWith30AndWritesNothingForAnUnknownNode) {
  test::ToolRun run = trace_replay(std::string("plot ") + handover_to_place + " --nodes 22,99 -o " + scratch("f.svg"));
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.err, "traces/airbus/p2-handover-to-place.trace: error: node 99 is not allocated in trial 0\n");
  EXPECT_FALSE(std::filesystem::exists(scratch("f.svg")));
}

TEST_F(TraceReplayPlotCli, ExitsWith30ForAPatternMatchingNothing) {
  test::ToolRun run =
      trace_replay(std::string("plot ") + handover_to_place + " --match 'give*' -o " + scratch("f.svg"));
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.err, "traces/airbus/p2-handover-to-place.trace: error: no node of trial 0 matches 'give*'\n");
  EXPECT_FALSE(std::filesystem::exists(scratch("f.svg")));
}

TEST_F(TraceReplayPlotCli, ExitsWith31ForBadUsage) {
  EXPECT_EQ(trace_replay(std::string("plot ") + handover_to_place + " --value period").status, 31);
  EXPECT_EQ(trace_replay(std::string("plot ") + handover_to_place + " --nodes 22,x").status, 31);
  EXPECT_EQ(trace_replay(std::string("plot ") + handover_to_place + " " + handover_to_place).status, 31);
  EXPECT_EQ(trace_replay("plot").status, 31);
  test::ToolRun unwritable =
      trace_replay(std::string("plot ") + handover_to_place + " -o " + scratch("no-such-dir/f.svg"));
  EXPECT_EQ(unwritable.status, 31);
}

}  // namespace
}  // namespace saphari::trace
