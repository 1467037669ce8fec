// The optimised generator's surface refinement, sphere limits and objective weights (optimised_clump.h,
// docs/clump.md "Surface fit"). References: clump_quality (exact union, grid symmetric difference) and
// the mesh's divergence-theorem mass properties.
#include "grainshape/clump/clump_quality.h"
#include "grainshape/clump/optimised_clump.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/primitives.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace grainshape;

namespace {

double mass_error(const ClumpQuality& q) {
  return std::max(std::abs(q.volume_error), q.moment_errors.cwiseAbs().maxCoeff());
}

double d_eq(const Mesh& m) { return std::cbrt(6 * mass_properties(m).volume / std::numbers::pi); }

} // namespace

TEST_CASE("optimised clump: the surface refinement fits the surface better and keeps the mass properties",
          "[clump][optimised][surface]") {
  const Mesh m = ellipsoid(3, 2, 1, 4);
  OptimisedClumpOptions o;
  o.spheres = 20;
  OptimisedClumpOptions legacy = o;
  legacy.surface_refinement = false;
  const ClumpQuality a = clump_quality(optimised_clump(m, legacy), m);
  const ClumpQuality b = clump_quality(optimised_clump(m, o), m);
  INFO("mass-first: symmetric difference " << a.symmetric_difference << ", mass error " << mass_error(a));
  INFO("refined:    symmetric difference " << b.symmetric_difference << ", mass error " << mass_error(b));
  CHECK(b.symmetric_difference < 0.9 * a.symmetric_difference);
  // The penalty holds e_V and e_I (on the voxels) within max(mass_tolerance = 0.75 %, the mass-first
  // value); the exact errors differ from the voxel ones by the discretisation (~0.5 % here).
  CHECK(std::abs(b.volume_error) <= std::max(0.0075, std::abs(a.volume_error)) + 0.005);
  CHECK(b.moment_errors.cwiseAbs().maxCoeff() <= std::max(0.0075, a.moment_errors.cwiseAbs().maxCoeff()) + 0.005);
  // The weights of the refinement only matter when it runs.
  legacy.weights.symmetric_difference = 3;
  const Clump c1 = optimised_clump(m, legacy);
  legacy.weights = ClumpObjectiveWeights{};
  const Clump c2 = optimised_clump(m, legacy);
  CHECK(c1.centres == c2.centres);
  CHECK(c1.radii == c2.radii);
  // Deterministic.
  const Clump d1 = optimised_clump(m, o), d2 = optimised_clump(m, o);
  CHECK(d1.centres == d2.centres);
  CHECK(d1.radii == d2.radii);
}

TEST_CASE("optimised clump: one-sided weights move the surface error to the other side",
          "[clump][optimised][surface]") {
  const Mesh m = ellipsoid(3, 2, 1, 4);
  OptimisedClumpOptions o;
  o.spheres = 15;
  o.weights.mass_penalty = 0; // let the surface terms decide
  o.weights.outside = 20;     // protrusion costs
  const ClumpQuality in = clump_quality(optimised_clump(m, o), m);
  o.weights.outside = 0;
  o.weights.uncovered = 20; // missing grain costs
  const ClumpQuality out = clump_quality(optimised_clump(m, o), m);
  INFO("outside-weighted: outside " << in.volume_outside << " uncovered " << in.volume_uncovered);
  INFO("uncovered-weighted: outside " << out.volume_outside << " uncovered " << out.volume_uncovered);
  CHECK(in.volume_outside < out.volume_outside);
  CHECK(in.volume_uncovered > out.volume_uncovered);
}

TEST_CASE("optimised clump: minimum radius and maximum overlap depth relative to d_eq", "[clump][optimised][surface]") {
  const Mesh m = ellipsoid(3, 2, 1, 4);
  const double d = d_eq(m);
  OptimisedClumpOptions o;
  o.spheres = 12;
  o.min_radius_fraction = 0.2;
  const Clump c = optimised_clump(m, o);
  CHECK(c.radii.minCoeff() >= 0.2 * d * (1 - 1e-12));
  o.min_radius_fraction = 0;
  o.max_overlap_fraction = 0.15;
  const Clump k = optimised_clump(m, o);
  double worst = -1e300;
  for (Eigen::Index i = 0; i < k.size(); ++i)
    for (Eigen::Index j = i + 1; j < k.size(); ++j)
      worst = std::max(worst, k.radii(i) + k.radii(j) - (k.centres.row(i) - k.centres.row(j)).norm());
  INFO("deepest overlap " << worst / d << " d_eq");
  CHECK(worst <= 0.15 * d * (1 + 1e-9));
  // Without the limit the same clump overlaps more deeply (the limit did something).
  o.max_overlap_fraction = 0;
  const Clump free = optimised_clump(m, o);
  double free_worst = -1e300;
  for (Eigen::Index i = 0; i < free.size(); ++i)
    for (Eigen::Index j = i + 1; j < free.size(); ++j)
      free_worst =
          std::max(free_worst, free.radii(i) + free.radii(j) - (free.centres.row(i) - free.centres.row(j)).norm());
  CHECK(free_worst > 0.15 * d);
}

TEST_CASE("optimised clump: bad weights and limits", "[clump][optimised][surface]") {
  const Mesh m = box(1, 1, 1);
  OptimisedClumpOptions o;
  o.weights.volume = -1;
  REQUIRE_THROWS_AS(optimised_clump(m, o), InvalidInputError);
  o.weights = ClumpObjectiveWeights{0, 0, 0, 0, 0, 0, 0, 0};
  REQUIRE_THROWS_AS(optimised_clump(m, o), InvalidInputError);
  o.weights = {};
  o.weights.mass_tolerance = std::nan("");
  REQUIRE_THROWS_AS(optimised_clump(m, o), InvalidInputError);
  o.weights = {};
  o.min_radius_fraction = 0.5;
  REQUIRE_THROWS_AS(optimised_clump(m, o), InvalidInputError);
  o.min_radius_fraction = 0;
  o.max_overlap_fraction = -0.1;
  REQUIRE_THROWS_AS(optimised_clump(m, o), InvalidInputError);
  o.max_overlap_fraction = 0;
  o.relocations = -1;
  REQUIRE_THROWS_AS(optimised_clump(m, o), InvalidInputError);
  o.relocations = 0;
  o.refinement_continuation = {};
  REQUIRE_THROWS_AS(optimised_clump(m, o), InvalidInputError);
  o.refinement_continuation = {0.5, 0};
  REQUIRE_THROWS_AS(optimised_clump(m, o), InvalidInputError);
}
