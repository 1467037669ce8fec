#pragma once
// Analytic references for the roundness tests: exact curvature of tori and ellipsoids, rounded boxes
// meshed finely enough to resolve their edges, vertex noise.

#include <grainshape/core/mesh.h>
#include <grainshape/core/primitives.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

namespace grainshape::test {

struct ExactCurvature {
  double H, K;
};

/// Torus around z (major R, tube r) at point p: k_tube = 1/r, k_ring = cos v / (R + r cos v).
inline ExactCurvature torus_curvature(double R, double r, const Eigen::Vector3d& p) {
  const double rho = std::hypot(p.x(), p.y());
  const double cv = (rho - R) / r;
  const double k_ring = cv / (R + r * cv);
  return {0.5 * (1 / r + k_ring), k_ring / r};
}

/// Ellipsoid x²/a² + y²/b² + z²/c² = 1 at a point p on it (the standard formulas, docs/roundness.md).
inline ExactCurvature ellipsoid_curvature(double a, double b, double c, const Eigen::Vector3d& p) {
  const double x = p.x(), y = p.y(), z = p.z();
  const double a2 = a * a, b2 = b * b, c2 = c * c;
  const double q = x * x / (a2 * a2) + y * y / (b2 * b2) + z * z / (c2 * c2);
  const double K = 1 / (a2 * b2 * c2 * q * q);
  const double H = std::abs(x * x + y * y + z * z - a2 - b2 - c2) / (2 * a2 * b2 * c2 * std::pow(q, 1.5));
  return {H, K};
}

/// Rounded box lx × ly × lz with radius rho, meshed by projecting box(lx, ly, lz, n) onto it: each vertex
/// p of the outer box goes to q + rho (p − q)/|p − q| with q = p clamped to the inner box. Unlike
/// rounded_box() (one rectangle per flat face) every face is small, so curvature estimators see the
/// flat-to-curved transitions at the mesh spacing lx/n.
inline Mesh projected_rounded_box(double lx, double ly, double lz, double rho, int n) {
  Mesh m = box(lx, ly, lz, n);
  const Eigen::Vector3d inner(lx / 2 - rho, ly / 2 - rho, lz / 2 - rho);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    const Eigen::Vector3d p = m.V.row(i).transpose();
    const Eigen::Vector3d q = p.cwiseMax(-inner).cwiseMin(inner);
    m.V.row(i) = (q + rho * (p - q).normalized()).transpose();
  }
  return m;
}

/// Ideal area of the rounded box and the area of its curved parts (edges, corners).
struct RoundedBoxAreas {
  double total, edges, corners;
};
inline RoundedBoxAreas rounded_box_areas(double lx, double ly, double lz, double rho) {
  const double a = lx - 2 * rho, b = ly - 2 * rho, c = lz - 2 * rho;
  const double edges = 2 * M_PI * rho * (a + b + c), corners = 4 * M_PI * rho * rho;
  return {2 * (a * b + b * c + c * a) + edges + corners, edges, corners};
}

/// Mean edge length.
inline double mean_edge(const Mesh& m) {
  double s = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) s += (m.V.row(m.F(f, k)) - m.V.row(m.F(f, (k + 1) % 3))).norm();
  return s / (3.0 * static_cast<double>(m.F.rows()));
}

/// Every vertex moved by a uniformly random direction times `amplitude` (deterministic seed).
inline Mesh with_noise(const Mesh& m, double amplitude, unsigned seed = 7) {
  Mesh out = m;
  std::mt19937 gen(seed);
  std::normal_distribution<double> g(0, 1);
  for (Eigen::Index i = 0; i < out.V.rows(); ++i) {
    const Eigen::Vector3d d(g(gen), g(gen), g(gen));
    out.V.row(i) += amplitude * d.normalized().transpose();
  }
  return out;
}

/// A rotation from three angles (radians).
inline Eigen::Matrix3d rotation(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

} // namespace grainshape::test
