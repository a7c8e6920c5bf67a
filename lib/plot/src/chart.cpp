#include "saphari/plot/chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace saphari::plot {
namespace {

// The layout, in pixels. Text widths are not measured: the legend sits below the panels, one entry per line,
// so that long node names never overlap anything.
constexpr double margin_left = 80;
constexpr double margin_right = 30;
constexpr double margin_top = 48;
constexpr double panel_gap = 28;
constexpr double x_labels_height = 44;
constexpr double legend_line = 18;
constexpr double margin_bottom = 12;
constexpr int coordinate_decimals = 2;
// A dot's radius: at 2.5 px a dot is seen at a glance beside the 1.5 px line without hiding where it goes; dots
// 5 px apart (a node activated every cycle, as in docs/figures/handover-to-place.svg) touch along their line.
constexpr double dot_radius = 2.5;

constexpr std::array<std::string_view, 8> palette{"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                  "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string px(double x) { return format_fixed(x, coordinate_decimals); }

void require_finite(double x, const char* what) {
  if (!std::isfinite(x)) throw std::invalid_argument(fmt::format("plot: a non-finite {}", what));
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();

  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

// Maps data to pixels along one axis; for y, `from` is the bottom, as SVG y grows downwards.
struct Scale {
  Axis axis;
  double from = 0;
  double to = 1;

  double operator()(double v) const { return from + (v - axis.lo) / (axis.hi - axis.lo) * (to - from); }
};

std::vector<std::string> legend_names(const Chart& chart) {
  std::vector<std::string> names;
  for (const Panel& panel : chart.panels) {
    for (const Series& series : panel.series) {
      if (std::find(names.begin(), names.end(), series.name) == names.end()) names.push_back(series.name);
    }
  }
  return names;
}

std::size_t legend_index(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

std::string format_fixed(double x, int decimals) {
  std::string text = fmt::format("{:.{}f}", x, std::max(decimals, 0));
  // -0.004 printed with 2 decimals is "-0.00": the same point as 0.00, so the same bytes.
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string_view palette_colour(std::size_t index) { return palette[index % palette.size()]; }

Axis nice_axis(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("nice_axis: a non-finite bound");
  if (lo > hi) throw std::invalid_argument("nice_axis: lo > hi");
  if (target < 1) throw std::invalid_argument("nice_axis: target < 1");
  if (lo == hi) {
    double pad = lo == 0 ? 1 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  // Slack for ratios such as 0.3 / 0.1 that floating point puts a hair above or below a whole number.
  constexpr double slack = 1e-9;
  double magnitude = std::pow(10.0, std::floor(std::log10((hi - lo) / target)));
  Axis axis;
  for (double factor : {1.0, 2.0, 5.0, 10.0, 20.0}) {
    double step = factor * magnitude;
    double first = std::floor(lo / step + slack);
    double last = std::ceil(hi / step - slack);
    if (last - first <= target || factor == 20.0) {
      axis.step = step;
      axis.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + slack)));
      for (double i = first; i <= last; i += 1) axis.ticks.push_back(i * step);
      break;
    }
  }
  axis.lo = axis.ticks.front();
  axis.hi = axis.ticks.back();
  return axis;
}

void write_svg(std::ostream& out, const Chart& chart) {
  if (chart.panels.empty()) throw std::invalid_argument("write_svg: a chart without panels");
  Range x_range;
  std::vector<Range> y_ranges(chart.panels.size());
  for (std::size_t i = 0; i < chart.panels.size(); ++i) {
    const Panel& panel = chart.panels[i];
    if (panel.include_zero) y_ranges[i].add(0);
    for (const Series& series : panel.series) {
      for (const Point& p : series.points) {
        require_finite(p.x, "x");
        require_finite(p.y, "y");
        x_range.add(p.x);
        y_ranges[i].add(p.y);
      }
    }
  }
  for (const Marker& marker : chart.markers) require_finite(marker.x, "marker");
  if (x_range.empty()) {
    for (const Marker& marker : chart.markers) x_range.add(marker.x);
  }
  if (x_range.empty()) {
    x_range.add(0);
    x_range.add(1);
  }

  const std::vector<std::string> names = legend_names(chart);
  const std::size_t n = chart.panels.size();
  const double panels_bottom =
      margin_top + static_cast<double>(n) * chart.panel_height + static_cast<double>(n - 1) * panel_gap;
  const double legend_top = panels_bottom + x_labels_height;
  const double height = legend_top + static_cast<double>(names.size()) * legend_line + margin_bottom;
  const double left = margin_left;
  const double right = chart.width - margin_right;
  const Scale x_scale{nice_axis(x_range.lo, x_range.hi, 10), left, right};

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" font-family=\"sans-serif\" font-size=\"12\">\n",
      px(chart.width), px(height));
  out << fmt::format("<title>{}</title>\n", escaped(chart.title));
  out << fmt::format("<rect class=\"background\" x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
                     px(chart.width), px(height));
  out << fmt::format("<text class=\"title\" x=\"{}\" y=\"26\" text-anchor=\"middle\" font-size=\"16\">{}</text>\n",
                     px(chart.width / 2), escaped(chart.title));

  std::vector<double> panel_tops;
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& panel = chart.panels[i];
    const double top = margin_top + static_cast<double>(i) * (chart.panel_height + panel_gap);
    const double bottom = top + chart.panel_height;
    panel_tops.push_back(top);
    const Scale y_scale{nice_axis(y_ranges[i].lo, y_ranges[i].hi, 5), bottom, top};
    out << fmt::format("<g class=\"panel\" data-panel=\"{}\">\n", i);
    for (double tick : y_scale.axis.ticks) {
      const double y = y_scale(tick);
      out << fmt::format(
          "<line class=\"grid\" x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#dddddd\"/>"
          "<line class=\"y-tick\" x1=\"{3}\" y1=\"{2}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#000000\"/>"
          "<text class=\"y-tick-label\" x=\"{4}\" y=\"{5}\" text-anchor=\"end\">{6}</text>\n",
          px(left), px(right), px(y), px(left - 5), px(left - 8), px(y + 4), format_fixed(tick, y_scale.axis.decimals));
    }
    for (double tick : x_scale.axis.ticks) {
      const double x = x_scale(tick);
      out << fmt::format("<line class=\"x-tick\" x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#000000\"/>",
                         px(x), px(bottom), px(bottom + 5));
      if (i + 1 == n) {
        out << fmt::format("<text class=\"x-tick-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>", px(x),
                           px(bottom + 18), format_fixed(tick, x_scale.axis.decimals));
      }
      out << '\n';
    }
    // After the grid, so that the grid lines at the ends do not grey the frame.
    out << fmt::format(
        "<rect class=\"frame\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#000000\"/>\n",
        px(left), px(top), px(right - left), px(chart.panel_height));
    const double middle = (top + bottom) / 2;
    out << fmt::format(
        "<text class=\"y-label\" x=\"{0}\" y=\"{1}\" text-anchor=\"middle\" transform=\"rotate(-90 {0} {1})\">{2}"
        "</text>\n",
        px(22), px(middle), escaped(panel.y_label));
    for (const Series& series : panel.series) {
      if (series.points.empty()) continue;
      const std::size_t index = legend_index(names, series.name);
      out << fmt::format(
          "<polyline class=\"series\" data-series=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\" "
          "points=\"",
          index, palette_colour(index));
      for (std::size_t k = 0; k < series.points.size(); ++k) {
        const Point& p = series.points[k];
        out << (k == 0 ? "" : " ") << px(x_scale(p.x)) << ',' << px(y_scale(p.y));
      }
      out << "\"/>\n";
      if (series.dots) {
        out << fmt::format("<g class=\"dots\" data-series=\"{}\" fill=\"{}\">", index, palette_colour(index));
        for (const Point& p : series.points) {
          out << fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>", px(x_scale(p.x)), px(y_scale(p.y)),
                             px(dot_radius));
        }
        out << "</g>\n";
      }
    }
    out << "</g>\n";
  }
  out << fmt::format("<text class=\"x-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                     px((left + right) / 2), px(panels_bottom + 36), escaped(chart.x_label));

  out << "<g class=\"markers\">\n";
  for (const Marker& marker : chart.markers) {
    if (marker.x < x_scale.axis.lo || marker.x > x_scale.axis.hi) continue;
    const double x = x_scale(marker.x);
    out << fmt::format(
        "<line class=\"marker\" x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#555555\" "
        "stroke-dasharray=\"4 3\"/>"
        "<text class=\"marker-label\" x=\"{3}\" y=\"{4}\" font-size=\"10\" fill=\"#555555\" stroke=\"#ffffff\" "
        "stroke-width=\"3\" paint-order=\"stroke\" transform=\"rotate(90 {3} {4})\">{5}</text>\n",
        px(x), px(margin_top), px(panels_bottom), px(x + 3), px(panel_tops.front() + 4), escaped(marker.label));
  }
  out << "</g>\n";

  out << "<g class=\"legend\">\n";
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double y = legend_top + static_cast<double>(i) * legend_line + legend_line / 2;
    out << fmt::format(
        "<line class=\"legend-swatch\" x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\" "
        "stroke-width=\"3\"/>"
        "<text class=\"legend-entry\" x=\"{4}\" y=\"{5}\">{6}</text>\n",
        px(left), px(left + 24), px(y), palette_colour(i), px(left + 30), px(y + 4), escaped(names[i]));
  }
  out << "</g>\n";
  out << "</svg>\n";
}

}  // namespace saphari::plot
