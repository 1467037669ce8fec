// Largest inscribed sphere. Convex particles: the Chebyshev centre of the hull's facet half-spaces, a
// 4-variable LP solved exactly (CGAL's QP solver over Gmpzf), so only the facet planes are rounded.
// Non-convex particles: the maximum over the interior of the unsigned distance to the surface,
// seeded on a voxel grid (inside test by ray crossings with signed winding) and refined by
// Nelder–Mead on the AABB-tree distance. CGAL is used for the LP and the AABB tree only.
#include "grainshape/form/inscribed_sphere.h"
#include "internal/shared_pieces.h"
#include "grainshape/support/disjoint_set.h"

#include "grainshape/core/checks.h"
#include "grainshape/core/convex_hull.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "internal/input_checks.h"
#include "internal/inscribed_delaunay.h"
#include "internal/nelder_mead.h"
#include "internal/ray_caster.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace grainshape {
namespace {

std::string format(double x) {
  std::ostringstream s;
  s.precision(9);
  s << x;
  return s.str();
}

double require_closed_outward(const Mesh& mesh, const char* what) {
  internal::require_points(mesh.V, 4, what);
  internal::require_faces(mesh, what);
  CheckOptions co;
  co.self_intersections = false;
  const MeshCheck mc = check_mesh(mesh, co);
  if (!mc.closed)
    throw TopologyError(std::string(what) + ": the mesh is not closed (" + std::to_string(mc.boundary_edges) +
                        " boundary and " + std::to_string(mc.non_manifold_edges) +
                        " non-manifold edges); an inscribed sphere needs a solid");
  if (!mc.oriented)
    throw TopologyError(std::string(what) + ": the mesh is not consistently oriented (" +
                        std::to_string(mc.inconsistent_edges) + " inconsistent edges)");
  if (!(mc.signed_volume > 0))
    throw TopologyError(std::string(what) + ": the mesh is oriented inward or encloses no volume (signed volume " +
                        format(mc.signed_volume) + ")");
  return mc.signed_volume;
}

// --- Chebyshev centre of the hull -------------------------------------------------------------------

struct Plane {
  Eigen::Vector3d n; // unit outward normal
  double d;          // n·x ≤ d inside
};

using internal::find_root;

// Hull facets, with the coplanar triangles of each flat face merged (union over shared edges when the
// unit normals agree and each triangle's far vertex lies on the other's plane, within 1e-12 of the
// hull's size): one constraint per face of the polytope rather than per triangle. Each plane is the
// face's area-weighted normal through the hull vertex farthest along it, found by hill climbing on the
// hull's vertex graph (exact for a convex polytope), so every constraint is a supporting plane: a
// sliver facet with a poorly rounded normal never cuts the hull, nor does merging drop a face.
std::vector<Plane> hull_planes(const Mesh& hull, const Eigen::Vector3d& g, double size) {
  const Eigen::Index m = hull.F.rows();
  const Eigen::Index nv = hull.V.rows();
  auto vtx = [&](int i) -> Eigen::Vector3d { return hull.V.row(i).transpose() - g; };
  std::vector<Eigen::Vector3d> normal(static_cast<size_t>(m)), unit(static_cast<size_t>(m));
  for (Eigen::Index f = 0; f < m; ++f) {
    const Eigen::Vector3d a = vtx(hull.F(f, 0)), b = vtx(hull.F(f, 1)), c = vtx(hull.F(f, 2));
    normal[static_cast<size_t>(f)] = (b - a).cross(c - a);
    unit[static_cast<size_t>(f)] = normal[static_cast<size_t>(f)].normalized();
  }
  std::vector<std::array<long long, 3>> half; // (min vertex, max vertex, face)
  half.reserve(static_cast<size_t>(m) * 3);
  std::vector<std::vector<int>> adjacent(static_cast<size_t>(nv));
  for (Eigen::Index f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = hull.F(f, k), b = hull.F(f, (k + 1) % 3);
      half.push_back({std::min(a, b), std::max(a, b), f});
      adjacent[static_cast<size_t>(a)].push_back(b);
    }
  std::sort(half.begin(), half.end());
  std::vector<int> parent(static_cast<size_t>(m));
  std::iota(parent.begin(), parent.end(), 0);
  const double tol = 1e-12 * size;
  auto on_plane = [&](Eigen::Index f, Eigen::Index other) {
    const Eigen::Vector3d& n = unit[static_cast<size_t>(f)];
    const Eigen::Vector3d a = vtx(hull.F(f, 0));
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(n.dot(vtx(hull.F(other, k)) - a)) <= tol)) return false;
    return true;
  };
  for (size_t i = 0; i + 1 < half.size(); ++i) {
    if (half[i][0] != half[i + 1][0] || half[i][1] != half[i + 1][1]) continue;
    const auto f1 = static_cast<Eigen::Index>(half[i][2]), f2 = static_cast<Eigen::Index>(half[i + 1][2]);
    if (unit[static_cast<size_t>(f1)].dot(unit[static_cast<size_t>(f2)]) > 1 - 1e-12 && on_plane(f1, f2) &&
        on_plane(f2, f1))
      parent[static_cast<size_t>(find_root(parent, static_cast<int>(f1)))] = find_root(parent, static_cast<int>(f2));
  }
  std::vector<int> group(static_cast<size_t>(m), -1);
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> start;
  for (Eigen::Index f = 0; f < m; ++f) {
    const int r = find_root(parent, static_cast<int>(f));
    if (group[static_cast<size_t>(r)] < 0) {
      group[static_cast<size_t>(r)] = static_cast<int>(sum.size());
      sum.emplace_back(Eigen::Vector3d::Zero());
      start.push_back(hull.F(f, 0));
    }
    sum[static_cast<size_t>(group[static_cast<size_t>(r)])] += normal[static_cast<size_t>(f)];
  }
  std::vector<Plane> planes;
  planes.reserve(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) {
    // A group of triangles whose corners are collinear in double (slivers of a rotated, finely
    // tessellated flat face) has a zero normal, which Eigen's normalized() returns unchanged: the plane
    // 0·x ≤ 0 would then force r ≤ 0. Such a group carries no direction; its neighbours bound the hull.
    if (!(sum[i].squaredNorm() > 0)) continue;
    const Eigen::Vector3d n = sum[i].normalized();
    if (!n.allFinite()) continue;
    int v = start[i];
    double best = n.dot(vtx(v));
    for (bool moved = true; moved;) {
      moved = false;
      for (int w : adjacent[static_cast<size_t>(v)]) {
        const double s = n.dot(vtx(w));
        if (s > best) {
          best = s;
          v = w;
          moved = true;
        }
      }
    }
    planes.push_back({n, best});
  }
  return planes;
}

Sphere chebyshev_centre(const ConvexHull& hull) {
  const char* what = "maximal_inscribed_sphere (chebyshev_lp)";
  const Eigen::Vector3d g = hull.mesh.V.colwise().mean().transpose();
  const double size = (hull.mesh.V.rowwise() - g.transpose()).rowwise().norm().maxCoeff();
  const std::vector<Plane> planes = hull_planes(hull.mesh, g, size);
  // max r  s.t.  n_i·x + r ≤ d_i, r ≥ 0; x free. Centred at g so the data are O(size). Solved by
  // constraint generation (Dantzig, Fulkerson & Johnson 1954; the cutting-plane form of the simplex
  // method): the exact LP over a subset of the planes — at first the plane farthest along each of 26
  // directions — then every plane the optimum violates is added, until none is. The violation test is
  // exact (double with an error bound, rational arithmetic inside it), so the optimum is the full LP's:
  // the same radius, and the same centre wherever the optimum is unique.
  const size_t np = planes.size();
  if (np < 4) throw SolverError(std::string(what) + ": the hull has fewer than 4 facet planes with a direction");
  std::vector<char> in(np, 0);
  std::vector<size_t> active;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const Eigen::Vector3d u(i, j, k);
        size_t best = 0;
        for (size_t p = 1; p < np; ++p)
          if (planes[p].n.dot(u) > planes[best].n.dot(u)) best = p;
        if (!in[best]) {
          in[best] = 1;
          active.push_back(best);
        }
      }
  using Q = CGAL::Quotient<CGAL::Gmpzf>;
  CGAL::Quadratic_program_solution<CGAL::Gmpzf> s;
  std::array<double, 4> x{};
  for (;;) {
    std::sort(active.begin(), active.end());
    CGAL::Quadratic_program<double> lp(CGAL::SMALLER, false, 0, false, 0);
    for (size_t row = 0; row < active.size(); ++row) {
      const Plane& p = planes[active[row]];
      for (int k = 0; k < 3; ++k) lp.set_a(k, static_cast<int>(row), p.n[k]);
      lp.set_a(3, static_cast<int>(row), 1.0);
      lp.set_b(static_cast<int>(row), p.d);
    }
    lp.set_l(3, true, 0);
    lp.set_c(3, -1);
    try {
      s = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
    } catch (const CGAL::Failure_exception& e) {
      throw SolverError(std::string(what) + ": CGAL failed: " + e.what());
    }
    if (!s.is_optimal()) {
      if (active.size() < np) { // a subset can leave the ball unbounded: take every plane
        active.clear();
        for (size_t p = 0; p < np; ++p) active.push_back(p);
        std::fill(in.begin(), in.end(), 1);
        continue;
      }
      throw SolverError(std::string(what) + ": the LP over " + std::to_string(np) + " facet planes has no optimum (" +
                        (s.is_infeasible() ? "infeasible" : "unbounded") + ")");
    }
    std::array<Q, 4> xq;
    auto it = s.variable_values_begin();
    for (int k = 0; k < 4; ++k, ++it) {
      xq[static_cast<size_t>(k)] = *it;
      x[static_cast<size_t>(k)] = CGAL::to_double(*it);
    }
    std::vector<std::pair<double, size_t>> violated;
    const double bound = 1e-12 * (size + std::abs(x[3]) + Eigen::Vector3d(x[0], x[1], x[2]).norm());
    for (size_t p = 0; p < np; ++p) {
      if (in[p]) continue;
      const Plane& q = planes[p];
      const double v = q.n.x() * x[0] + q.n.y() * x[1] + q.n.z() * x[2] + x[3] - q.d;
      if (v < -bound) continue;
      if (v <= bound) {
        const Q e = Q(q.n.x()) * xq[0] + Q(q.n.y()) * xq[1] + Q(q.n.z()) * xq[2] + xq[3] - Q(q.d);
        if (!(e > Q(0))) continue;
      }
      violated.emplace_back(v, p);
    }
    if (violated.empty()) break;
    std::sort(violated.begin(), violated.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    const size_t add = std::min(violated.size(), std::max<size_t>(32, active.size()));
    for (size_t k = 0; k < add; ++k) {
      in[violated[k].second] = 1;
      active.push_back(violated[k].second);
    }
  }
  if (!(x[3] > 0)) throw SolverError(std::string(what) + ": the hull has no interior");
  Sphere sphere;
  sphere.center = g + Eigen::Vector3d(x[0], x[1], x[2]);
  sphere.radius = x[3];
  return sphere;
}

// --- Distance field --------------------------------------------------------------------------------

using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using TriIt = std::vector<Triangle>::const_iterator;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, TriIt>>>;

Sphere distance_field_maximum(const Mesh& mesh, int voxels_along_longest) {
  const char* what = "maximal_inscribed_sphere (distance_field)";
  if (voxels_along_longest < 4 || voxels_along_longest > 1024)
    throw InvalidInputError(std::string(what) + ": voxels_along_longest must be in [4, 1024], got " +
                            std::to_string(voxels_along_longest));
  std::vector<Triangle> tris;
  tris.reserve(static_cast<size_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    std::array<K::Point_3, 3> p;
    for (int k = 0; k < 3; ++k) p[static_cast<size_t>(k)] = {mesh.V(mesh.F(f, k), 0), mesh.V(mesh.F(f, k), 1), mesh.V(mesh.F(f, k), 2)};
    if (!CGAL::collinear(p[0], p[1], p[2])) tris.emplace_back(p[0], p[1], p[2]);
  }
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  auto dist = [&](const Eigen::Vector3d& p) { return std::sqrt(tree.squared_distance(K::Point_3(p.x(), p.y(), p.z()))); };

  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff().transpose(), hi = mesh.V.colwise().maxCoeff().transpose();
  const double longest = (hi - lo).maxCoeff();

  struct Seed {
    double d;
    Eigen::Vector3d p;
  };
  std::vector<Seed> seeds;
  double h = 0;
  // A particle thinner than the grid spacing may leave no voxel centre inside: refine until one is.
  for (int n = voxels_along_longest; seeds.empty() && n <= 8 * voxels_along_longest; n *= 2) {
    h = longest / n;
    const internal::RayCaster rays(mesh, h);
    Eigen::Array3i dims;
    Eigen::Vector3d start;
    for (int k = 0; k < 3; ++k) {
      dims[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / h)));
      start[k] = 0.5 * (lo[k] + hi[k]) - 0.5 * dims[k] * h + 0.5 * h;
    }
    std::vector<double> zs(static_cast<size_t>(dims[2]));
    for (int k = 0; k < dims[2]; ++k) zs[static_cast<size_t>(k)] = start[2] + k * h;
    std::vector<int> w;
    for (int i = 0; i < dims[0]; ++i)
      for (int j = 0; j < dims[1]; ++j) {
        const double x = start[0] + i * h, y = start[1] + j * h;
        rays.winding_column(x, y, zs, w);
        for (int k = 0; k < dims[2]; ++k)
          if (w[static_cast<size_t>(k)] > 0) {
            const Eigen::Vector3d p(x, y, zs[static_cast<size_t>(k)]);
            seeds.push_back({dist(p), p});
          }
      }
  }
  if (seeds.empty())
    throw SolverError(std::string(what) + ": no grid point falls inside the particle (is it flat?)");

  // Refine from the best few seeds that are at least two voxels apart (a ridge such as a torus's core
  // circle produces many equal seeds; one per region is enough).
  std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.d > b.d; });
  std::vector<Seed> starts;
  for (const Seed& s : seeds) {
    if (starts.size() >= 4 || s.d < 0.5 * seeds.front().d) break;
    bool far = true;
    for (const Seed& t : starts) far = far && (s.p - t.p).norm() > 2 * h;
    if (far) starts.push_back(s);
  }

  const internal::RayCaster rays(mesh, longest / 64);
  auto f = [&](const Eigen::Vector3d& p) {
    const double d = dist(p);
    return rays.inside(p) ? d : -d;
  };
  Seed best = seeds.front();
  for (const Seed& s0 : starts) {
    const internal::LocalMaximum m =
        internal::maximise_nelder_mead(f, s0.p, s0.d, 0.5 * h, 1e-7 * h, 1e-13 * longest, 1e-10 * longest);
    if (m.value > best.d) best = {m.value, m.point};
  }
  Sphere sphere;
  sphere.center = best.p;
  sphere.radius = best.d;
  return sphere;
}

// Generalised winding number of p (Jacobson et al. 2013; solid angles by Van Oosterom & Strackee 1983).
double winding_number(const Mesh& mesh, const Eigen::Vector3d& p) {
  double sum = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose() - p;
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose() - p;
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    sum += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb);
  }
  return sum / (4.0 * std::acos(-1.0));
}

// True when the ball lies inside the solid: centre inside and every triangle at least r(1 − 1e-7) away.
bool lp_ball_is_inside(const Mesh& mesh, const Sphere& ball) {
  if (std::abs(winding_number(mesh, ball.center)) < 0.5) return false;
  std::vector<Triangle> tris;
  tris.reserve(static_cast<size_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    std::array<K::Point_3, 3> p;
    for (int k = 0; k < 3; ++k) p[static_cast<size_t>(k)] = {mesh.V(mesh.F(f, k), 0), mesh.V(mesh.F(f, k), 1), mesh.V(mesh.F(f, k), 2)};
    if (!CGAL::collinear(p[0], p[1], p[2])) tris.emplace_back(p[0], p[1], p[2]);
  }
  Tree tree(tris.begin(), tris.end());
  const double d = std::sqrt(tree.squared_distance(K::Point_3(ball.center.x(), ball.center.y(), ball.center.z())));
  return d >= ball.radius * (1 - 1e-7);
}

} // namespace

std::string to_string(InscribedMethod m) {
  switch (m) {
  case InscribedMethod::Auto: return "auto";
  case InscribedMethod::ChebyshevLp: return "chebyshev_lp";
  case InscribedMethod::DistanceField: return "distance_field";
  case InscribedMethod::DelaunayBound: return "delaunay_bound";
  }
  return "unknown";
}

InscribedSphere maximal_inscribed_sphere(const Mesh& mesh, const InscribedOptions& options) {
  return internal::maximal_inscribed_sphere(mesh, options, {});
}

InscribedSphere internal::maximal_inscribed_sphere(const Mesh& mesh, const InscribedOptions& options,
                                                   const SharedPieces& shared) {
  double volume = shared.checked_solid_volume;
  if (volume > 0) {
    internal::require_points(mesh.V, 4, "maximal_inscribed_sphere");
    internal::require_faces(mesh, "maximal_inscribed_sphere");
  } else {
    volume = require_closed_outward(mesh, "maximal_inscribed_sphere");
  }
  if (!(options.relative_gap >= 1e-12 && options.relative_gap <= 1))
    throw InvalidInputError("maximal_inscribed_sphere: relative_gap must be in [1e-12, 1], got " +
                            format(options.relative_gap));
  if (options.max_samples < 0)
    throw InvalidInputError("maximal_inscribed_sphere: max_samples must be ≥ 0, got " +
                            std::to_string(options.max_samples));
  InscribedSphere result;
  result.method = options.method;
  std::optional<ConvexHull> hull;
  auto delaunay = [&] {
    const long long n = mesh.V.rows();
    const long long cap = options.max_samples > 0 ? std::max(options.max_samples, n + 1) : 4 * n + 4000;
    const internal::DelaunayBoundResult d = internal::delaunay_bound_maximum(mesh, options.relative_gap, cap);
    result.method = InscribedMethod::DelaunayBound;
    result.sphere = d.sphere;
    result.upper_bound = d.upper_bound;
  };
  try {
    if (options.method == InscribedMethod::Auto) {
      // The hull's Chebyshev ball is the answer exactly when it lies inside the particle: its centre
      // inside (winding number) and no part of the surface closer than its radius. A convexity
      // threshold would not do: a thin crack barely changes the volume but can halve the inscribed
      // sphere, and float32 files of convex solids miss any tight threshold. But below a convexity
      // (volume / hull volume) of 0.98 the LP is not tried: its ball then rarely fits, and the Delaunay
      // bound's answer is within its certified gap anyway.
      hull = shared.hull ? *shared.hull : convex_hull(mesh.V);
      std::optional<Sphere> lp;
      if (volume >= 0.98 * hull->volume) lp = chebyshev_centre(*hull);
      if (lp && lp_ball_is_inside(mesh, *lp)) {
        result.method = InscribedMethod::ChebyshevLp;
        result.sphere = *lp;
        result.upper_bound = lp->radius;
      } else {
        delaunay();
      }
    } else if (result.method == InscribedMethod::ChebyshevLp) {
      if (!hull) hull = shared.hull ? *shared.hull : convex_hull(mesh.V);
      result.sphere = chebyshev_centre(*hull);
      result.upper_bound = result.sphere.radius;
    } else if (result.method == InscribedMethod::DelaunayBound) {
      delaunay();
    } else {
      result.sphere = distance_field_maximum(mesh, options.voxels_along_longest);
      result.upper_bound = std::numeric_limits<double>::quiet_NaN();
    }
  } catch (const CGAL::Failure_exception& e) {
    throw SolverError(std::string("maximal_inscribed_sphere: CGAL failed: ") + e.what());
  }
  if (!std::isfinite(result.sphere.radius) || !result.sphere.center.allFinite())
    throw SolverError("maximal_inscribed_sphere: non-finite result");
  return result;
}

} // namespace grainshape
