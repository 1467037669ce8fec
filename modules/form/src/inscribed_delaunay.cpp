// Largest inscribed sphere with a certified upper bound, by refining a Delaunay triangulation of surface
// samples towards the medial axis.
//
// Let S be points on the surface, g(x) = min_{s∈S} |x − s| and f(x) the distance from an interior point
// x to the surface; f ≤ g because every sample is a surface point. Inside the solid, g has local maxima
// only at Voronoi vertices of S (inside a Voronoi cell g is the distance to one site and grows away from
// it; on a Voronoi face or edge it is convex along the face's lines), so
//   R* = max f ≤ max( max{ g(v) : v a Voronoi vertex inside the solid }, max{ g(y) : y on the surface } ).
// The Voronoi vertices are the circumcentres of the Delaunay tetrahedra, g(v) their circumradii; on the
// surface g is at most the covering radius ε of the samples, which is bounded per triangle (the farthest
// point of a triangle from its corners is its circumcentre when acute, else its longest edge's midpoint).
// So U = max(ε, largest interior circumradius) bounds R*, and any interior point x gives the lower bound
// L = f(x) with the sphere (x, f(x)) inside. Interior circumcentres with radius above L(1 + gap) are
// refined by inserting the surface point nearest to them, which lies inside their circumsphere (at
// distance f(v) < g(v)) and so destroys the tetrahedron — Delaunay refinement in the manner of Chew and
// Ruppert, aimed at the medial axis: the interior circumcentres are the interior poles that converge to
// the medial axis as the sampling densifies (Amenta, Choi & Kolluri 2001). Triangles whose covering
// radius exceeds L(1 + gap) are split at their edge midpoints. The best interior circumcentres seed a
// local ascent of L by sequential linear programming (below).
//
// Rounding: circumcentres of well-shaped tetrahedra are computed in double (relative error ~1e-13 of
// the edge); of slivers, in exact rational arithmetic. The inside test (ray crossings) can err only
// within ~1e-12 of the longest side of the surface, where g ≤ 1e-12·side + ε; U carries that slack.
//
// References: L.P. Chew (1993), "Guaranteed-quality mesh generation for curved surfaces", SoCG;
// J. Ruppert (1995), "A Delaunay refinement algorithm for quality 2-dimensional mesh generation",
// J. Algorithms 18(3); N. Amenta, S. Choi, R.K. Kolluri (2001), "The power crust", ACM SMA; CGAL's 3D
// Triangulations and AABB Tree manuals (Delaunay_triangulation_3 with exact predicates,
// AABB_tree::closest_point).
#include "internal/inscribed_delaunay.h"

#include "internal/nelder_mead.h" // LocalMaximum
#include "internal/ray_caster.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/support/closest_point_on_triangle.h"

#include <Eigen/Geometry>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace grainshape::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
// Distances in plain double (filtered exact predicates would fall back to exact arithmetic for every
// triangle that touches a query sphere); the triangulation's predicates stay exact.
using KD = CGAL::Simple_cartesian<double>;
using Triangle = KD::Triangle_3;
using TriIt = std::vector<Triangle>::const_iterator;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<KD, CGAL::AABB_triangle_primitive<KD, TriIt>>>;

struct CellInfo {
  bool evaluated = false;  ///< circumsphere computed
  bool classified = false; ///< inside test run
  bool interior = false;   ///< circumcentre inside the solid (when classified)
  double radius = 0;     ///< circumradius
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};
using Vb = CGAL::Triangulation_vertex_base_3<K>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<CellInfo, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;
using Cell = Delaunay::Cell_handle;
using Exact = CGAL::Simple_cartesian<CGAL::Gmpq>;

Eigen::Vector3d eig(const Point& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d eig(const KD::Point_3& p) { return {p.x(), p.y(), p.z()}; }
Point pt(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
KD::Point_3 pd(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// Circumcentre and circumradius (the largest distance from the computed centre to a corner).
void circumsphere(const Cell& c, Eigen::Vector3d& centre, double& radius) {
  std::array<Eigen::Vector3d, 4> p;
  for (int i = 0; i < 4; ++i) p[static_cast<size_t>(i)] = eig(c->vertex(i)->point());
  double e2 = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) e2 = std::max(e2, (p[static_cast<size_t>(i)] - p[static_cast<size_t>(j)]).squaredNorm());
  const Eigen::Vector3d a = p[1] - p[0], b = p[2] - p[0], d = p[3] - p[0];
  const double vol6 = a.dot(b.cross(d));
  // A regular tetrahedron has |vol6| = e³/√2. The double formula's error is about
  // 1e-16 · e⁴/|vol6|, below 1e-10 e when |vol6| > 1e-6 e³ (covered by the slack on the radius);
  // flatter slivers are solved exactly.
  if (std::abs(vol6) > 1e-6 * e2 * std::sqrt(e2)) {
    centre = p[0] + (a.squaredNorm() * b.cross(d) + b.squaredNorm() * d.cross(a) + d.squaredNorm() * a.cross(b)) / (2 * vol6);
  } else {
    auto ex = [&](int i) {
      const Point& q = c->vertex(i)->point();
      return Exact::Point_3(q.x(), q.y(), q.z());
    };
    const Exact::Point_3 cc = CGAL::circumcenter(ex(0), ex(1), ex(2), ex(3));
    centre = {CGAL::to_double(cc.x()), CGAL::to_double(cc.y()), CGAL::to_double(cc.z())};
  }
  radius = 0;
  for (const auto& q : p) radius = std::max(radius, (q - centre).norm());
  radius += 1e-9 * std::sqrt(e2);
}

// Farthest point of triangle (a, b, c) from its corners: circumradius if acute, else half the longest edge.
double covering_radius(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
  const double m = std::max({ab, bc, ca});
  if (2 * m >= ab + bc + ca) return 0.5 * std::sqrt(m); // right or obtuse: the longest edge's midpoint
  const double area2 = (b - a).cross(c - a).norm();    // twice the area
  return std::sqrt(ab * bc * ca) / (2 * area2);
}

// max t s.t. t ≤ b_j + u_j·δ (j < m), |δ_k| ≤ Δ: a dense tableau simplex with Bland's rule in double
// (V. Chvátal (1983), Linear Programming, ch. 2–3). Returns (δ, t − min_j b_j); a proposal only, the
// caller evaluates the true distance at the step.
std::array<double, 4> trust_region_lp(const std::vector<Eigen::Vector3d>& u, const std::vector<double>& b, double delta) {
  // Variables z = (δ + Δ, t − t0) ≥ 0 with t0 = min_j (b_j − |u_j|₁ Δ), so z = 0 is feasible.
  const int m = static_cast<int>(u.size());
  double t0 = 1e300;
  for (int j = 0; j < m; ++j) t0 = std::min(t0, b[static_cast<size_t>(j)] - u[static_cast<size_t>(j)].lpNorm<1>() * delta);
  const int rows = m + 3, n = 4, cols = n + rows + 1; // variables, slacks, rhs
  std::vector<double> T(static_cast<size_t>((rows + 1) * cols), 0.0);
  auto at = [&](int r, int c) -> double& { return T[static_cast<size_t>(r * cols + c)]; };
  std::vector<int> basis(static_cast<size_t>(rows));
  for (int j = 0; j < m; ++j) { // t' − u·δ' ≤ b − t0 − u·Δ1
    const Eigen::Vector3d& uj = u[static_cast<size_t>(j)];
    for (int k = 0; k < 3; ++k) at(j, k) = -uj[k];
    at(j, 3) = 1;
    at(j, n + j) = 1;
    at(j, cols - 1) = std::max(0.0, b[static_cast<size_t>(j)] - t0 - uj.sum() * delta);
    basis[static_cast<size_t>(j)] = n + j;
  }
  for (int k = 0; k < 3; ++k) { // δ'_k ≤ 2Δ
    at(m + k, k) = 1;
    at(m + k, n + m + k) = 1;
    at(m + k, cols - 1) = 2 * delta;
    basis[static_cast<size_t>(m + k)] = n + m + k;
  }
  at(rows, 3) = -1; // objective row: minimise −t'
  for (int iter = 0; iter < 200; ++iter) {
    int enter = -1;
    for (int c = 0; c < cols - 1; ++c)
      if (at(rows, c) < -1e-14) {
        enter = c;
        break;
      }
    if (enter < 0) break;
    int leave = -1;
    double best = 1e300;
    for (int r = 0; r < rows; ++r)
      if (at(r, enter) > 1e-14) {
        const double q = at(r, cols - 1) / at(r, enter);
        if (q < best - 1e-18 || (q <= best + 1e-18 && leave >= 0 && basis[static_cast<size_t>(r)] < basis[static_cast<size_t>(leave)])) {
          best = q;
          leave = r;
        }
      }
    if (leave < 0) break; // unbounded: cannot happen with the box and t ≤ b + u·δ
    const double piv = at(leave, enter);
    for (int c = 0; c < cols; ++c) at(leave, c) /= piv;
    for (int r = 0; r <= rows; ++r)
      if (r != leave && at(r, enter) != 0) {
        const double f = at(r, enter);
        for (int c = 0; c < cols; ++c) at(r, c) -= f * at(leave, c);
      }
    basis[static_cast<size_t>(leave)] = enter;
  }
  std::array<double, 4> z{0, 0, 0, 0};
  for (int r = 0; r < rows; ++r)
    if (basis[static_cast<size_t>(r)] < n) z[static_cast<size_t>(basis[static_cast<size_t>(r)])] = at(r, cols - 1);
  double bmin = 1e300;
  for (double bj : b) bmin = std::min(bmin, bj);
  return {z[0] - delta, z[1] - delta, z[2] - delta, z[3] + t0 - bmin};
}

} // namespace

DelaunayBoundResult delaunay_bound_maximum(const Mesh& mesh, double relative_gap, long long max_samples) {
  const char* what = "maximal_inscribed_sphere (delaunay_bound)";
  std::vector<Triangle> tris;
  tris.reserve(static_cast<size_t>(mesh.F.rows()));
  std::vector<char> used(static_cast<size_t>(mesh.V.rows()), 0);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    std::array<KD::Point_3, 3> p;
    for (int k = 0; k < 3; ++k) {
      p[static_cast<size_t>(k)] = pd(mesh.V.row(mesh.F(f, k)).transpose());
      used[static_cast<size_t>(mesh.F(f, k))] = 1;
    }
    if (!CGAL::collinear(p[0], p[1], p[2])) tris.emplace_back(p[0], p[1], p[2]);
  }
  if (tris.empty()) throw SolverError(std::string(what) + ": every face is degenerate");
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff().transpose(), hi = mesh.V.colwise().maxCoeff().transpose();
  const double longest = (hi - lo).maxCoeff();
  const RayCaster rays(mesh, longest / 64);
  auto signed_distance = [&](const Eigen::Vector3d& x) {
    const double d = std::sqrt(tree.squared_distance(pd(x)));
    return rays.inside(x) ? d : -d;
  };

  // Local maximum of the distance by sequential linear programming: near x the distance is the minimum
  // of the distances to the triangles within reach, each r_j + u_j·δ to first order (exactly so while
  // the closest point stays inside a triangle's face), so the step maximises min_j (r_j + u_j·δ) over a
  // trust region |δ|∞ ≤ Δ (a 4-variable LP, solved exactly by CGAL's QP solver); Δ grows after good
  // steps and shrinks after poor ones (J. Nocedal, S.J. Wright (2006), Numerical Optimization, §4.1).
  auto ascend = [&](Eigen::Vector3d x, double fx) {
    double delta = 0.05 * fx;
    std::vector<TriIt> near;
    std::vector<Eigen::Vector3d> us;
    std::vector<double> bs;
    for (int iter = 0; iter < 100 && delta > 1e-10 * fx; ++iter) {
      const double reach = fx + 2 * std::sqrt(3.0) * delta;
      near.clear();
      tree.all_intersected_primitives(KD::Sphere_3(pd(x), reach * reach), std::back_inserter(near));
      us.clear();
      bs.clear();
      for (const TriIt& t : near) {
        const Eigen::Vector3d y = closest_point_on_triangle(x, eig(t->vertex(0)), eig(t->vertex(1)), eig(t->vertex(2)));
        const double r = (x - y).norm();
        if (!(r > 0) || r > reach) continue;
        us.push_back((x - y) / r);
        bs.push_back(r - fx);
      }
      if (us.empty()) break;
      const std::array<double, 4> v = trust_region_lp(us, bs, delta);
      const double predicted = v[3] + *std::min_element(bs.begin(), bs.end()); // model gain over fx
      if (!(predicted > 1e-15 * fx)) break;
      const Eigen::Vector3d trial = x + Eigen::Vector3d(v[0], v[1], v[2]);
      // Inside the ball (x, fx), which lies in the solid, no inside test is needed.
      const double ft = (trial - x).norm() < fx ? std::sqrt(tree.squared_distance(pd(trial))) : signed_distance(trial);
      const double ratio = (ft - fx) / predicted;
      if (ft > fx) {
        x = trial;
        fx = ft;
      }
      if (ratio > 0.75) delta *= 2;
      else if (ratio < 0.25) delta *= 0.25;
    }
    return LocalMaximum{fx, x};
  };

  std::vector<Point> samples;
  samples.reserve(static_cast<size_t>(mesh.V.rows()));
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    if (used[static_cast<size_t>(v)]) samples.push_back(pt(mesh.V.row(v).transpose()));
  Delaunay dt(samples.begin(), samples.end());
  if (dt.dimension() < 3) throw SolverError(std::string(what) + ": the vertices are coplanar");

  // Surface patches (the faces, split at edge midpoints when too coarse) and their covering radii.
  struct Patch {
    Eigen::Vector3d a, b, c;
    double cover;
  };
  std::vector<Patch> patches;
  patches.reserve(static_cast<size_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose(), b = mesh.V.row(mesh.F(f, 1)).transpose(),
                          c = mesh.V.row(mesh.F(f, 2)).transpose();
    patches.push_back({a, b, c, covering_radius(a, b, c)});
  }

  struct Candidate {
    double value;
    Eigen::Vector3d point;
  };
  std::vector<Candidate> candidates; // interior probes, for the polish
  double L = 0;
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  bool have_best = false;
  auto offer = [&](const Eigen::Vector3d& x, double fx) {
    if (!(fx > 0)) return;
    candidates.push_back({fx, x});
    if (fx > L) {
      L = fx;
      best = x;
      have_best = true;
    }
  };
  std::vector<Eigen::Vector3d> polished;
  auto polish_from = [&](const Candidate& c) {
    polished.push_back(c.point);
    const LocalMaximum m = ascend(c.point, c.value);
    if (m.value > L) {
      L = m.value;
      best = m.point;
      have_best = true;
    }
  };
  // The best candidate, and up to `others` more that lie apart (by 2 % of their radius) from every
  // start and result so far: smooth surfaces have shallow local maxima a few percent of the radius apart.
  auto polish = [&](int others) {
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      if (a.value != b.value) return a.value > b.value;
      return std::lexicographical_compare(a.point.data(), a.point.data() + 3, b.point.data(), b.point.data() + 3);
    });
    int done = -1;
    for (const Candidate& c : candidates) {
      if (done >= others) break;
      bool far = true;
      for (const Eigen::Vector3d& q : polished)
        far = far && (done < 0 ? q != c.point : (c.point - q).norm() > 0.02 * c.value);
      if (!far) continue;
      polish_from(c);
      polished.push_back(best);
      ++done;
    }
    candidates.clear();
  };
  const auto in_box = [&](const Eigen::Vector3d& x) { return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all(); };

  DelaunayBoundResult result;
  const int max_rounds = 30;
  std::vector<std::pair<double, Cell>> order;
  std::vector<Eigen::Vector3d> open;
  for (int round = 0;; ++round) {
    // Circumspheres of the new cells; those above L(1 + gap), largest first, are classified and the
    // interior ones probed.
    order.clear();
    for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
      CellInfo& info = c->info();
      if (!info.evaluated) {
        circumsphere(c, info.centre, info.radius);
        info.evaluated = true;
        if (!in_box(info.centre)) info.classified = true; // outside the bounding box: exterior
      }
      if (!info.classified && info.radius > L * (1 + relative_gap)) order.emplace_back(info.radius, c);
    }
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first > b.first;
      return std::lexicographical_compare(a.second->info().centre.data(), a.second->info().centre.data() + 3,
                                          b.second->info().centre.data(), b.second->info().centre.data() + 3);
    });
    for (const auto& [radius, c] : order) {
      if (radius <= L * (1 + relative_gap)) break;
      CellInfo& info = c->info();
      info.classified = true;
      info.interior = rays.inside(info.centre);
      if (info.interior) offer(info.centre, std::sqrt(tree.squared_distance(pd(info.centre))));
    }
    if (round == 0) polish(0);
    // Open: interior circumcentres and surface patches whose bound exceeds L(1 + gap).
    open.clear();
    const double target = L * (1 + relative_gap);
    for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
      if (c->info().classified && c->info().interior && c->info().radius > target) open.push_back(c->info().centre);
    std::vector<Patch> split;
    std::vector<Point> inserts;
    for (Patch& q : patches)
      if (q.cover > target) split.push_back(q);
    result.rounds = round + 1;
    if ((open.empty() && split.empty()) || round + 1 >= max_rounds ||
        static_cast<long long>(dt.number_of_vertices()) >= max_samples)
      break;
    if (!split.empty()) {
      patches.erase(std::remove_if(patches.begin(), patches.end(), [&](const Patch& q) { return q.cover > target; }),
                    patches.end());
      for (const Patch& q : split) {
        const Eigen::Vector3d ab = 0.5 * (q.a + q.b), bc = 0.5 * (q.b + q.c), ca = 0.5 * (q.c + q.a);
        for (const Eigen::Vector3d& m : {ab, bc, ca}) inserts.push_back(pt(m));
        for (const auto& t : {std::array<Eigen::Vector3d, 3>{q.a, ab, ca}, {ab, q.b, bc}, {ca, bc, q.c}, {ab, bc, ca}})
          patches.push_back({t[0], t[1], t[2], covering_radius(t[0], t[1], t[2])});
      }
    }
    for (const Eigen::Vector3d& v : open) inserts.push_back(pt(eig(tree.closest_point(pd(v)))));
    Delaunay::Cell_handle hint;
    for (const Point& p : inserts) {
      const auto v = dt.nearest_vertex(p, hint);
      if (CGAL::squared_distance(v->point(), p) <= 1e-24 * longest * longest) continue;
      hint = dt.insert(p, v->cell())->cell();
    }
  }
  // Polish the best point found (refinement may have moved it) and up to six distant candidates.
  if (std::find(polished.begin(), polished.end(), best) == polished.end()) candidates.push_back({L, best});
  polish(6);
  // Then the interior circumcentres that hold the certificate above L — where a higher local maximum
  // may still hide — largest first, skipping any within 0.1 % of the radius of a start or result.
  {
    std::vector<std::pair<double, Eigen::Vector3d>> holders;
    for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
      if (c->info().classified && c->info().interior && c->info().radius > L) holders.emplace_back(c->info().radius, c->info().centre);
    std::sort(holders.begin(), holders.end(), [](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first > b.first;
      return std::lexicographical_compare(a.second.data(), a.second.data() + 3, b.second.data(), b.second.data() + 3);
    });
    int done = 0;
    for (const auto& [radius, centre] : holders) {
      if (done >= 8 || radius <= L) break;
      bool far = true;
      for (const Eigen::Vector3d& q : polished) far = far && (centre - q).norm() > 1e-3 * radius;
      if (!far) continue;
      const double fc = signed_distance(centre);
      if (!(fc > 0)) continue;
      polish_from({fc, centre});
      polished.push_back(best);
      ++done;
    }
  }
  if (!have_best) throw SolverError(std::string(what) + ": no interior point found");
  // The linear model sees no gain where the ball touches a surface edge or vertex and the distance to it
  // grows only to second order sideways; a Nelder–Mead pass on the true distance from the best point
  // (Nelder & Mead 1965), then the ascent again, picks that up.
  {
    const Eigen::Vector3d anchor = best;
    const double reach = L;
    auto near_distance = [&](const Eigen::Vector3d& x) { // the ball (anchor, reach) lies in the solid
      return (x - anchor).norm() < reach ? std::sqrt(tree.squared_distance(pd(x))) : signed_distance(x);
    };
    const LocalMaximum m = maximise_nelder_mead(near_distance, best, L, 1e-3 * L, 1e-5 * L, 1e-10 * L, 1e-7 * L);
    const LocalMaximum a = ascend(m.point, m.value);
    if (a.value > L) {
      L = a.value;
      best = a.point;
    }
  }

  // The certificate: the largest interior circumradius or surface covering radius (cells not
  // classified count as interior).
  double U = L;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    if (!c->info().classified || c->info().interior) U = std::max(U, c->info().radius);
  for (const Patch& q : patches) U = std::max(U, q.cover);
  // Slack for the inside test next to the surface and for rounding.
  U += 4e-12 * longest;

  result.sphere.center = best;
  result.sphere.radius = L;
  result.upper_bound = U;
  result.samples = static_cast<long long>(dt.number_of_vertices());
  return result;
}

} // namespace grainshape::internal
