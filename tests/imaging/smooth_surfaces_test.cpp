// The smooth label surfaces (SurfaceMethod::Smooth, the default; Lempitsky 2010) against analytic solids
// and against the voxels they come from.
#include "grainshape/imaging/label_surfaces.h"

#include "grainshape/core/checks.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "imaging/test_images.h"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>

using namespace grainshape;
using namespace grainshape::imaging;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

void require_valid_solid(const Mesh& m) {
  CheckOptions o;
  o.self_intersections = true;
  const MeshCheck c = check_mesh(m, o);
  CHECK(c.closed);
  CHECK(c.manifold);
  CHECK(c.oriented);
  CHECK(c.outward);
  CHECK(c.degenerate_faces == 0);
  CHECK(c.self_intersecting_face_pairs == 0);
}

/// Winding number of a closed triangle mesh at p: the sum of the faces' signed solid angles over 4π
/// (Van Oosterom & Strackee 1983) — 1 inside, 0 outside, 1/2 on the surface.
double winding_number(const Mesh& m, const Eigen::Vector3d& p) {
  double sum = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)).transpose() - p, b = m.V.row(m.F(f, 1)).transpose() - p,
                          c = m.V.row(m.F(f, 2)).transpose() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2 * std::atan2(num, den);
  }
  return sum / (4 * M_PI);
}

/// Area of the ellipsoid with semi-axes a, b, c by Legendre's formula (c ≤ b ≤ a) with the incomplete
/// elliptic integrals evaluated by composite Simpson quadrature (an independent computation).
double ellipsoid_area(double a, double b, double c) {
  const double phi = std::acos(c / a), k2 = (a * a * (b * b - c * c)) / (b * b * (a * a - c * c));
  const int n = 20000;
  double E = 0, F = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = phi * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const double s = std::sqrt(1 - k2 * std::sin(t) * std::sin(t));
    E += w * s;
    F += w / s;
  }
  E *= phi / (3 * n);
  F *= phi / (3 * n);
  const double sp = std::sin(phi);
  return 2 * M_PI * c * c + 2 * M_PI * a * b / sp * (E * sp * sp + F * std::cos(phi) * std::cos(phi));
}

/// A rotated ellipsoid voxelised centre-in-solid with unit-free voxel size h, centred off the lattice.
LabelImage rotated_ellipsoid(const Eigen::Vector3d& r, const Eigen::Vector3d& h, const Eigen::Matrix3d& R,
                             const Eigen::Vector3d& shift) {
  const Eigen::Matrix3d Q = R * r.cwiseInverse().cwiseAbs2().asDiagonal() * R.transpose();
  std::array<std::int64_t, 3> dims{};
  for (int a = 0; a < 3; ++a) dims[a] = 2 * static_cast<std::int64_t>(std::ceil(r.maxCoeff() / h[a])) + 5;
  return test::make_image(dims, h, [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d x = p - shift;
    return x.dot(Q * x) <= 1.0 ? 1u : 0u;
  });
}

LabelSurface smooth_surface(const LabelImage& im, SurfaceMethod m = SurfaceMethod::Smooth) {
  LabelSurfaceOptions o;
  o.surface.method = m;
  LabelSurfaceResult r = label_surfaces(im, o);
  REQUIRE(r.surfaces.size() == 1);
  return std::move(r.surfaces[0]);
}

const Eigen::Matrix3d kTurn = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();

} // namespace

TEST_CASE("smooth is the default and names round-trip", "[imaging][smooth]") {
  CHECK(LabelSurfaceOptions{}.surface.method == SurfaceMethod::Smooth);
  for (SurfaceMethod m : {SurfaceMethod::Smooth, SurfaceMethod::ThinPlate, SurfaceMethod::Staircase})
    CHECK(surface_method_from_string(to_string(m)) == m);
  CHECK_THROWS_AS(surface_method_from_string("cubes"), InvalidInputError);
  LabelSurfaceOptions o;
  o.surface.band = 0;
  CHECK_THROWS_AS(label_surfaces(test::ellipsoid_image({1, 1, 1}, {0.5, 0.5, 0.5}), o), InvalidInputError);
  o.surface.band = 2;
  o.surface.tolerance = std::nan("");
  CHECK_THROWS_AS(label_surfaces(test::ellipsoid_image({1, 1, 1}, {0.5, 0.5, 0.5}), o), InvalidInputError);
}

TEST_CASE("smooth surface of a voxelised ellipsoid measures like the ellipsoid, not like its voxels", "[imaging][smooth]") {
  // Semi-axes 20 x 12 x 8 voxels, turned and shifted off the lattice. Analytic: V = 4/3 pi abc, A by
  // Legendre. The staircase is +22 % in area here (the issue this method fixes); the smooth surface is
  // held to the validation targets for semi-axes >= 8 voxels (area 1.5 %, volume 0.5 %, sphericity 0.01).
  const Eigen::Vector3d r(20, 12, 8);
  const LabelImage im = rotated_ellipsoid(r, {1, 1, 1}, kTurn, {0.3, -0.2, 0.1});
  const double V = 4.0 / 3.0 * M_PI * r.prod(), A = ellipsoid_area(20, 12, 8);
  const double sph_true = std::cbrt(36 * M_PI * V * V) / A;
  const LabelSurface st = smooth_surface(im, SurfaceMethod::Staircase);
  CHECK(surface_area(st.mesh) / A - 1 > 0.15); // the bias is real
  const LabelSurface s = smooth_surface(im);
  require_valid_solid(s.mesh);
  const double area = surface_area(s.mesh);
  INFO("area " << area << " vs " << A << ", volume " << s.mesh_volume << " vs " << V);
  CHECK_THAT(area, WithinRel(A, 0.015));
  CHECK_THAT(s.mesh_volume, WithinRel(V, 0.005));
  CHECK_THAT(std::cbrt(36 * M_PI * s.mesh_volume * s.mesh_volume) / area, WithinAbs(sph_true, 0.01));
  CHECK(s.method == SurfaceMethod::Smooth);
  CHECK_FALSE(s.under_resolved);
}

TEST_CASE("smooth surface keeps every voxel centre on its side", "[imaging][smooth]") {
  // The field is positive exactly at the label's centres: winding number 1 at every inside centre and
  // 0 at every outside one (tolerance 1e-6 on the quadrature-free solid-angle sum).
  const LabelImage im = rotated_ellipsoid({4, 3, 2}, {1, 1, 1}, kTurn, {0.25, 0.1, -0.3});
  for (SurfaceMethod m : {SurfaceMethod::Smooth, SurfaceMethod::ThinPlate}) {
    const LabelSurface s = smooth_surface(im, m);
    require_valid_solid(s.mesh);
    CHECK(s.under_resolved); // 100 voxels
    int wrong = 0;
    for (std::int64_t k = 0; k < im.dims[2]; ++k)
      for (std::int64_t j = 0; j < im.dims[1]; ++j)
        for (std::int64_t i = 0; i < im.dims[0]; ++i) {
          const double w = winding_number(s.mesh, im.position(double(i), double(j), double(k)));
          const double expected = im.at(i, j, k) == 1 ? 1 : 0;
          if (std::abs(w - expected) > 1e-6) ++wrong;
        }
    INFO(to_string(m));
    CHECK(wrong == 0);
  }
}

TEST_CASE("smooth surfaces with anisotropic voxels match the solid", "[imaging][smooth]") {
  // The same ellipsoid 16 x 12 x 9 sampled with voxels 1 x 1 x 1.5: area and volume within the targets.
  const Eigen::Vector3d r(16, 12, 9);
  const LabelImage im = rotated_ellipsoid(r, {1, 1, 1.5}, kTurn, {0.2, 0.3, -0.1});
  const LabelSurface s = smooth_surface(im);
  require_valid_solid(s.mesh);
  CHECK_THAT(surface_area(s.mesh), WithinRel(ellipsoid_area(16, 12, 9), 0.015));
  CHECK_THAT(s.mesh_volume, WithinRel(4.0 / 3.0 * M_PI * r.prod(), 0.01));
}

TEST_CASE("touching labels: closed surfaces that meet but never cross, volumes add up", "[imaging][smooth]") {
  // A ball of radius 9 voxels cut by the tilted plane n.x = 0.5 into labels 1 and 2, sharing a face of
  // voxels, and a small third label (6 voxels) on the ball's side touching label 2.
  const Eigen::Vector3d n = Eigen::Vector3d(1, 0.3, 0.2).normalized();
  LabelImage im = test::make_image({25, 25, 25}, {1, 1, 1}, [&](const Eigen::Vector3d& p) -> std::uint32_t {
    if (p.norm() > 9) return 0;
    return n.dot(p) < 0.5 ? 1u : 2u;
  });
  im.labels[im.index(23, 12, 12)] = 3;
  for (std::int64_t k = 10; k <= 14; ++k) im.labels[im.index(22, 12, k)] = 3;
  for (SurfaceMethod m : {SurfaceMethod::Smooth, SurfaceMethod::Staircase}) {
    LabelSurfaceOptions o;
    o.surface.method = m;
    const LabelSurfaceResult r = label_surfaces(im, o);
    REQUIRE(r.surfaces.size() == 3);
    double voxels = 0, mesh = 0;
    for (const LabelSurface& s : r.surfaces) {
      require_valid_solid(s.mesh);
      voxels += s.voxel_volume;
      mesh += s.mesh_volume;
    }
    INFO(to_string(m) << ": mesh " << mesh << ", voxels " << voxels);
    CHECK_THAT(mesh, WithinRel(voxels, 0.005 + (m == SurfaceMethod::Staircase ? 0.01 : 0)));
    // No point just inside one label's solid lies inside another's: every face centroid of A moved
    // 1e-4 voxels along A's inward normal has winding number < 1/2 with respect to B. (Points on the
    // surfaces themselves are not tested: where both meet at the edge midpoints they lie on both.)
    for (std::size_t a = 0; a < r.surfaces.size(); ++a)
      for (std::size_t b = 0; b < r.surfaces.size(); ++b) {
        if (a == b) continue;
        const Mesh& A = r.surfaces[a].mesh;
        const Mesh& B = r.surfaces[b].mesh;
        double worst = 0;
        for (Eigen::Index f = 0; f < A.F.rows(); ++f) {
          const Eigen::Vector3d p0 = A.V.row(A.F(f, 0)).transpose(), p1 = A.V.row(A.F(f, 1)).transpose(),
                                p2 = A.V.row(A.F(f, 2)).transpose();
          const Eigen::Vector3d inward = -(p1 - p0).cross(p2 - p0).normalized();
          worst = std::max(worst, winding_number(B, (p0 + p1 + p2) / 3 + 1e-4 * inward));
        }
        INFO("label " << r.surfaces[a].statistics.label << " in label " << r.surfaces[b].statistics.label);
        CHECK(worst < 0.5);
      }
  }
}

TEST_CASE("smooth surface converges on spheres, where the staircase does not", "[imaging][smooth]") {
  // Sphere of radius R voxels: the staircase's area error stays near +20 % whatever R; the smooth one
  // falls below 1 % from R = 10 on (the validation chart has the whole curve).
  for (double R : {10.0, 16.0}) {
    const LabelImage im = rotated_ellipsoid({R, R, R}, {1, 1, 1}, kTurn, {0.31, 0.17, -0.05});
    const double A = 4 * M_PI * R * R;
    const double e_stair = surface_area(smooth_surface(im, SurfaceMethod::Staircase).mesh) / A - 1;
    const double e_smooth = surface_area(smooth_surface(im).mesh) / A - 1;
    INFO("R " << R << ": staircase " << e_stair << ", smooth " << e_smooth);
    CHECK(e_stair > 0.15);
    CHECK(std::abs(e_smooth) < 0.01);
  }
}
