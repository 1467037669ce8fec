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

void require_closed_outward(const Mesh& mesh, const char* what) {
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
  // max r  s.t.  n_i·x + r ≤ d_i, r ≥ 0; x free. Centred at g so the data are O(size).
  CGAL::Quadratic_program<double> lp(CGAL::SMALLER, false, 0, false, 0);
  for (size_t i = 0; i < planes.size(); ++i) {
    const int row = static_cast<int>(i);
    for (int k = 0; k < 3; ++k) lp.set_a(k, row, planes[i].n[k]);
    lp.set_a(3, row, 1.0);
    lp.set_b(row, planes[i].d);
  }
  lp.set_l(3, true, 0);
  lp.set_c(3, -1);
  CGAL::Quadratic_program_solution<CGAL::Gmpzf> s;
  try {
    s = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  } catch (const CGAL::Failure_exception& e) {
    throw SolverError(std::string(what) + ": CGAL failed: " + e.what());
  }
  if (!s.is_optimal())
    throw SolverError(std::string(what) + ": the LP over " + std::to_string(planes.size()) +
                      " facet planes has no optimum (" + (s.is_infeasible() ? "infeasible" : "unbounded") + ")");
  std::array<double, 4> x{};
  auto it = s.variable_values_begin();
  for (int k = 0; k < 4; ++k, ++it) x[static_cast<size_t>(k)] = CGAL::to_double(*it);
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

// Inside test by vertical rays: the triangles are bucketed by their xy bounding boxes, and the signed
// crossings (sign of the normal's z) above a point sum to its winding number, which stays correct for
// self-overlapping surfaces. A ray that grazes an edge or vertex is moved sideways by a tiny amount.
class RayCaster {
public:
  RayCaster(const Mesh& mesh, double h) : mesh_(mesh) {
    lo_ = mesh.V.colwise().minCoeff().head<2>().transpose();
    const Eigen::Vector2d hi = mesh.V.colwise().maxCoeff().head<2>().transpose();
    nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo_.x()) / h)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo_.y()) / h)));
    cell_ = h;
    perturb_ = 1e-7 * h;
    bucket_.resize(static_cast<size_t>(nx_) * static_cast<size_t>(ny_));
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (int k = 0; k < 3; ++k) {
        x0 = std::min(x0, mesh.V(mesh.F(f, k), 0));
        x1 = std::max(x1, mesh.V(mesh.F(f, k), 0));
        y0 = std::min(y0, mesh.V(mesh.F(f, k), 1));
        y1 = std::max(y1, mesh.V(mesh.F(f, k), 1));
      }
      // One cell of margin covers the perturbed rays.
      for (int i = cx(x0) - 1; i <= cx(x1) + 1; ++i)
        for (int j = cy(y0) - 1; j <= cy(y1) + 1; ++j)
          if (i >= 0 && i < nx_ && j >= 0 && j < ny_) bucket_[idx(i, j)].push_back(static_cast<int>(f));
    }
  }

  // Crossings (z, sign) of the vertical line through (x, y), sorted by z; false when it grazes an edge.
  bool crossings(double x, double y, std::vector<std::pair<double, int>>& out) const {
    out.clear();
    const int i = cx(x), j = cy(y);
    if (i < 0 || i >= nx_ || j < 0 || j >= ny_) return true;
    for (int f : bucket_[idx(i, j)]) {
      const Eigen::RowVector3d a = mesh_.V.row(mesh_.F(f, 0)), b = mesh_.V.row(mesh_.F(f, 1)),
                               c = mesh_.V.row(mesh_.F(f, 2));
      const double area = orient(a, b, c.x(), c.y());
      if (area == 0) continue; // vertical or degenerate: no crossing
      const double w0 = orient(b, c, x, y), w1 = orient(c, a, x, y), w2 = orient(a, b, x, y);
      const double eps = 1e-12 * std::abs(area);
      if (std::abs(w0) <= eps || std::abs(w1) <= eps || std::abs(w2) <= eps) {
        if ((w0 >= -eps) == (area > 0) && (w1 >= -eps) == (area > 0) && (w2 >= -eps) == (area > 0)) return false;
        continue;
      }
      if ((w0 > 0) != (area > 0) || (w1 > 0) != (area > 0) || (w2 > 0) != (area > 0)) continue;
      const double z = (w0 * a.z() + w1 * b.z() + w2 * c.z()) / area;
      out.emplace_back(z, area > 0 ? 1 : -1);
    }
    std::sort(out.begin(), out.end());
    return true;
  }

  // Winding numbers at the heights zs (ascending) on the vertical line through (x, y).
  void winding_column(double x, double y, const std::vector<double>& zs, std::vector<int>& w) const {
    std::vector<std::pair<double, int>> hits;
    for (int attempt = 0; attempt < 8; ++attempt) {
      const double dx = perturb_ * attempt * 0.6180339887, dy = perturb_ * attempt * 0.4142135624;
      if (crossings(x + dx, y + dy, hits)) break;
    }
    w.assign(zs.size(), 0);
    int above = 0;
    for (const auto& hit : hits) above += hit.second;
    size_t h = 0;
    for (size_t k = 0; k < zs.size(); ++k) {
      while (h < hits.size() && hits[h].first <= zs[k]) above -= hits[h++].second;
      w[k] = above;
    }
  }

  bool inside(const Eigen::Vector3d& p) const {
    std::vector<int> w;
    winding_column(p.x(), p.y(), {p.z()}, w);
    return w[0] > 0;
  }

private:
  static double orient(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b, double x, double y) {
    return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
  }
  [[nodiscard]] int cx(double x) const { return static_cast<int>(std::floor((x - lo_.x()) / cell_)); }
  [[nodiscard]] int cy(double y) const { return static_cast<int>(std::floor((y - lo_.y()) / cell_)); }
  [[nodiscard]] size_t idx(int i, int j) const {
    return static_cast<size_t>(i) * static_cast<size_t>(ny_) + static_cast<size_t>(j);
  }

  const Mesh& mesh_;
  Eigen::Vector2d lo_;
  int nx_ = 1, ny_ = 1;
  double cell_ = 1, perturb_ = 0;
  std::vector<std::vector<int>> bucket_;
};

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
    const RayCaster rays(mesh, h);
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

  const RayCaster rays(mesh, longest / 64);
  auto f = [&](const Eigen::Vector3d& p) {
    const double d = dist(p);
    return rays.inside(p) ? d : -d;
  };
  Seed best = seeds.front();
  for (const Seed& s0 : starts) {
    Seed cur = s0;
    for (double step = 0.5 * h; step > 1e-7 * h; step *= 0.125) {
      // Nelder–Mead (standard coefficients) maximising the signed distance, restarted with a smaller
      // simplex: the distance is only piecewise smooth, and restarts escape its kinks.
      std::array<Eigen::Vector3d, 4> x;
      std::array<double, 4> fx;
      x[0] = cur.p;
      for (int k = 0; k < 3; ++k) x[static_cast<size_t>(k + 1)] = cur.p + step * Eigen::Vector3d::Unit(k);
      for (size_t k = 0; k < 4; ++k) fx[k] = f(x[k]);
      for (int iter = 0; iter < 400; ++iter) {
        std::array<size_t, 4> o{0, 1, 2, 3};
        std::sort(o.begin(), o.end(), [&](size_t a, size_t b) { return fx[a] > fx[b]; });
        if (fx[o[0]] - fx[o[3]] <= 1e-13 * longest && (x[o[0]] - x[o[3]]).norm() <= 1e-10 * longest) break;
        const Eigen::Vector3d centroid = (x[o[0]] + x[o[1]] + x[o[2]]) / 3;
        const Eigen::Vector3d xr = centroid + (centroid - x[o[3]]);
        const double fr = f(xr);
        if (fr > fx[o[0]]) {
          const Eigen::Vector3d xe = centroid + 2 * (centroid - x[o[3]]);
          const double fe = f(xe);
          if (fe > fr) {
            x[o[3]] = xe;
            fx[o[3]] = fe;
          } else {
            x[o[3]] = xr;
            fx[o[3]] = fr;
          }
        } else if (fr > fx[o[2]]) {
          x[o[3]] = xr;
          fx[o[3]] = fr;
        } else {
          const Eigen::Vector3d xc = centroid + 0.5 * (x[o[3]] - centroid);
          const double fc = f(xc);
          if (fc > fx[o[3]]) {
            x[o[3]] = xc;
            fx[o[3]] = fc;
          } else {
            for (size_t k = 1; k < 4; ++k) {
              x[o[k]] = x[o[0]] + 0.5 * (x[o[k]] - x[o[0]]);
              fx[o[k]] = f(x[o[k]]);
            }
          }
        }
      }
      const size_t ib = static_cast<size_t>(std::max_element(fx.begin(), fx.end()) - fx.begin());
      if (fx[ib] > cur.d) cur = {fx[ib], x[ib]};
    }
    if (cur.d > best.d) best = cur;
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
  }
  return "unknown";
}

InscribedSphere maximal_inscribed_sphere(const Mesh& mesh, const InscribedOptions& options) {
  return internal::maximal_inscribed_sphere(mesh, options, {});
}

InscribedSphere internal::maximal_inscribed_sphere(const Mesh& mesh, const InscribedOptions& options,
                                                   const SharedPieces& shared) {
  require_closed_outward(mesh, "maximal_inscribed_sphere");
  InscribedSphere result;
  result.method = options.method;
  std::optional<ConvexHull> hull;
  try {
    if (options.method == InscribedMethod::Auto) {
      // The hull's Chebyshev ball is the answer exactly when it lies inside the particle: its centre
      // inside (winding number) and no part of the surface closer than its radius. A convexity
      // threshold would not do: a thin crack barely changes the volume but can halve the inscribed
      // sphere, and float32 files of convex solids miss any tight threshold.
      hull = shared.hull ? *shared.hull : convex_hull(mesh.V);
      const Sphere lp = chebyshev_centre(*hull);
      if (lp_ball_is_inside(mesh, lp)) {
        result.method = InscribedMethod::ChebyshevLp;
        result.sphere = lp;
      } else {
        result.method = InscribedMethod::DistanceField;
        result.sphere = distance_field_maximum(mesh, options.voxels_along_longest);
      }
    } else if (result.method == InscribedMethod::ChebyshevLp) {
      if (!hull) hull = shared.hull ? *shared.hull : convex_hull(mesh.V);
      result.sphere = chebyshev_centre(*hull);
    } else {
      result.sphere = distance_field_maximum(mesh, options.voxels_along_longest);
    }
  } catch (const CGAL::Failure_exception& e) {
    throw SolverError(std::string("maximal_inscribed_sphere: CGAL failed: ") + e.what());
  }
  if (!std::isfinite(result.sphere.radius) || !result.sphere.center.allFinite())
    throw SolverError("maximal_inscribed_sphere: non-finite result");
  return result;
}

} // namespace grainshape
