// roughness_chain (roughness_chain.h): form removal → λs → λc (Gaussian or robust) → parameters in one
// call gives exactly the step-by-step computation; analytic checks of the chain; its error paths.
#include "grainshape/core/exceptions.h"
#include "grainshape/roughness/robust_gaussian_filter.h"
#include "grainshape/roughness/roughness_chain.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace grainshape;
using namespace grainshape::roughness;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double pi = std::numbers::pi;

/// A tilted, curved sinusoid with a scratch: every step of the chain changes it.
HeightMap test_map() {
  HeightMap m = roughness_test::make_map(48, 96, 1.0, 1.0, [](double x, double y) {
    return 0.3 * std::sin(2 * pi * x / 16) + 0.1 * std::sin(2 * pi * (x + 2 * y) / 5) + 0.02 * x - 0.01 * y +
           1e-4 * (x - 40) * (x - 40) - (x >= 50 && x < 53 ? 2.0 : 0.0);
  });
  return m;
}

Profile test_profile() {
  Profile p;
  p.z.resize(300);
  p.dx = 0.5;
  for (Eigen::Index k = 0; k < p.z.size(); ++k) {
    const double x = static_cast<double>(k) * p.dx;
    p.z(k) = 0.2 * std::sin(2 * pi * x / 15) + 0.05 * std::sin(2 * pi * x / 2.1) + 0.01 * x + 2e-4 * x * x -
             (k >= 150 && k < 153 ? 1.0 : 0.0);
  }
  return p;
}

void same(const ArealParameters& a, const ArealParameters& b) {
  CHECK(a.Sa == b.Sa);
  CHECK(a.Sq == b.Sq);
  CHECK(a.Ssk == b.Ssk);
  CHECK(a.Sku == b.Sku);
  CHECK(a.Sp == b.Sp);
  CHECK(a.Sv == b.Sv);
  CHECK(a.Sdq == b.Sdq);
  CHECK(a.Sdr == b.Sdr);
  CHECK(a.Sal == b.Sal);
  CHECK(a.Str == b.Str);
  CHECK(a.points == b.points);
}

void same(const ProfileParameters& a, const ProfileParameters& b) {
  CHECK(a.Ra == b.Ra);
  CHECK(a.Rq == b.Rq);
  CHECK(a.Rsk == b.Rsk);
  CHECK(a.Rku == b.Rku);
  CHECK(a.Rp == b.Rp);
  CHECK(a.Rv == b.Rv);
  CHECK(a.Rz == b.Rz);
  CHECK(a.Rdq == b.Rdq);
  CHECK(a.points == b.points);
}

} // namespace

TEST_CASE("roughness chain, areal Gaussian: the steps one by one", "[roughness][chain]") {
  const HeightMap m = test_map();
  RoughnessChainOptions o;
  o.form.type = FormType::Polynomial;
  o.form.degree = 2;
  o.lambda_s = 2.5;
  o.lambda_c = 25;
  o.edge = GENERATE(FilterEdge::Renormalise, FilterEdge::Periodic);
  o.areal.slope = SlopeScheme::Central;
  const ArealRoughness r = roughness_chain(m, o);

  FormOptions fo;
  fo.type = FormType::Polynomial;
  fo.degree = 2;
  const FormRemoval fr = remove_form(m, fo);
  const FilteredSurface f = gaussian_filter(fr.residual, GaussianFilterOptions{25, 2.5, o.edge});
  ArealOptions ao;
  ao.slope = SlopeScheme::Central;
  const ArealParameters p = areal_parameters(f.roughness, ao);

  CHECK(r.form.rms_residual == fr.rms_residual);
  CHECK(r.primary.z == f.primary.z);
  CHECK(r.waviness.z == f.waviness.z);
  CHECK(r.roughness.z == f.roughness.z);
  CHECK_FALSE(r.robust);
  same(r.parameters, p);
  // Each step did something: the form, the S-filter and the L-filter all change the heights.
  CHECK(r.form.rms_residual > 0.1);
  CHECK(r.parameters.Sq < fr.rms_residual);
  CHECK((r.primary.z - r.form.residual.z).cwiseAbs().maxCoeff() > 0.01);
}

TEST_CASE("roughness chain, areal robust: λs low-pass then the robust regression", "[roughness][chain][robust]") {
  const HeightMap m = test_map();
  RoughnessChainOptions o;
  o.form.type = FormType::Plane;
  o.lambda_s = 2;
  o.lambda_c = 20;
  o.robust = true;
  o.robust_order = 1;
  const ArealRoughness r = roughness_chain(m, o);

  const FormRemoval fr = remove_form(m, FormOptions{FormType::Plane});
  const HeightMap primary = gaussian_lowpass(fr.residual, 2, FilterEdge::Renormalise);
  RobustFilterOptions ro;
  ro.lambda_c = 20;
  ro.order = 1;
  const RobustFilterResult rr = robust_gaussian_filter(primary, ro);
  const ArealParameters p = areal_parameters(rr.roughness, {});

  CHECK(r.primary.z == primary.z);
  CHECK(r.roughness.z == rr.roughness.z);
  CHECK(r.weights == rr.weights);
  REQUIRE(r.robust);
  CHECK(r.robust_summary.order == 1);
  CHECK(r.robust_summary.iterations == rr.iterations);
  CHECK(r.robust_summary.converged == rr.converged);
  CHECK(r.robust_summary.c == rr.c);
  CHECK(r.robust_summary.zero_weight_points == (rr.weights.array() == 0.0).count());
  CHECK(r.robust_summary.zero_weight_points >= 3 * 48); // the scratch, 3 columns of 48 rows
  same(r.parameters, p);
  // The robust mean line is not pulled into the scratch: its depth survives (≈ 2), the linear filter's less.
  o.robust = false;
  o.robust_order = 0;
  CHECK(r.parameters.Sv > roughness_chain(m, o).parameters.Sv + 0.1);
}

TEST_CASE("roughness chain, profiles: Gaussian and robust as the steps", "[roughness][chain]") {
  const Profile prof = test_profile();
  RoughnessChainOptions o;
  o.form.type = FormType::Polynomial;
  o.form.degree = 2;
  o.lambda_s = 1;
  o.lambda_c = 10;
  o.profile.slope = ProfileSlopeScheme::SevenPoint;
  const ProfileRoughness g = roughness_chain(prof, o);
  const Profile levelled = remove_form(prof, 2);
  const FilteredProfile f = gaussian_filter(levelled, GaussianFilterOptions{10, 1, FilterEdge::Renormalise});
  ProfileOptions po;
  po.slope = ProfileSlopeScheme::SevenPoint;
  CHECK(g.levelled.z == levelled.z);
  CHECK(g.roughness.z == f.roughness.z);
  CHECK_FALSE(g.robust);
  same(g.parameters, profile_parameters(f.roughness, po));

  o.robust = true;
  o.robust_order = 2;
  const ProfileRoughness r = roughness_chain(prof, o);
  RobustFilterOptions ro;
  ro.lambda_c = 10;
  ro.order = 2;
  const RobustProfileResult rr = robust_gaussian_filter(gaussian_lowpass(levelled, 1), ro);
  CHECK(r.roughness.z == rr.roughness.z);
  CHECK(r.robust_summary.iterations == rr.iterations);
  CHECK(r.robust_summary.zero_weight_points == (rr.weights.array() == 0.0).count());
  same(r.parameters, profile_parameters(rr.roughness, po));

  // Form types map to degrees: Mean = 0, Plane = 1, None = untouched.
  RoughnessChainOptions plain;
  plain.form.type = FormType::Mean;
  CHECK(roughness_chain(prof, plain).levelled.z == remove_form(prof, 0).z);
  plain.form.type = FormType::Plane;
  CHECK(roughness_chain(prof, plain).levelled.z == remove_form(prof, 1).z);
  plain.form.type = FormType::None;
  CHECK(roughness_chain(prof, plain).levelled.z == prof.z);
}

TEST_CASE("roughness chain: a sinusoid on a plane gives A/sqrt(2) after plane removal", "[roughness][chain]") {
  // z = A sin(2πx/λ) + tilt over whole periods: removing the plane leaves Sq = A/√2 up to the tilt's
  // cross term with the sinusoid (small over 10 periods), and λc = λ (periodic) halves the amplitude (ISO 16610-61).
  const double A = 0.25, lam = 8;
  const HeightMap m = roughness_test::make_map(16, 80, 1.0, 1.0, [&](double x, double y) {
    return A * std::sin(2 * pi * x / lam) + 0.03 * x + 0.02 * y + 5;
  });
  RoughnessChainOptions o;
  const ArealRoughness r = roughness_chain(m, o);
  CHECK_THAT(r.parameters.Sq, WithinRel(A / std::sqrt(2.0), 0.02));
  CHECK_THAT(r.parameters.Ssk, WithinAbs(0, 0.05));
  const HeightMap flat = roughness_test::make_map(16, 80, 1.0, 1.0, [&](double x, double) { return A * std::sin(2 * pi * x / lam); });
  o.form.type = FormType::None;
  o.lambda_c = lam;
  o.edge = FilterEdge::Periodic;
  CHECK_THAT(roughness_chain(flat, o).parameters.Sq, WithinRel(0.5 * A / std::sqrt(2.0), 1e-6));
}

TEST_CASE("roughness chain: inconsistent options and profile forms are refused", "[roughness][chain]") {
  const HeightMap m = test_map();
  const Profile p = test_profile();
  RoughnessChainOptions o;
  o.lambda_c = 10;
  o.lambda_s = 10;
  REQUIRE_THROWS_AS(roughness_chain(m, o), InvalidInputError);
  REQUIRE_THROWS_AS(roughness_chain(p, o), InvalidInputError);
  o = {};
  o.robust = true; // no λc
  REQUIRE_THROWS_AS(roughness_chain(m, o), InvalidInputError);
  o = {};
  o.robust_order = 1; // no robust
  REQUIRE_THROWS_AS(roughness_chain(p, o), InvalidInputError);
  o = {};
  o.form.type = FormType::Sphere;
  REQUIRE_THROWS_AS(roughness_chain(p, o), InvalidInputError);
  o.form.type = FormType::Cylinder;
  REQUIRE_THROWS_AS(roughness_chain(p, o), InvalidInputError);
  o.form.type = FormType::Polynomial;
  o.form.degree = 11;
  REQUIRE_THROWS_AS(roughness_chain(m, o), InvalidInputError);
}
