// Sample statistics against hand-computed values: summaries of a small table, every boundary of the
// refined form classes, the sieve size of analytic sections, a worked grading curve.
#include <grainshape/analysis/sample_statistics.h>
#include <grainshape/core/exceptions.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("summarise_values: a small table by hand", "[statistics]") {
  // 1, 2, 3, 4, 10 (given shuffled, with a NaN that is left out): mean 4, sample variance
  // (9 + 4 + 1 + 0 + 36) / 4 = 12.5; definition-7 quantiles: h = 4q, so p25 = 2, p50 = 3, p75 = 4,
  // p05 = 1 + 0.2·1 = 1.2, p90 = 4 + 0.6·6 = 7.6, p95 = 4 + 0.8·6 = 8.8, p10 = 1.4.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ValueSummary s = summarise_values({4, 10, nan, 1, 3, 2});
  CHECK(s.count == 5);
  CHECK_THAT(s.mean, WithinRel(4.0, 1e-15));
  CHECK_THAT(s.sd, WithinRel(std::sqrt(12.5), 1e-15));
  CHECK(s.min == 1);
  CHECK(s.max == 10);
  CHECK_THAT(s.p05, WithinRel(1.2, 1e-14));
  CHECK_THAT(s.p10, WithinRel(1.4, 1e-14));
  CHECK(s.p25 == 2);
  CHECK(s.p50 == 3);
  CHECK(s.p75 == 4);
  CHECK_THAT(s.p90, WithinRel(7.6, 1e-14));
  CHECK_THAT(s.p95, WithinRel(8.8, 1e-14));
  const ValueSummary one = summarise_values({2.5});
  CHECK(one.count == 1);
  CHECK(one.sd == 0);
  CHECK(one.p95 == 2.5);
  const ValueSummary none = summarise_values({nan});
  CHECK(none.count == 0);
  CHECK(std::isnan(none.mean));
  CHECK_THROWS_AS(quantile_sorted({}, 0.5), InvalidInputError);
  CHECK_THROWS_AS(quantile_sorted({1.0}, 1.5), InvalidInputError);
}

TEST_CASE("refined form classes: every boundary", "[statistics]") {
  CHECK(refined_form_class(0.1, 0.1, 0.8) == RefinedFormClass::Compact);
  CHECK(refined_form_class(0.2, 0.1, 0.7) == RefinedFormClass::CompactPlaty); // f = 0.2 is flat; c > f
  CHECK(refined_form_class(0.199, 0.1, 0.701) == RefinedFormClass::Compact);
  CHECK(refined_form_class(0.5, 0.1, 0.4) == RefinedFormClass::Platy);         // c < f
  CHECK(refined_form_class(0.45, 0.1, 0.45) == RefinedFormClass::Platy);       // c = f is not "exceeds"
  CHECK(refined_form_class(0.1, 0.2, 0.7) == RefinedFormClass::CompactElongated);
  CHECK(refined_form_class(0.1, 0.6, 0.3) == RefinedFormClass::Elongated);
  CHECK(refined_form_class(0.3, 0.3, 0.4) == RefinedFormClass::CompactBladed);  // c > max(f, e)
  CHECK(refined_form_class(0.3, 0.4, 0.3) == RefinedFormClass::Bladed);
  CHECK(refined_form_class(0.4, 0.2, 0.4) == RefinedFormClass::Bladed);         // c = max(f, e)
  CHECK(to_string(RefinedFormClass::CompactBladed) == "compact_bladed");
  CHECK(to_string(RefinedFormClass::Platy) == "platy");
}

TEST_CASE("sieve size: the smallest square an elliptical section passes", "[statistics]") {
  CHECK_THAT(sieve_size(2.0, 2.0), WithinRel(2.0, 1e-15)); // a circle of diameter 2 needs a side of 2
  CHECK_THAT(sieve_size(0.0, 2.0), WithinRel(std::sqrt(2.0), 1e-15)); // a segment fits along the diagonal
  // An ellipse of axes 1 and 3 rotated by 45°: its width along x is 2·√((0.5² + 1.5²)/2) = √5.
  CHECK_THAT(sieve_size(1.0, 3.0), WithinRel(std::sqrt(5.0), 1e-15));
  // The width of the ellipse (semi-axes a, b) along a direction at θ is 2·√(a²cos²θ + b²sin²θ); the
  // square aperture must hold both widths (θ and θ + 90°): the larger is smallest at 45°.
  const double a = 1.5, b = 0.5;
  double best = 1e300;
  for (int k = 0; k <= 900; ++k) {
    const double t = k * (M_PI / 2) / 900;
    const double wx = 2 * std::sqrt(a * a * std::cos(t) * std::cos(t) + b * b * std::sin(t) * std::sin(t));
    const double wy = 2 * std::sqrt(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t));
    best = std::min(best, std::max(wx, wy));
  }
  CHECK_THAT(best, WithinRel(sieve_size(2 * b, 2 * a), 1e-12));
  CHECK_THROWS_AS(sieve_size(3.0, 1.0), InvalidInputError);
  CHECK_THROWS_AS(sieve_size(-1.0, 1.0), InvalidInputError);
}

TEST_CASE("grading curve: a worked example", "[statistics]") {
  // Sizes 1, 2, 4, 8 mm with masses 1, 1, 2, 4 g (given out of order): 12.5, 25, 50, 100 % passing.
  const GradingCurve g = grading_curve({4, 1, 8, 2}, {2, 1, 4, 1});
  REQUIRE(g.size == std::vector<double>{1, 2, 4, 8});
  REQUIRE(g.passing == std::vector<double>{12.5, 25, 50, 100});
  CHECK(std::isnan(g.D10)); // below the first point
  // D30: between (2, 25) and (4, 50), log-linear: 2·2^(5/25) = 2^1.2.
  CHECK_THAT(g.D30, WithinRel(std::pow(2.0, 1.2), 1e-14));
  CHECK(g.D50 == 4);
  // D60: between (4, 50) and (8, 100): 4·2^(10/50).
  CHECK_THAT(g.D60, WithinRel(4 * std::pow(2.0, 0.2), 1e-14));
  CHECK(std::isnan(g.Cu));
  CHECK_THAT(passing_diameter(g, 12.5), WithinRel(1.0, 1e-15));
  CHECK_THAT(passing_diameter(g, 100), WithinRel(8.0, 1e-15));
  // With D10 resolved: ten equal grains of sizes 1..10: D10 = 1, D60 = 6, D30 = 3, so Cu = 6 and Cc = 1.5.
  std::vector<double> s, m;
  for (int i = 1; i <= 10; ++i) {
    s.push_back(i);
    m.push_back(1);
  }
  const GradingCurve h = grading_curve(s, m);
  CHECK_THAT(h.D10, WithinRel(1.0, 1e-14));
  CHECK_THAT(h.D30, WithinRel(3.0, 1e-14));
  CHECK_THAT(h.D60, WithinRel(6.0, 1e-14));
  CHECK_THAT(h.Cu, WithinRel(6.0, 1e-14));
  CHECK_THAT(h.Cc, WithinRel(1.5, 1e-14));
  CHECK_THROWS_AS(grading_curve({1, 2}, {1}), InvalidInputError);
  CHECK_THROWS_AS(grading_curve({}, {}), InvalidInputError);
  CHECK_THROWS_AS(grading_curve({1, -2}, {1, 1}), InvalidInputError);
}
