// The readers on the shared instrument files (reference values from SurfaceTopography's and Gwyddion's
// tests, ../shared/data/SOURCES.md), the writers' round trips, and the bad-file errors.
#include "test_util.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/roughness/areal_parameters.h"
#include "grainshape/roughness/form_removal.h"
#include "grainshape/roughness/grid_text.h"
#include "grainshape/roughness/metropro.h"
#include "grainshape/roughness/profile_parameters.h"
#include "grainshape/roughness/profile_text.h"
#include "grainshape/roughness/surface_io.h"
#include "grainshape/roughness/x3p.h"
#include "grainshape/roughness/xyz.h"

#include <cstdio>
#include <fstream>

using namespace grainshape::roughness;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using roughness_test::have_shared;
using roughness_test::shared_file;

TEST_CASE("x3p-2.x3p: SurfaceTopography's RMS height and gradient, Gwyddion's statistics", "[roughness][x3p]") {
  if (!have_shared("x3p-2.x3p")) return;
  const HeightMap m = read_x3p_map(shared_file("x3p-2.x3p"));
  REQUIRE(m.rows() == 650);
  REQUIRE(m.cols() == 650);
  CHECK(m.dx == 1.27656509837346e-07);
  CHECK(m.dy == 3.14582113527746e-07);
  CHECK_FALSE(m.has_mask());
  ArealOptions o;
  o.autocorrelation = false;
  const ArealParameters p = areal_parameters(m, o);
  // SurfaceTopography: rms_height, and rms_gradient = forward differences on the common (M−1)(N−1) grid.
  CHECK_THAT(p.Sq, WithinRel(7.728033273597876e-08, 1e-12));
  CHECK_THAT(root_mean_square_gradient(m, SlopeScheme::ForwardCommonGrid), WithinRel(0.062070074, 1e-8));
  // Gwyddion 2.62 (SOURCES.md), to its printed digits.
  CHECK_THAT(p.Sa, WithinRel(6.19546557e-08, 1e-8));
  CHECK_THAT(p.Sq, WithinRel(7.72803327e-08, 1e-8));
  CHECK_THAT(p.Ssk, WithinRel(-0.346788601, 1e-8));
  CHECK_THAT(p.Sku, WithinRel(2.94193374, 1e-8));
  CHECK_THAT(p.Sku - 3, WithinRel(-0.0580662647, 1e-7)); // Gwyddion prints the excess
  CHECK_THAT(p.Sp, WithinRel(2.42407338e-07, 1e-8));
  CHECK_THAT(p.Sv, WithinRel(3.11928862e-07, 1e-8));
  CHECK_THAT(p.Sz, WithinRel(5.543362e-07, 1e-6));
  CHECK_THAT(p.Sdq, WithinRel(0.0620740475, 1e-8));
  CHECK_THAT(p.Sdr * 100, WithinRel(0.188736772, 1e-8));
}

TEST_CASE("Texture_512.csv: SHAPE's and Gwyddion's values", "[roughness][csv]") {
  if (!have_shared("Texture_512.csv")) return;
  const HeightMap m = read_grid_text(shared_file("Texture_512.csv"));
  REQUIRE(m.rows() == 512);
  REQUIRE(m.cols() == 512);
  CHECK(m.dx == 1.953125e-4);
  CHECK(m.dy == 1.953125e-4);
  ArealOptions o;
  o.autocorrelation = false;
  const ArealParameters p = areal_parameters(m, o);
  // SHAPE (4-5 digits).
  CHECK_THAT(p.Sq, WithinRel(1.0000e-3, 5e-5));
  CHECK_THAT(p.Sa, WithinRel(7.9532e-4, 1e-4));
  CHECK_THAT(p.Sku, WithinRel(3.0179, 5e-5));
  CHECK_THAT(p.Ssk, WithinRel(-0.05232, 1e-4));
  CHECK_THAT(root_mean_square_gradient(m, SlopeScheme::ShapeNormalisation), WithinRel(0.90162, 1e-5));
  CHECK_THAT(root_mean_square_gradient(m, SlopeScheme::ForwardCommonGrid), WithinRel(0.90080, 1e-5));
  CHECK_THAT(root_mean_square_gradient(m, SlopeScheme::Central), WithinRel(0.80986, 1e-5));
  // Gwyddion 2.62.
  CHECK_THAT(p.Sa, WithinRel(7.95318817e-04, 1e-8));
  CHECK_THAT(p.Sq, WithinRel(9.99999997e-04, 1e-8));
  CHECK_THAT(p.Ssk, WithinRel(-0.0523164859, 1e-8));
  CHECK_THAT(p.Sku, WithinRel(3.01793546, 1e-8));
  CHECK_THAT(p.Sp, WithinRel(0.004184034, 1e-8));
  CHECK_THAT(p.Sv, WithinRel(0.00364895779, 1e-8));
  CHECK_THAT(p.Sz, WithinRel(0.00783299179, 1e-8));
  CHECK_THAT(p.Sdq, WithinRel(0.900737003, 1e-8));
  CHECK_THAT(p.Sdr * 100, WithinRel(30.600395, 1e-7));
}

TEST_CASE("dektak-1.csv: SurfaceTopography's RMS height and slope", "[roughness][dektak]") {
  if (!have_shared("dektak-1.csv")) return;
  const Profile p = read_profile_text(shared_file("dektak-1.csv"));
  REQUIRE(p.size() == 9600);
  CHECK(p.units == "um");
  CHECK_THAT(p.dx, WithinRel(1500.0 / 9600, 1e-6)); // the printed x are rounded to 0.1 µm
  // SurfaceTopography integrates the linear interpolant through the printed (rounded) x.
  ProfileOptions o;
  o.piecewise_linear = true;
  const ProfileParameters r = profile_parameters(p, o);
  CHECK_THAT(r.Rq, WithinRel(4.763596, 2e-7));
  CHECK_THAT(r.Rdq, WithinRel(0.015448, 3e-5));
  // The discrete definitions on the uniform grid differ by 1e-4 (Rq) and 6 % (Rdq: the rounded x steps
  // alternate 0.1 and 0.2 µm, which inflates the slopes).
  const ProfileParameters u = profile_parameters(p);
  CHECK_THAT(u.Rq, WithinRel(4.7642329, 1e-7));
  CHECK_THAT(u.Rdq, WithinRel(0.0145545, 1e-5));
}

TEST_CASE("metropro-1.dat: SurfaceTopography's RMS height raw and after curvature removal", "[roughness][metropro]") {
  if (!have_shared("metropro-1.dat")) return;
  const HeightMap m = read_metropro(shared_file("metropro-1.dat"));
  REQUIRE(m.cols() == 640);
  REQUIRE(m.rows() == 480);
  CHECK_THAT(m.dx * 640, WithinRel(0.7028813e-3, 1e-6));
  ArealOptions o;
  o.autocorrelation = false;
  const ArealParameters raw = areal_parameters(m, o);
  FormOptions f;
  f.type = FormType::Polynomial;
  f.degree = 2;
  const FormRemoval fr = remove_form(m, f);
  const ArealParameters lev = areal_parameters(fr.residual, o);
  CHECK_THAT(raw.Sq, WithinRel(7.528822e-08, 1e-6));
  CHECK_THAT(lev.Sq, WithinRel(3.911386e-09, 1e-6));
}
