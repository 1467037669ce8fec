#pragma once
/// \file sample_statistics.h
/// Statistics of a sample of particles (what `grainshape report` writes): summaries of any scalar index,
/// the refined form classes of Angelidakis (2021, §7.3.1), the sieve size of a grain and the
/// mass-weighted grading curve with its characteristic diameters.

#include <grainshape/form/form_indices.h>

#include <cstddef>
#include <string>
#include <vector>

namespace grainshape {

/// Count, mean, sample standard deviation (n − 1; 0 for one value), extremes and percentiles of the
/// finite values (NaN and ±inf are left out and not counted). Percentiles interpolate linearly between
/// order statistics (Hyndman & Fan 1996, definition 7: numpy's and R's default), so p50 is the median.
/// All NaN when count == 0.
struct ValueSummary {
  std::size_t count = 0;
  double mean = 0, sd = 0, min = 0, p05 = 0, p10 = 0, p25 = 0, p50 = 0, p75 = 0, p90 = 0, p95 = 0, max = 0;
};
ValueSummary summarise_values(std::vector<double> values);

/// The q-quantile (q in [0, 1]) of sorted, finite values by Hyndman & Fan definition 7.
/// \throw InvalidInputError on an empty list or q outside [0, 1].
double quantile_sorted(const std::vector<double>& sorted, double q);

/// The refined form classes: Angelidakis et al. (2022)'s four classes (flatness and elongation split at
/// 0.2), with the compact variants the thesis proposes (Angelidakis 2021, §7.3.1) for grains that are
/// flat, elongated or bladed by those splits and yet more compact than flat or elongated. Our reading of
/// the boundaries, with f, e, c = flatness, elongation, compactness (f + e + c = 1):
/// - compact: f < 0.2 and e < 0.2;
/// - platy: f ≥ 0.2, e < 0.2 and c ≤ f;            compact-platy: the same with c > f;
/// - elongated: e ≥ 0.2, f < 0.2 and c ≤ e;        compact-elongated: the same with c > e;
/// - bladed: f ≥ 0.2, e ≥ 0.2 and c ≤ max(f, e);   compact-bladed: the same with c > max(f, e).
enum class RefinedFormClass { Compact, Platy, CompactPlaty, Elongated, CompactElongated, Bladed, CompactBladed };
RefinedFormClass refined_form_class(double flatness, double elongation, double compactness);
/// "compact", "platy", "compact_platy", "elongated", "compact_elongated", "bladed", "compact_bladed".
std::string to_string(RefinedFormClass c);

/// The side of the smallest square sieve aperture a grain with short and intermediate dimensions S ≤ I
/// passes, taking its cross-section normal to L as an ellipse of axes S and I: that ellipse fits a square
/// of side w in every orientation once w ≥ √((S² + I²)/2), the width of the ellipse along the square's
/// diagonal directions (its support at 45°), which is the smallest over orientations. For S = I (a
/// circular section) it is I; for a flat grain, I/√2. (Length units of S and I.)
/// \throw InvalidInputError unless 0 ≤ S ≤ I, finite.
double sieve_size(double S, double I);

/// The grading curve: percent passing by mass against aperture size. Point i is (size[i], passing[i]),
/// sizes ascending, passing[i] = 100 · Σ mass of grains with size ≤ size[i] / total mass. D_x is the size
/// at which x % passes, interpolated linearly in log10(size) between the points around it (the
/// semi-logarithmic grading chart's straight lines); NaN when x % is below the first point (the curve
/// does not resolve it). Cu = D60 / D10, Cc = D30² / (D10 · D60) (ASTM D2487).
struct GradingCurve {
  std::vector<double> size, passing;
  double D10 = 0, D30 = 0, D50 = 0, D60 = 0, Cu = 0, Cc = 0;
};
/// \throw InvalidInputError on different lengths, no grains, or a size or mass that is not finite and
///        positive.
GradingCurve grading_curve(const std::vector<double>& sizes, const std::vector<double>& masses);

/// D_x of a grading curve (see GradingCurve), x in [0, 100].
double passing_diameter(const GradingCurve& curve, double percent);

} // namespace grainshape
