// Signed distance to a closed surface: CGAL's AABB tree for the exact distance, the generalised winding
// number for the sign (signed_distance_grid.h). The only CGAL here is the tree.
#include "grainshape/core/signed_distance_grid.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "internal/topology.h"
#include "internal/validate.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <string>

namespace grainshape {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, TriangleIterator>>>;

Point to_point(const Eigen::Vector3d& p) { return {p(0), p(1), p(2)}; }

} // namespace

struct MeshSignedDistance::Impl {
  Vertices V;
  Triangles F;
  std::vector<Triangle> triangles;
  Tree tree;
};

MeshSignedDistance::MeshSignedDistance(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  internal::validate_mesh(mesh, "signed distance");
  if (!internal::is_closed(mesh.F))
    throw TopologyError("signed distance: the surface is not closed (an edge is not in exactly two faces)");
  if (!(signed_volume(mesh) > 0))
    throw TopologyError("signed distance: the surface encloses a non-positive volume (inward-oriented?)");
  impl_->V = mesh.V;
  impl_->F = mesh.F;
  impl_->triangles.reserve(static_cast<std::size_t>(mesh.num_faces()));
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f)
    impl_->triangles.emplace_back(to_point(mesh.V.row(mesh.F(f, 0)).transpose()),
                                  to_point(mesh.V.row(mesh.F(f, 1)).transpose()),
                                  to_point(mesh.V.row(mesh.F(f, 2)).transpose()));
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

MeshSignedDistance::~MeshSignedDistance() = default;
MeshSignedDistance::MeshSignedDistance(MeshSignedDistance&&) noexcept = default;
MeshSignedDistance& MeshSignedDistance::operator=(MeshSignedDistance&&) noexcept = default;

double MeshSignedDistance::unsigned_distance(const Eigen::Vector3d& p) const {
  return std::sqrt(CGAL::to_double(impl_->tree.squared_distance(to_point(p))));
}

Eigen::Vector3d MeshSignedDistance::closest_point(const Eigen::Vector3d& p) const {
  const Point c = impl_->tree.closest_point(to_point(p));
  return {c.x(), c.y(), c.z()};
}

double MeshSignedDistance::winding_number(const Eigen::Vector3d& p) const {
  // Solid angle of each triangle seen from p (Van Oosterom & Strackee 1983):
  // tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (b·c)|a| + (c·a)|b|), a, b, c the corners relative to p.
  double sum = 0;
  const auto& V = impl_->V;
  const auto& F = impl_->F;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)).transpose() - p;
    const Eigen::Vector3d b = V.row(F(f, 1)).transpose() - p;
    const Eigen::Vector3d c = V.row(F(f, 2)).transpose() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2 * std::atan2(num, den);
  }
  return sum / (4 * std::numbers::pi);
}

double MeshSignedDistance::signed_distance(const Eigen::Vector3d& p) const {
  const double d = unsigned_distance(p);
  return winding_number(p) > 0.5 ? -d : d;
}

SignedDistanceGrid signed_distance_grid(const Mesh& mesh, const SignedDistanceGridOptions& options) {
  const MeshSignedDistance sd(mesh); // validates the mesh first
  if (!(options.padding >= 1))
    throw InvalidInputError("signed_distance_grid: padding must be at least 1 cell, got " +
                            std::to_string(options.padding));
  double h = options.spacing;
  if (!std::isfinite(h)) throw InvalidInputError("signed_distance_grid: the spacing is not finite");
  if (h <= 0) {
    if (!(std::isfinite(options.cells_per_d_eq) && options.cells_per_d_eq > 0))
      throw InvalidInputError("signed_distance_grid: cells_per_d_eq must be finite and > 0, got " +
                              std::to_string(options.cells_per_d_eq));
    const double d_eq = std::cbrt(6 * signed_volume(mesh) / std::numbers::pi);
    h = d_eq / options.cells_per_d_eq;
  }
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = mesh.V.colwise().maxCoeff().transpose();
  SignedDistanceGrid g;
  g.spacing = h;
  double points = 1;
  for (int a = 0; a < 3; ++a) {
    const double cells = std::ceil((hi(a) - lo(a)) / h) + 2.0 * options.padding;
    points *= cells + 1;
    if (!(points <= static_cast<double>(options.max_points)))
      throw InvalidInputError("signed_distance_grid: spacing " + std::to_string(h) +
                              " needs more than max_points = " + std::to_string(options.max_points) + " grid points");
    g.size[a] = static_cast<int>(cells) + 1;
    g.origin(a) = 0.5 * (lo(a) + hi(a)) - 0.5 * cells * h;
  }
  const int nx = g.size[0], ny = g.size[1], nz = g.size[2];
  g.values.resize(static_cast<std::size_t>(nx) * ny * nz);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) g.values[g.index(i, j, k)] = sd.unsigned_distance(g.point(i, j, k));

  // Signs: a point farther than h from the surface shares its sign with its six neighbours (the ball of
  // radius |φ| around it holds no surface), so signs spread from such points; a point reached by no such
  // spread gets its own winding number. The result does not depend on the visiting order.
  std::vector<signed char> sign(g.values.size(), 0);
  std::deque<std::array<int, 3>> queue;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        if (sign[g.index(i, j, k)] != 0) continue;
        const double d = g.values[g.index(i, j, k)];
        sign[g.index(i, j, k)] = (d == 0 || sd.winding_number(g.point(i, j, k)) <= 0.5) ? 1 : -1;
        ++g.winding_queries;
        queue.push_back({i, j, k});
        while (!queue.empty()) {
          const auto q = queue.front();
          queue.pop_front();
          const std::size_t qi = g.index(q[0], q[1], q[2]);
          if (!(g.values[qi] > h)) continue;
          for (int a = 0; a < 3; ++a)
            for (int step : {-1, 1}) {
              auto r = q;
              r[a] += step;
              if (r[a] < 0 || r[a] >= g.size[a]) continue;
              const std::size_t ri = g.index(r[0], r[1], r[2]);
              if (sign[ri] != 0) continue;
              sign[ri] = sign[qi];
              queue.push_back(r);
            }
        }
      }
  for (std::size_t n = 0; n < g.values.size(); ++n) g.values[n] *= sign[n];
  return g;
}

double interpolate(const SignedDistanceGrid& g, const Eigen::Vector3d& p) {
  int c[3];
  double t[3];
  for (int a = 0; a < 3; ++a) {
    const double x = std::clamp((p(a) - g.origin(a)) / g.spacing, 0.0, g.size[a] - 1.0);
    c[a] = std::min(static_cast<int>(std::floor(x)), g.size[a] - 2);
    t[a] = x - c[a];
  }
  double v = 0;
  for (int di = 0; di < 2; ++di)
    for (int dj = 0; dj < 2; ++dj)
      for (int dk = 0; dk < 2; ++dk)
        v += (di ? t[0] : 1 - t[0]) * (dj ? t[1] : 1 - t[1]) * (dk ? t[2] : 1 - t[2]) *
             g.value(c[0] + di, c[1] + dj, c[2] + dk);
  return v;
}

} // namespace grainshape
