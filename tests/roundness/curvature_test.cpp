#include "roundness/test_shapes.h"

#include <grainshape/core/exceptions.h>
#include <grainshape/core/primitives.h>
#include <grainshape/roundness/curvature.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>
#include <vector>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// Mean relative error of H and K over the vertices of one ring v = v0 of torus(3, 1, 300, 100).
struct RingError {
  double H, K;
};
RingError ring_error(const Mesh& m, const Curvature& c, int j, double H_exact, double K_exact) {
  double eH = 0, eK = 0;
  int n = 0;
  for (int i = 0; i < 300; ++i) {
    const int v = i * 100 + j; // torus(): vertex (i, j) at index i·nv + j
    eH += std::abs(c.H(v) - H_exact);
    eK += std::abs(c.K(v) - K_exact);
    ++n;
  }
  (void)m;
  return {eH / n / std::abs(H_exact), K_exact != 0 ? eK / n / std::abs(K_exact) : eK / n};
}

} // namespace

TEST_CASE("thesis torus: the default estimator beats SHAPE's Table 3.4 errors fivefold", "[curvature]") {
  const Mesh m = torus(3, 1, 300, 100);
  // The vertex layout assumed by ring_error: (i, j) = (u, v) index at i·nv + j.
  REQUIRE_THAT(m.V(0, 0), WithinAbs(4, 1e-12));
  REQUIRE_THAT(m.V(25, 2), WithinAbs(1, 1e-12));
  for (const CurvatureEstimator e : {CurvatureEstimator::Jet, CurvatureEstimator::Meyer}) {
    CurvatureOptions o;
    o.estimator = e;
    const Curvature c = compute_curvature(m, o);
    const RingError outer = ring_error(m, c, 0, 0.625, 0.25);
    const RingError top = ring_error(m, c, 25, 0.5, 0);
    const RingError inner = ring_error(m, c, 50, 0.25, -0.5);
    std::printf("torus %s: outer H %.3g%% K %.3g%%, top H %.3g%% (|K| %.3g), inner H %.3g%% K %.3g%%\n",
                to_string(e).c_str(), 100 * outer.H, 100 * outer.K, 100 * top.H, top.K, 100 * inner.H,
                100 * inner.K);
    if (e == CurvatureOptions{}.estimator) {
      CHECK(outer.K < 0.0044 / 5);
      CHECK(outer.H < 0.00096 / 5);
      CHECK(top.H < 0.0020 / 5);
      CHECK(inner.K < 0.0042 / 5);
      CHECK(inner.H < 0.0052 / 5);
    }
  }
}

namespace {

struct FieldError {
  double rms_H, max_H, rms_K, max_K; // relative to the exact value at each vertex
};

template <class Exact>
FieldError field_error(const Mesh& m, const Curvature& c, Exact exact) {
  FieldError e{0, 0, 0, 0};
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    const test::ExactCurvature x = exact(Eigen::Vector3d(m.V.row(i).transpose()));
    const double dH = std::abs(c.H(i) - x.H) / x.H, dK = std::abs(c.K(i) - x.K) / x.K;
    e.rms_H += dH * dH;
    e.rms_K += dK * dK;
    e.max_H = std::max(e.max_H, dH);
    e.max_K = std::max(e.max_K, dK);
  }
  e.rms_H = std::sqrt(e.rms_H / static_cast<double>(m.V.rows()));
  e.rms_K = std::sqrt(e.rms_K / static_cast<double>(m.V.rows()));
  return e;
}

const CurvatureEstimator estimators[] = {CurvatureEstimator::Jet, CurvatureEstimator::Meyer};

} // namespace

TEST_CASE("sphere: H = 1/r, K = 1/r², k1 = k2, outward normals, error falls with refinement", "[curvature]") {
  const double r = 2.5;
  for (const CurvatureEstimator e : estimators) {
    double previous = 1e9;
    for (int s = 3; s <= 5; ++s) {
      const Mesh m = icosphere(r, s);
      CurvatureOptions o;
      o.estimator = e;
      const Curvature c = compute_curvature(m, o);
      const FieldError err = field_error(m, c, [&](const Eigen::Vector3d&) { return test::ExactCurvature{1 / r, 1 / (r * r)}; });
      INFO(to_string(e) << " level " << s << ": rms H " << err.rms_H << ", max H " << err.max_H << ", rms K " << err.rms_K);
      CHECK(err.max_H < 0.05);
      CHECK(err.rms_H < previous);
      previous = err.rms_H;
      for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
        REQUIRE(c.k1(i) >= c.k2(i));
        REQUIRE(c.normal.row(i).dot(m.V.row(i)) > 0);
      }
      if (s == 5) {
        CHECK(err.rms_H < (e == CurvatureEstimator::Jet ? 3e-5 : 2e-3));
        CHECK(err.rms_K < (e == CurvatureEstimator::Jet ? 6e-5 : 2e-3));
      }
    }
  }
}

TEST_CASE("ellipsoid: H and K against the closed form at every vertex, error falls with refinement", "[curvature]") {
  const double a = 2, b = 1.5, cc = 1;
  for (const CurvatureEstimator e : estimators) {
    std::vector<double> rms;
    for (int s = 3; s <= 5; ++s) {
      const Mesh m = ellipsoid(a, b, cc, s);
      CurvatureOptions o;
      o.estimator = e;
      const Curvature c = compute_curvature(m, o);
      const FieldError err =
          field_error(m, c, [&](const Eigen::Vector3d& p) { return test::ellipsoid_curvature(a, b, cc, p); });
      std::printf("ellipsoid %s level %d: rms H %.3g max H %.3g rms K %.3g max K %.3g\n", to_string(e).c_str(), s,
                  err.rms_H, err.max_H, err.rms_K, err.max_K);
      rms.push_back(err.rms_H + err.rms_K);
    }
    CHECK(rms[1] < rms[0]);
    CHECK(rms[2] < rms[1]);
    if (e == CurvatureEstimator::Jet) CHECK(rms[2] < 1e-3);
  }
}

TEST_CASE("Gauss-Bonnet: the angle deficit sums to 2 pi chi exactly", "[curvature]") {
  const Mesh meshes[] = {icosphere(1, 3), torus(3, 1, 60, 20), box(1, 2, 3, 4), test::with_noise(icosphere(1, 3), 0.02)};
  const double chi[] = {2, 0, 2, 2};
  for (int k = 0; k < 4; ++k) {
    CurvatureOptions o;
    o.estimator = CurvatureEstimator::Meyer;
    const CurvatureSummary s = summarise(compute_curvature(meshes[k], o));
    CHECK_THAT(s.total_K, WithinAbs(2 * std::numbers::pi * chi[k], 1e-9));
  }
  // The jet estimator is not exact but close on smooth surfaces (the polyhedral area is 0.17% short).
  const CurvatureSummary s = summarise(compute_curvature(icosphere(1, 4)));
  CHECK_THAT(s.total_K, WithinRel(4 * std::numbers::pi, 3e-3));
  CHECK_THAT(s.total_H, WithinRel(4 * std::numbers::pi, 3e-3));
}

TEST_CASE("principal directions of a torus: d1 runs around the tube, d2 around the axis", "[curvature]") {
  const Mesh m = torus(3, 1, 120, 40);
  for (const CurvatureEstimator e : estimators) {
    CurvatureOptions o;
    o.estimator = e;
    const Curvature c = compute_curvature(m, o);
    double worst = 0;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
      const Eigen::Vector3d p = m.V.row(i).transpose();
      if (std::abs(std::hypot(p.x(), p.y()) - 3) < 0.5) continue; // near the top ring k1, k2 differ least
      const Eigen::Vector3d around = Eigen::Vector3d(-p.y(), p.x(), 0).normalized();
      worst = std::max(worst, std::abs(Eigen::Vector3d(c.d2.row(i).transpose()).dot(around)));
      (void)worst;
    }
    double min_dot = 1;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
      const Eigen::Vector3d p = m.V.row(i).transpose();
      const Eigen::Vector3d around = Eigen::Vector3d(-p.y(), p.x(), 0).normalized();
      min_dot = std::min(min_dot, std::abs(Eigen::Vector3d(c.d2.row(i).transpose()).dot(around)));
    }
    INFO(to_string(e));
    CHECK(min_dot > 0.99);
  }
}

TEST_CASE("noise: the jet estimator's error grows less than the discrete operators'", "[curvature]") {
  const Mesh clean = icosphere(1, 4);
  const double h = test::mean_edge(clean);
  double growth[2];
  for (int k = 0; k < 2; ++k) {
    CurvatureOptions o;
    o.estimator = estimators[k];
    auto err = [&](const Mesh& m) {
      const Curvature c = compute_curvature(m, o);
      // The noisy vertices are off the sphere; compare with the curvature of the ideal sphere.
      return field_error(m, c, [](const Eigen::Vector3d&) { return test::ExactCurvature{1, 1}; }).rms_H;
    };
    const double e0 = err(clean), e1 = err(test::with_noise(clean, 0.01 * h)), e10 = err(test::with_noise(clean, 0.1 * h));
    std::printf("noise %s: rms H %.3g (clean), %.3g (1%%), %.3g (10%%)\n", to_string(estimators[k]).c_str(), e0, e1, e10);
    growth[k] = e10 - e0;
    CHECK(e10 > e1);
  }
  CHECK(growth[0] < growth[1]);
}

TEST_CASE("curvature options and errors", "[curvature]") {
  const Mesh m = icosphere(1, 3);
  CurvatureOptions o;
  SECTION("degree 2 and 3, rings and radius all give the sphere's curvature") {
    // Degrees 2 and 3 cannot represent the sphere's quartic term, so they are biased by ~(extent)²/4 of
    // the neighbourhood: use them with small neighbourhoods (one or two rings).
    const Mesh fine = icosphere(1, 4);
    for (int degree : {2, 3, 4})
      for (double radius : {0.0, 0.2}) {
        o.jet_degree = degree;
        o.jet_rings = degree == 4 ? 3 : 2;
        o.jet_radius = radius;
        const CurvatureSummary s = summarise(compute_curvature(fine, o));
        INFO("degree " << degree << " radius " << radius);
        CHECK_THAT(s.H.mean, WithinRel(1.0, degree == 4 ? 0.002 : 0.02));
        CHECK_THAT(s.K.p50, WithinRel(1.0, degree == 4 ? 0.004 : 0.04));
      }
  }
  SECTION("bad options") {
    o.jet_degree = 5;
    CHECK_THROWS_AS(compute_curvature(m, o), InvalidInputError);
    o = {};
    o.jet_rings = 0;
    CHECK_THROWS_AS(compute_curvature(m, o), InvalidInputError);
    CHECK_THROWS_AS(curvature_estimator_from_string("rusinkiewicz"), InvalidInputError);
    CHECK(curvature_estimator_from_string(to_string(CurvatureEstimator::Meyer)) == CurvatureEstimator::Meyer);
  }
  SECTION("bad meshes") {
    CHECK_THROWS_AS(compute_curvature(Mesh{}), InvalidInputError);
    Mesh bad = m;
    bad.F(3, 1) = 100000;
    CHECK_THROWS_AS(compute_curvature(bad), InvalidInputError);
    bad = m;
    bad.V(2, 0) = std::nan("");
    CHECK_THROWS_AS(compute_curvature(bad), InvalidInputError);
    // An open mesh: jet works, Meyer refuses.
    Mesh open = m;
    open.F.conservativeResize(open.F.rows() - 1, 3);
    CHECK_NOTHROW(compute_curvature(open));
    o.estimator = CurvatureEstimator::Meyer;
    CHECK_THROWS_AS(compute_curvature(open, o), TopologyError);
  }
  SECTION("flat: a subdivided box has zero curvature on its faces") {
    const Mesh b = box(2, 2, 2, 8);
    const Curvature c = compute_curvature(b);
    for (Eigen::Index i = 0; i < b.V.rows(); ++i) {
      const Eigen::Vector3d p = b.V.row(i).transpose().cwiseAbs();
      if (p.maxCoeff() == 1 && (p.array() < 0.5).count() == 2) {
        REQUIRE_THAT(c.H(i), WithinAbs(0, 1e-9));
        REQUIRE_THAT(c.K(i), WithinAbs(0, 1e-9));
      }
    }
  }
}

TEST_CASE("weighted percentiles and summaries", "[curvature]") {
  Eigen::VectorXd x(4), w(4);
  x << 3, 1, 2, 4;
  w << 1, 1, 1, 1;
  CHECK(weighted_percentile(x, w, 0.5) == 2);
  CHECK(weighted_percentile(x, w, 0) == 1);
  CHECK(weighted_percentile(x, w, 1) == 4);
  w << 10, 1, 1, 1;
  CHECK(weighted_percentile(x, w, 0.5) == 3);
  CHECK_THROWS_AS(weighted_percentile(x, w, 1.5), InvalidInputError);
  const Mesh m = icosphere(2, 3);
  const Eigen::VectorXd A = mixed_voronoi_areas(m);
  double area = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    area += 0.5 * (m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0))).cross(m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0))).norm();
  CHECK_THAT(A.sum(), WithinRel(area, 1e-12));
}

TEST_CASE("summaries: the percentiles are weighted_percentile's, from one sort per quantity", "[curvature]") {
  // A rounded box: many tied curvatures (flat faces) and a spread over the edges and corners.
  const Mesh m = test::projected_rounded_box(2.4, 2.2, 2, 0.3, 24);
  const Curvature c = compute_curvature(m);
  const CurvatureSummary s = summarise(c);
  const std::vector<std::pair<const CurvatureStats*, const Eigen::VectorXd*>> quantities = {
      {&s.H, &c.H}, {&s.K, &c.K}, {&s.k1, &c.k1}, {&s.k2, &c.k2}};
  for (const auto& [stats, x] : quantities) {
    CHECK(stats->p05 == weighted_percentile(*x, c.vertex_area, 0.05));
    CHECK(stats->p50 == weighted_percentile(*x, c.vertex_area, 0.5));
    CHECK(stats->p95 == weighted_percentile(*x, c.vertex_area, 0.95));
    CHECK(stats->p05 <= stats->p50);
    CHECK(stats->p50 <= stats->p95);
  }
}
