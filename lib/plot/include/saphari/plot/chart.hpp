#pragma once
/// Deterministic SVG line charts (DESIGN §2, §7): what `trace-replay plot` draws, the seed's Figure 15.
///
/// A Chart is a title, a shared x axis and one or more Panels stacked top to bottom; each panel has its own y
/// axis and a list of Series, each a named polyline of (x, y) points, with a dot at each point when asked. Vertical
/// Markers (an x and a label) cross every panel. The legend lists every distinct series name once, in order of first
/// appearance; a name has the same colour in every panel (palette_colour of its legend index).
///
///     plot::Chart chart{.title = "handover to place", .x_label = "time (s)"};
///     chart.panels.push_back({.y_label = "1/e", .series = {{.name = "give(a)", .points = {{0, 0.1}, {1, 0.2}}}}});
///     chart.markers.push_back({.x = 0.5, .label = "place(a)"});
///     plot::write_svg(out, chart);
///
/// The same chart gives the same bytes on every machine: coordinates are printed with fixed decimals by {fmt}
/// (never the locale), colours come from a fixed palette, and nothing about the machine, the date or the input's
/// path is written. Axis ranges are widened to "nice" ticks (1, 2 or 5 times a power of ten).
///
/// It deliberately does not do: scatter or bar charts, log axes, automatic text measurement (the legend and
/// margins assume a monospace-like width per character), or reading anything.

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace saphari::plot {

struct Point {
  double x = 0;
  double y = 0;

  bool operator==(const Point&) const = default;
};

/// One polyline. Points are drawn in the order given; a series without points appears in the legend only.
struct Series {
  std::string name{};
  std::vector<Point> points{};
  /// A dot at each point too, of a fixed size: a series of one point, or of points closer than a pixel, is
  /// still seen (its polyline alone would be nothing, or a sliver).
  bool dots = false;
};

/// One of the stacked plots; its y range covers its series (and 0 when include_zero).
struct Panel {
  std::string y_label{};
  std::vector<Series> series{};
  bool include_zero = true;
};

/// A labelled vertical line across every panel, drawn when x is within the x range.
struct Marker {
  double x = 0;
  std::string label{};
};

struct Chart {
  std::string title{};
  std::string x_label{};
  std::vector<Panel> panels{};
  std::vector<Marker> markers{};
  double width = 960;         ///< pixels
  double panel_height = 240;  ///< pixels, per panel
};

/// An axis range widened to whole ticks: lo = ticks.front(), hi = ticks.back(), step between ticks, and the
/// decimals that print every tick exactly (0 for a step of 1 or more).
struct Axis {
  double lo = 0;
  double hi = 1;
  double step = 1;
  int decimals = 0;
  std::vector<double> ticks{};
};

/// The nice axis over [lo, hi] with about `target` intervals (at least 2 ticks): the step is 1, 2 or 5 times a
/// power of ten, the smallest of them that needs at most `target` intervals. An empty range (lo == hi) is
/// widened by 1 on each side (or by 10% of |lo|). Throws std::invalid_argument for a non-finite bound, lo > hi
/// or target < 1.
Axis nice_axis(double lo, double hi, int target = 5);

/// x printed with `decimals` fixed decimals, never "-0.00".
std::string format_fixed(double x, int decimals);

/// The colour (#rrggbb) of the index-th legend entry; the palette repeats after its 8 colours.
std::string_view palette_colour(std::size_t index);

/// Writes the chart as one SVG 1.1 document (root element with width, height and viewBox). Throws
/// std::invalid_argument for a chart without panels or with a non-finite coordinate.
void write_svg(std::ostream& out, const Chart& chart);

}  // namespace saphari::plot
