#include "saphari/plot/chart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace saphari::plot {
namespace {

std::string svg_of(const Chart& chart) {
  std::ostringstream out;
  write_svg(out, chart);
  return out.str();
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

Chart two_panel_chart() {
  Chart chart{.title = "give <then> place", .x_label = "time (s)"};
  chart.panels.push_back({.y_label = "1/e",
                          .series = {{.name = "give('glue-bottle',human1)", .points = {{7, 0.0125}, {9.5, 0.05}}},
                                     {.name = "place(robot1)", .points = {{7, 0.025}, {9.5, 0.025}}}}});
  chart.panels.push_back({.y_label = "mu",
                          .series = {{.name = "give('glue-bottle',human1)", .points = {{7, 8}, {9.5, 4}}},
                                     {.name = "place(robot1)", .points = {{7, 3}, {9.5, 4}}}}});
  chart.markers.push_back({.x = 7.1, .label = "give('glue-bottle',human1)"});
  chart.markers.push_back({.x = 9.2, .label = "place(robot1)"});
  chart.markers.push_back({.x = 100, .label = "outside"});
  return chart;
}

TEST(NiceAxis, PicksStepsOfOneTwoOrFiveTimesAPowerOfTen) {
  Axis a = nice_axis(0, 1, 5);
  EXPECT_DOUBLE_EQ(a.step, 0.2);
  EXPECT_EQ(a.decimals, 1);
  ASSERT_EQ(a.ticks.size(), 6u);
  EXPECT_DOUBLE_EQ(a.lo, 0);
  EXPECT_DOUBLE_EQ(a.hi, 1);

  Axis b = nice_axis(7.06, 10.2, 10);
  EXPECT_DOUBLE_EQ(b.step, 0.5);
  EXPECT_DOUBLE_EQ(b.lo, 7);
  EXPECT_DOUBLE_EQ(b.hi, 10.5);
  EXPECT_EQ(b.decimals, 1);

  Axis c = nice_axis(0, 46.37, 10);
  EXPECT_DOUBLE_EQ(c.step, 5);
  EXPECT_DOUBLE_EQ(c.hi, 50);
  EXPECT_EQ(c.decimals, 0);

  Axis d = nice_axis(-3, 17, 5);
  EXPECT_DOUBLE_EQ(d.step, 5);
  EXPECT_DOUBLE_EQ(d.lo, -5);
  EXPECT_DOUBLE_EQ(d.hi, 20);

  Axis e = nice_axis(0.0125, 0.14375, 5);
  EXPECT_DOUBLE_EQ(e.step, 0.05);
  EXPECT_DOUBLE_EQ(e.lo, 0);
  EXPECT_DOUBLE_EQ(e.hi, 0.15);
  EXPECT_EQ(e.decimals, 2);
}

TEST(NiceAxis, WidensAnEmptyRangeAndRefusesBadBounds) {
  Axis a = nice_axis(4, 4, 5);
  EXPECT_LT(a.lo, 4);
  EXPECT_GT(a.hi, 4);
  Axis z = nice_axis(0, 0, 5);
  EXPECT_DOUBLE_EQ(z.lo, -1);
  EXPECT_DOUBLE_EQ(z.hi, 1);
  EXPECT_THROW(nice_axis(2, 1), std::invalid_argument);
  EXPECT_THROW(nice_axis(0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(nice_axis(0, 1, 0), std::invalid_argument);
}

TEST(FormatFixed, PrintsFixedDecimalsAndNeverNegativeZero) {
  EXPECT_EQ(format_fixed(0.1 + 0.2, 2), "0.30");
  EXPECT_EQ(format_fixed(-0.001, 2), "0.00");
  EXPECT_EQ(format_fixed(-1.5, 1), "-1.5");
  EXPECT_EQ(format_fixed(12345.678, 0), "12346");
}

TEST(PaletteColour, IsStableByIndexAndRepeats) {
  EXPECT_EQ(palette_colour(0), "#1f77b4");
  EXPECT_EQ(palette_colour(8), palette_colour(0));
  EXPECT_NE(palette_colour(1), palette_colour(0));
}

TEST(WriteSvg, WritesARootSvgElementWithWidthHeightAndViewBox) {
  std::string svg = svg_of(two_panel_chart());
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m,
                                std::regex("width=\"([0-9.]+)\" height=\"([0-9.]+)\" viewBox=\"0 0 ([0-9.]+) "
                                           "([0-9.]+)\"")));
  EXPECT_EQ(m[1], "960.00");
  EXPECT_EQ(m[1], m[3]);
  EXPECT_EQ(m[2], m[4]);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "<svg "), 1u);
}

TEST(WriteSvg, DrawsOnePolylinePerSeriesInEachPanelWithTheSameColourForTheSameName) {
  std::string svg = svg_of(two_panel_chart());
  EXPECT_EQ(count(svg, "<g class=\"panel\""), 2u);
  EXPECT_EQ(count(svg, "<polyline class=\"series\""), 4u);
  EXPECT_EQ(count(svg, "data-series=\"0\" fill=\"none\" stroke=\"#1f77b4\""), 2u);
  EXPECT_EQ(count(svg, "data-series=\"1\" fill=\"none\" stroke=\"#d62728\""), 2u);
}

TEST(WriteSvg, LabelsTheAxisTicksWithFixedDecimals) {
  std::string svg = svg_of(two_panel_chart());
  // x: 7.0 .. 9.5 by 0.5, labelled under the last panel only; ticks on both.
  EXPECT_EQ(count(svg, "class=\"x-tick-label\""), 6u);
  EXPECT_EQ(count(svg, "class=\"x-tick\""), 12u);
  EXPECT_NE(svg.find(">7.0</text>"), std::string::npos);
  EXPECT_NE(svg.find(">9.5</text>"), std::string::npos);
  // 1/e: 0 .. 0.05 by 0.01; mu: 0 .. 8 by 2.
  EXPECT_NE(svg.find("text-anchor=\"end\">0.05</text>"), std::string::npos);
  EXPECT_NE(svg.find("text-anchor=\"end\">8</text>"), std::string::npos);
  EXPECT_NE(svg.find(">1/e</text>"), std::string::npos);
  EXPECT_NE(svg.find(">time (s)</text>"), std::string::npos);
}

TEST(WriteSvg, ListsEachSeriesNameOnceInTheLegendEscaped) {
  std::string svg = svg_of(two_panel_chart());
  EXPECT_EQ(count(svg, "class=\"legend-entry\""), 2u);
  std::string legend = svg.substr(svg.find("<g class=\"legend\">"));
  EXPECT_NE(legend.find("\">give(&apos;glue-bottle&apos;,human1)</text>"), std::string::npos) << legend;
  EXPECT_LT(legend.find("stroke=\"#1f77b4\""), legend.find("stroke=\"#d62728\""));
  EXPECT_NE(svg.find("<title>give &lt;then&gt; place</title>"), std::string::npos);
}

TEST(WriteSvg, DrawsTheMarkersWithinTheXRangeWithTheirLabels) {
  std::string svg = svg_of(two_panel_chart());
  EXPECT_EQ(count(svg, "<line class=\"marker\""), 2u);
  EXPECT_NE(svg.find(">place(robot1)</text>\n</g>"), std::string::npos);
  EXPECT_EQ(svg.find(">outside</text>"), std::string::npos);
}

TEST(WriteSvg, GivesTheSameBytesTwice) { EXPECT_EQ(svg_of(two_panel_chart()), svg_of(two_panel_chart())); }

TEST(WriteSvg, KeepsAnEmptySeriesInTheLegendOnly) {
  Chart chart{.title = "t", .x_label = "x"};
  chart.panels.push_back({.y_label = "y", .series = {{.name = "empty"}, {.name = "one", .points = {{0, 1}}}}});
  std::string svg = svg_of(chart);
  EXPECT_EQ(count(svg, "<polyline"), 1u);
  EXPECT_EQ(count(svg, "class=\"legend-entry\""), 2u);
}

// A series of one point has a polyline of no length: only its dot shows it.
TEST(WriteSvg, DrawsADotAtEachPointOfADottedSeriesWhereItsLineGoes) {
  Chart chart{.title = "t", .x_label = "x"};
  chart.panels.push_back(
      {.y_label = "y",
       .series = {{.name = "once", .points = {{2, 1}}, .dots = true}, {.name = "line", .points = {{0, 0}, {4, 2}}}}});
  std::string svg = svg_of(chart);
  EXPECT_EQ(count(svg, "<circle "), 1u) << "no dots for the series that did not ask for them";
  std::smatch line;
  ASSERT_TRUE(std::regex_search(svg, line, std::regex("data-series=\"0\"[^>]* points=\"([0-9.]+),([0-9.]+)\"")));
  EXPECT_NE(svg.find("<g class=\"dots\" data-series=\"0\" fill=\"#1f77b4\"><circle cx=\"" + line[1].str() + "\" cy=\"" +
                     line[2].str() + "\" r=\"2.50\"/></g>\n"),
            std::string::npos)
      << svg;
}

TEST(WriteSvg, RefusesAChartWithoutPanelsOrWithANonFinitePoint) {
  std::ostringstream out;
  EXPECT_THROW(write_svg(out, Chart{}), std::invalid_argument);
  Chart chart;
  chart.panels.push_back({.series = {{.name = "nan", .points = {{0, std::nan("")}}}}});
  EXPECT_THROW(write_svg(out, chart), std::invalid_argument);
}

}  // namespace
}  // namespace saphari::plot
