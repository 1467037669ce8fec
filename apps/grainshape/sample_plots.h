#pragma once
/// \file sample_plots.h
/// The SVG charts of `grainshape report` (deterministic text, fixed formatting, series in the given
/// order): the Zingg diagram, ternary diagrams (Angelidakis et al. 2022; Sneed & Folk 1958) and histograms.

#include <string>
#include <vector>

namespace grainshape::cli {

struct PointSeries {
  std::string label;
  std::vector<double> x, y; ///< non-finite points are skipped
};

/// Zingg (1935) diagram: S/I (y) against I/L (x), both in [0, 1], class boundaries at 2/3 and the four
/// class names.
std::string zingg_svg(const std::vector<PointSeries>& series, const std::string& title);

/// A ternary diagram: each point's three fractions (a, b, c) summing to 1, stored as x = a, y = b
/// (c = 1 − a − b). `corners` names the a = 1, b = 1 and c = 1 corners. `regions` draws class
/// boundaries: "angelidakis" (flatness, elongation ≥ 0.2) or "sneed_folk" (c/a at 0.3, 0.5, 0.7 and the
/// disc–rod index at 1/3, 2/3, with a = flatness... see the .cpp); a grey density shading of all points
/// (a triangular grid, darker where more fall) lies under the points.
std::string ternary_svg(const std::vector<PointSeries>& series, const std::string& title,
                        const std::vector<std::string>& corners, const std::string& regions);

/// A histogram of each series' values over [lo, hi] in `bins` bins (fraction of the series per bin),
/// drawn as outlined steps so series overlay.
std::string histogram_svg(const std::vector<PointSeries>& series, const std::string& title, const std::string& x_label,
                          double lo, double hi, int bins);

} // namespace grainshape::cli
