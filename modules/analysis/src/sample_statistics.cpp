#include "grainshape/analysis/sample_statistics.h"

#include <grainshape/core/exceptions.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace grainshape {

double quantile_sorted(const std::vector<double>& v, double q) {
  if (v.empty()) throw InvalidInputError("quantile: no values");
  if (!(q >= 0 && q <= 1)) throw InvalidInputError("quantile: q must be in [0, 1], got " + std::to_string(q));
  const double h = (static_cast<double>(v.size()) - 1) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

ValueSummary summarise_values(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double x) { return !std::isfinite(x); }), values.end());
  ValueSummary s;
  s.count = values.size();
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean = s.sd = s.min = s.p05 = s.p10 = s.p25 = s.p50 = s.p75 = s.p90 = s.p95 = s.max = nan;
    return s;
  }
  std::sort(values.begin(), values.end());
  // The mean and the squared deviations summed in sorted order, so the result does not depend on the
  // order the particles came in.
  const double n = static_cast<double>(values.size());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double ss = 0;
  for (const double x : values) ss += (x - s.mean) * (x - s.mean);
  s.sd = values.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  s.min = values.front();
  s.max = values.back();
  s.p05 = quantile_sorted(values, 0.05);
  s.p10 = quantile_sorted(values, 0.10);
  s.p25 = quantile_sorted(values, 0.25);
  s.p50 = quantile_sorted(values, 0.50);
  s.p75 = quantile_sorted(values, 0.75);
  s.p90 = quantile_sorted(values, 0.90);
  s.p95 = quantile_sorted(values, 0.95);
  return s;
}

RefinedFormClass refined_form_class(double f, double e, double c) {
  const bool flat = f >= 0.2, elongated = e >= 0.2;
  if (!flat && !elongated) return RefinedFormClass::Compact;
  if (flat && !elongated) return c > f ? RefinedFormClass::CompactPlaty : RefinedFormClass::Platy;
  if (!flat && elongated) return c > e ? RefinedFormClass::CompactElongated : RefinedFormClass::Elongated;
  return c > std::max(f, e) ? RefinedFormClass::CompactBladed : RefinedFormClass::Bladed;
}

std::string to_string(RefinedFormClass c) {
  switch (c) {
  case RefinedFormClass::Compact: return "compact";
  case RefinedFormClass::Platy: return "platy";
  case RefinedFormClass::CompactPlaty: return "compact_platy";
  case RefinedFormClass::Elongated: return "elongated";
  case RefinedFormClass::CompactElongated: return "compact_elongated";
  case RefinedFormClass::Bladed: return "bladed";
  case RefinedFormClass::CompactBladed: return "compact_bladed";
  }
  return "unknown";
}

double sieve_size(double S, double I) {
  if (!(std::isfinite(S) && std::isfinite(I) && S >= 0 && S <= I))
    throw InvalidInputError("sieve_size: need finite 0 <= S <= I, got S = " + std::to_string(S) +
                            ", I = " + std::to_string(I));
  return std::sqrt(0.5 * (S * S + I * I));
}

double passing_diameter(const GradingCurve& g, double x) {
  if (!(x >= 0 && x <= 100)) throw InvalidInputError("passing_diameter: percent must be in [0, 100]");
  if (g.size.empty() || x < g.passing.front()) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < g.size.size(); ++i) {
    if (g.passing[i] < x) continue;
    if (i == 0 || g.passing[i] == x) return g.size[i];
    const double t = (x - g.passing[i - 1]) / (g.passing[i] - g.passing[i - 1]);
    return std::pow(10.0, std::log10(g.size[i - 1]) + t * (std::log10(g.size[i]) - std::log10(g.size[i - 1])));
  }
  return g.size.back();
}

GradingCurve grading_curve(const std::vector<double>& sizes, const std::vector<double>& masses) {
  if (sizes.size() != masses.size()) throw InvalidInputError("grading_curve: sizes and masses differ in length");
  if (sizes.empty()) throw InvalidInputError("grading_curve: no grains");
  std::vector<std::size_t> order(sizes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = 0; i < sizes.size(); ++i)
    if (!(std::isfinite(sizes[i]) && sizes[i] > 0 && std::isfinite(masses[i]) && masses[i] > 0))
      throw InvalidInputError("grading_curve: grain " + std::to_string(i) + " has size " + std::to_string(sizes[i]) +
                              " and mass " + std::to_string(masses[i]) + " (both must be finite and > 0)");
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return sizes[a] < sizes[b] || (sizes[a] == sizes[b] && masses[a] < masses[b]);
  });
  double total = 0;
  for (const std::size_t i : order) total += masses[i];
  GradingCurve g;
  double passed = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    passed += masses[order[k]];
    const bool last_of_size = k + 1 == order.size() || sizes[order[k + 1]] != sizes[order[k]];
    if (!last_of_size) continue; // equal sizes are one point
    g.size.push_back(sizes[order[k]]);
    g.passing.push_back(k + 1 == order.size() ? 100.0 : 100.0 * passed / total);
  }
  g.D10 = passing_diameter(g, 10);
  g.D30 = passing_diameter(g, 30);
  g.D50 = passing_diameter(g, 50);
  g.D60 = passing_diameter(g, 60);
  g.Cu = g.D60 / g.D10;
  g.Cc = g.D30 * g.D30 / (g.D10 * g.D60);
  return g;
}

} // namespace grainshape
