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

/// One series of a box plot: a class name and a value per particle (non-finite values are skipped).
struct ClassSeries {
  std::string label;
  std::vector<std::string> classes;
  std::vector<double> values;
};

/// Box plots of the values per class (classes along x in alphabetical order, one box per series side by
/// side in the series' colour), on an axis spanning the values' range rounded out to tenths of [lo, hi]: the box spans the quartiles and the line is the median
/// (Hyndman & Fan definition 7, as summary.json), whiskers reach the furthest values within 1.5 × IQR of
/// the box (Tukey 1977), values beyond are drawn as points; n per class below its name.
std::string box_plot_svg(const std::vector<ClassSeries>& series, const std::string& title, const std::string& y_label,
                         double lo, double hi);

} // namespace grainshape::cli
