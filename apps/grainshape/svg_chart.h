#pragma once
/// \file svg_chart.h
/// A small, dependency-free line-chart writer for the CLI's charts (deterministic text: fixed number
/// formatting, series in the given order).

#include <cstddef>
#include <string>
#include <vector>

namespace grainshape::cli {

struct ChartSeries {
  std::string label;
  std::vector<double> x, y; ///< non-finite points are skipped (the line breaks there)
  double reference = 0;     ///< drawn as a dashed horizontal line in the series' colour when has_reference
  bool has_reference = false;
};

struct LineChart {
  std::string title, x_label, y_label;
  bool log_x = false;
  std::vector<ChartSeries> series;
};

/// Text for SVG/HTML: <, >, & and " escaped.
std::string xml_escape(const std::string& s);
/// A coordinate with one decimal ("%.1f").
std::string svg_coordinate(double v);
/// The i-th colour of the charts' palette (matplotlib's "tab10", repeating).
const char* chart_colour(std::size_t i);

/// The chart as an SVG document (800×500 px).
std::string to_svg(const LineChart& chart);

} // namespace grainshape::cli
