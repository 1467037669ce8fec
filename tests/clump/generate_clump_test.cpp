// generate_clump (generate_clump.h): the clump of each method is exactly the one of the generator it
// dispatches to, with the options passed through; names, set_spheres and the error paths.
#include "grainshape/clump/generate_clump.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/primitives.h"

#include <catch2/catch.hpp>

using namespace grainshape;

namespace {

void same_clump(const Clump& a, const Clump& b) {
  REQUIRE(a.size() == b.size());
  CHECK(a.size() > 0);
  CHECK(a.centres == b.centres);
  CHECK(a.radii == b.radii);
  CHECK(a.method == b.method);
  CHECK(a.parameters == b.parameters);
}

Mesh particle() { return ellipsoid(2.0, 1.2, 0.8, 3); }

} // namespace

TEST_CASE("generate_clump: each method equals its generator, options passed through", "[clump][generate_clump]") {
  const Mesh m = particle();
  ClumpGeneratorOptions o;
  o.favier = {5, FavierDistance::Mean};
  o.ferellec_mcdowell.dmin = 0.05;
  o.ferellec_mcdowell.rmin = 0.1;
  o.ferellec_mcdowell.max_spheres = 12;
  o.ferellec_mcdowell.seed = 9;
  o.edt.spheres = 7;
  o.edt.div = 20;
  o.edt.overlap = 0.4;
  o.optimised.spheres = 3;
  o.optimised.resolution = 24;
  o.optimised.max_sweeps = 5;
  o.optimised.restarts = 0;

  const Clump favier = generate_clump(m, ClumpMethod::Favier, o);
  same_clump(favier, favier_clump(m, o.favier));
  CHECK(favier.method == "favier");
  CHECK(favier.size() == 5);

  const Clump fm = generate_clump(m, ClumpMethod::FerellecMcDowell, o);
  same_clump(fm, ferellec_mcdowell_clump(m, o.ferellec_mcdowell));
  CHECK(fm.method == "fm");
  CHECK(fm.size() == 12);

  const Clump edt = generate_clump(m, ClumpMethod::Edt, o);
  same_clump(edt, edt_clump(m, o.edt));
  CHECK(edt.method == "edt");
  CHECK(edt.size() == 7);

  const Clump opt = generate_clump(m, ClumpMethod::Optimised, o);
  same_clump(opt, optimised_clump(m, o.optimised));
  CHECK(opt.method == "optimised");
  CHECK(opt.size() == 3);

  // Other options, other clumps: the options of the method are the ones used.
  ClumpGeneratorOptions p = o;
  p.favier.distance = FavierDistance::Max;
  CHECK(generate_clump(m, ClumpMethod::Favier, p).radii != favier.radii);
  p.ferellec_mcdowell.seed = 10;
  CHECK(generate_clump(m, ClumpMethod::FerellecMcDowell, p).centres != fm.centres);
}

TEST_CASE("generate_clump with a sphere count: set_spheres on the defaults", "[clump][generate_clump]") {
  ClumpGeneratorOptions o;
  CHECK(&o.set_spheres(4) == &o);
  CHECK(o.favier.spheres == 4);
  CHECK(o.ferellec_mcdowell.max_spheres == 4);
  CHECK(o.edt.spheres == 4);
  CHECK(o.optimised.spheres == 4);
  CHECK(o.optimised.resolution == OptimisedClumpOptions{}.resolution); // the rest stays default
  const Mesh m = particle();
  FavierOptions fo;
  fo.spheres = 4;
  same_clump(generate_clump(m, ClumpMethod::Favier, 4), favier_clump(m, fo));
  EdtOptions eo;
  eo.spheres = 4;
  same_clump(generate_clump(m, ClumpMethod::Edt, 4), edt_clump(m, eo));
  FerellecMcDowellOptions fmo;
  fmo.max_spheres = 4;
  same_clump(generate_clump(m, ClumpMethod::FerellecMcDowell, 4), ferellec_mcdowell_clump(m, fmo));
  REQUIRE_THROWS_AS(generate_clump(m, ClumpMethod::Favier, 0), InvalidInputError);
  REQUIRE_THROWS_AS(generate_clump(m, ClumpMethod::Optimised, -3), InvalidInputError);
}

TEST_CASE("clump method names round-trip, unknown names and bad options throw", "[clump][generate_clump]") {
  const std::vector<std::string> names = {"favier", "fm", "edt", "optimised"};
  REQUIRE(clump_methods().size() == names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    CHECK(to_string(clump_methods()[i]) == names[i]);
    CHECK(clump_method_from_string(names[i]) == clump_methods()[i]);
  }
  REQUIRE_THROWS_AS(clump_method_from_string("Favier"), InvalidInputError);
  REQUIRE_THROWS_AS(clump_method_from_string(""), InvalidInputError);
  ClumpGeneratorOptions o;
  o.edt.overlap = 1.5;
  REQUIRE_THROWS_AS(generate_clump(particle(), ClumpMethod::Edt, o), InvalidInputError);
  o.favier.spheres = 0;
  REQUIRE_THROWS_AS(generate_clump(particle(), ClumpMethod::Favier, o), InvalidInputError);
}
