// selection_cost (fidelity_select.h): faces or spheres of per-particle selections against one fixed level.
#include <grainshape/core/exceptions.h>
#include <grainshape/core/primitives.h>
#include <grainshape/fidelity/fidelity_select.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("selection cost: totals, fraction saved and the uniform level", "[fidelity][select][cost]") {
  const SelectionCost c = selection_cost({120, 60, 200}, 500);
  CHECK(c.particles == 3);
  CHECK(c.selected_total == 380);
  CHECK(c.fixed_level == 500);
  CHECK(c.fixed_total == 1500);
  CHECK_THAT(c.saved, WithinRel(1.0 - 380.0 / 1500.0, 1e-15));
  CHECK(c.uniform_level == 200);
  CHECK(c.uniform_total == 600);
  // A baseline below the selections: negative saving.
  const SelectionCost more = selection_cost({120, 60, 200}, 100);
  CHECK_THAT(more.saved, WithinAbs(1.0 - 380.0 / 300.0, 1e-15));
  CHECK(more.saved < 0);
}

TEST_CASE("selection cost: nothing selected or no baseline gives no fraction", "[fidelity][select][cost]") {
  const SelectionCost none = selection_cost({}, 500);
  CHECK(none.particles == 0);
  CHECK(none.selected_total == 0);
  CHECK(none.fixed_total == 0);
  CHECK(std::isnan(none.saved));
  CHECK(none.uniform_level == 0);
  const SelectionCost no_base = selection_cost({10, 20}, 0);
  CHECK(no_base.particles == 2);
  CHECK(no_base.selected_total == 30);
  CHECK(std::isnan(no_base.saved));
  CHECK(no_base.uniform_total == 40);
  REQUIRE_THROWS_AS(selection_cost({10}, -1), InvalidInputError);
  REQUIRE_THROWS_AS(selection_cost({10, -2}, 50), InvalidInputError);
}

TEST_CASE("selection cost of real selections: fewest Favier spheres of two ellipsoids", "[fidelity][select][cost]") {
  SelectionOptions so;
  so.tolerances = {{"volume", 0.2}};
  so.max_spheres = 12;
  so.fidelity.clump_surface_resolution = 32;
  so.fidelity.dimension_sources.resize(1);
  std::vector<long> counts;
  for (const Mesh& m : {ellipsoid(4, 1, 1, 3), ellipsoid(6, 1, 1, 3)}) {
    const Selection s = select_spheres(m, ClumpMethod::Favier, so);
    REQUIRE(s.found);
    CHECK(s.level.count <= 12);
    counts.push_back(s.level.count);
  }
  const SelectionCost c = selection_cost(counts, 12);
  CHECK(c.particles == 2);
  CHECK(c.selected_total == counts[0] + counts[1]);
  CHECK(c.uniform_level == std::max(counts[0], counts[1]));
  CHECK_THAT(c.saved, WithinRel(1.0 - static_cast<double>(counts[0] + counts[1]) / 24.0, 1e-15));
}
