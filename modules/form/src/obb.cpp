// Oriented bounding boxes. The exact methods (min_volume, min_area, min_edge_sum) search O'Rourke's
// candidate set on the convex hull: every minimal-volume box has two adjacent faces flush with hull
// edges (O'Rourke 1985). For each such edge pair (e1, e2) the boxes with e1 in face u1 and e2 in the
// adjacent face u2 form a one-parameter family u1(t); it is swept exactly, event by event (an event is
// a change of one of the six support vertices, i.e. a third hull edge flush with a box face: the
// candidates of Jylänki 2015), and every fixed-contact piece between events is checked for an
// interior minimum (O'Rourke's "two edges and four vertices" configuration).
// Which pairs are swept is decided first by a branch and bound over rotations (cells of Rodrigues
// space with a rigorous lower bound on the objective over each cell): only pairs whose arcs of flush
// normals pass near the axes of a surviving cell, and only the part of the family inside it, can hold
// a better box. Support vertices are found by hill-climbing on the hull graph from warm starts.
#include "grainshape/form/obb.h"
#include "internal/shared_pieces.h"
#include "grainshape/support/validate_mesh.h"

#include "internal/obb_cgal.h"

#include <grainshape/core/convex_hull.h>
#include <grainshape/core/exceptions.h>
#include <grainshape/core/mass_properties.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace grainshape {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Objective { Volume, Area, EdgeSum };

double objective(Objective o, double a, double b, double c) {
  switch (o) {
  case Objective::Volume: return a * b * c;
  case Objective::Area: return 2.0 * (a * b + b * c + c * a);
  case Objective::EdgeSum: return a + b + c;
  }
  return kInf;
}

void check_points(const Vertices& V, const char* method) {
  const std::string where = std::string("oriented_bounding_box (") + method + "): ";
  if (V.rows() < 4)
    throw InvalidInputError(where + "need at least 4 points, got " + std::to_string(V.rows()));
  internal::require_finite_points(V, std::string("oriented_bounding_box (") + method + ")");
  // Farthest-point construction of a spanning tetrahedron; relative tolerance 1e-12 of the diameter.
  const Vector3d a = V.row(0).transpose();
  Eigen::Index ib = 0;
  double db = -1;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (const double d = (V.row(i).transpose() - a).squaredNorm(); d > db) db = d, ib = i;
  if (db <= 0) throw InvalidInputError(where + "all points coincide (0-D input has no box)");
  const Vector3d b = V.row(ib).transpose();
  const Vector3d ab = (b - a).normalized();
  const double scale = std::sqrt(db);
  Eigen::Index ic = 0;
  double dc = -1;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (const double d = (V.row(i).transpose() - a).cross(ab).norm(); d > dc) dc = d, ic = i;
  if (dc <= 1e-12 * scale) throw InvalidInputError(where + "all points are collinear (1-D input has no box)");
  const Vector3d n = ab.cross(V.row(ic).transpose() - a).normalized();
  double dd = 0;
  for (Eigen::Index i = 0; i < V.rows(); ++i) dd = std::max(dd, std::abs(n.dot(V.row(i).transpose() - a)));
  if (dd <= 1e-12 * scale)
    throw InvalidInputError(where + "all points are coplanar (flat input has no box volume)");
}

// Signs fixed like principal_frame: the largest-magnitude component of columns 0 and 1 is positive,
// column 2 = column 0 × column 1.
Matrix3d canonical_axes(Matrix3d A) {
  for (int k = 0; k < 2; ++k) {
    Eigen::Index i = 0;
    A.col(k).cwiseAbs().maxCoeff(&i);
    if (A(i, k) < 0) A.col(k) = -A.col(k);
  }
  A.col(2) = A.col(0).cross(A.col(1));
  return A;
}

// Principal axes of the surface: covariance of the area-weighted triangles, each integrated exactly:
// ∫ x xᵀ dA = A/12 (a aᵀ + b bᵀ + c cᵀ + s sᵀ), s = a + b + c. Coordinates are taken relative to the
// first vertex so that a far-away mesh keeps its digits.
Matrix3d surface_pca_axes(const Mesh& mesh) {
  if (mesh.F.rows() == 0) throw InvalidInputError("oriented_bounding_box (pca): the mesh has no faces");
  const Vector3d o = mesh.V.row(0).transpose();
  double area = 0;
  Vector3d first = Vector3d::Zero();
  Matrix3d second = Matrix3d::Zero();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    std::array<Vector3d, 3> v;
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F(f, k);
      if (i < 0 || i >= mesh.V.rows())
        throw InvalidInputError("oriented_bounding_box (pca): face " + std::to_string(f) +
                                " has an out-of-range vertex index");
      v[static_cast<size_t>(k)] = mesh.V.row(i).transpose() - o;
    }
    const double a = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
    const Vector3d s = v[0] + v[1] + v[2];
    area += a;
    first += a / 3.0 * s;
    second += a / 12.0 * (v[0] * v[0].transpose() + v[1] * v[1].transpose() + v[2] * v[2].transpose() + s * s.transpose());
  }
  if (!(area > 0)) throw InvalidInputError("oriented_bounding_box (pca): the surface has zero area");
  const Vector3d c = first / area;
  const Matrix3d cov = second / area - c * c.transpose();
  Vector3d moments;
  Matrix3d axes;
  principal_frame(cov, moments, axes);
  return axes;
}

// ---------------------------------------------------------------------------------------------------
// Hull graph and support queries

struct HullEdge {
  int a = 0, b = 0;     // vertex indices
  Vector3d d;           // unit direction b − a
  Vector3d n0, t0;      // arc of flush face normals: u(t) = cos t n0 + sin t t0, t ∈ [0, theta]
  Vector3d n1;          // normal at the arc's other end
  double theta = 0;     // dihedral exterior angle (rad)
  double cos_theta = 1, sin_theta = 0; // of theta, for arc_near (once per edge, not once per query)
};

struct Hull {
  std::vector<Vector3d> p;            // vertices, relative to `origin`
  Vector3d origin = Vector3d::Zero(); // centre of the hull's AABB
  std::vector<int> adj_begin, adj;    // CSR vertex neighbours
  std::vector<HullEdge> edges;        // non-flat edges only
  double radius = 0;                  // max |p|: widths are 2·radius-Lipschitz in the direction
  Matrix3d pca_axes = Matrix3d::Identity(); // principal axes of the hull's surface (a cheap first box)
};

Hull build_hull(const Vertices& points, const ConvexHull* shared_hull) {
  const ConvexHull own = shared_hull ? ConvexHull{} : convex_hull(points);
  const ConvexHull& ch = shared_hull ? *shared_hull : own;
  Hull h;
  const Eigen::Index n = ch.mesh.V.rows();
  const Vector3d lo = ch.mesh.V.colwise().minCoeff().transpose(), hi = ch.mesh.V.colwise().maxCoeff().transpose();
  h.origin = 0.5 * (lo + hi);
  // convex_hull numbers vertices and faces canonically, so every later step is deterministic.
  h.p.resize(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    h.p[static_cast<size_t>(i)] = ch.mesh.V.row(i).transpose() - h.origin;
    h.radius = std::max(h.radius, h.p[static_cast<size_t>(i)].norm());
  }
  const Triangles& F = ch.mesh.F;
  const Eigen::Index m = F.rows();
  std::vector<Vector3d> normal(static_cast<size_t>(m));
  // Surface covariance of the hull as in surface_pca_axes (its triangles are at hand here).
  double area = 0;
  Vector3d first = Vector3d::Zero();
  Matrix3d second = Matrix3d::Zero();
  for (Eigen::Index f = 0; f < m; ++f) {
    const Vector3d& a = h.p[static_cast<size_t>(F(f, 0))];
    const Vector3d& b = h.p[static_cast<size_t>(F(f, 1))];
    const Vector3d& c = h.p[static_cast<size_t>(F(f, 2))];
    const Vector3d cr = (b - a).cross(c - a);
    normal[static_cast<size_t>(f)] = cr.normalized();
    const double ar = 0.5 * cr.norm();
    const Vector3d sum = a + b + c;
    area += ar;
    first += ar / 3.0 * sum;
    second += ar / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  if (area > 0) {
    const Vector3d cen = first / area;
    Vector3d moments;
    principal_frame(second / area - cen * cen.transpose(), moments, h.pca_axes);
  }
  // Directed edges a → b of the faces in CSR by a (counting sort, no hash map): on a closed
  // 2-manifold each vertex's targets are its neighbours, each once, and every a → b has its b → a.
  std::vector<int> out_begin(static_cast<size_t>(n) + 1, 0);
  for (Eigen::Index f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) ++out_begin[static_cast<size_t>(F(f, k)) + 1];
  for (Eigen::Index i = 0; i < n; ++i) out_begin[static_cast<size_t>(i) + 1] += out_begin[static_cast<size_t>(i)];
  struct Out {
    int b, face;
  };
  std::vector<Out> out(static_cast<size_t>(3 * m));
  {
    std::vector<int> fill(out_begin.begin(), out_begin.end() - 1);
    for (Eigen::Index f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k)
        out[static_cast<size_t>(fill[static_cast<size_t>(F(f, k))]++)] = {F(f, (k + 1) % 3), static_cast<int>(f)};
  }
  auto not_manifold = [] { return SolverError("oriented_bounding_box: convex hull is not a closed 2-manifold"); };
  h.adj_begin.assign(static_cast<size_t>(n) + 1, 0);
  h.adj.resize(out.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto first = out.begin() + out_begin[static_cast<size_t>(i)], last = out.begin() + out_begin[static_cast<size_t>(i) + 1];
    std::sort(first, last, [](const Out& x, const Out& y) { return x.b < y.b; });
    for (auto it = first; it != last; ++it) {
      if (it + 1 != last && (it + 1)->b == it->b) throw not_manifold();
      h.adj[static_cast<size_t>(it - out.begin())] = it->b;
    }
    h.adj_begin[static_cast<size_t>(i) + 1] = out_begin[static_cast<size_t>(i) + 1];
  }
  // The face of b → a, given a → b.
  auto twin_face = [&](int a, int b) {
    const auto first = out.begin() + out_begin[static_cast<size_t>(b)], last = out.begin() + out_begin[static_cast<size_t>(b) + 1];
    const auto it = std::lower_bound(first, last, a, [](const Out& x, int v) { return x.b < v; });
    if (it == last || it->b != a) throw not_manifold();
    return it->face;
  };
  // Undirected edges in (min, max) order; the arc runs from the face of min → max to that of max → min.
  h.edges.reserve(static_cast<size_t>(3 * m / 2)); // a closed triangulated surface has 3F/2 edges
  for (int a = 0; a < static_cast<int>(n); ++a)
    for (int k = out_begin[static_cast<size_t>(a)]; k < out_begin[static_cast<size_t>(a) + 1]; ++k) {
      const int b = out[static_cast<size_t>(k)].b;
      if (b < a) {
        twin_face(a, b); // every edge has both halves
        continue;
      }
      HullEdge e;
      e.a = a;
      e.b = b;
      e.d = (h.p[static_cast<size_t>(b)] - h.p[static_cast<size_t>(a)]).normalized();
      const Vector3d& na = normal[static_cast<size_t>(out[static_cast<size_t>(k)].face)];
      const Vector3d& nb1 = normal[static_cast<size_t>(twin_face(a, b))];
      e.n0 = (na - na.dot(e.d) * e.d).normalized();
      e.n1 = (nb1 - nb1.dot(e.d) * e.d).normalized();
      e.t0 = e.d.cross(e.n0);
      if (e.t0.dot(e.n1) < 0) e.t0 = -e.t0;
      e.theta = std::atan2(e.n1.dot(e.t0), e.n1.dot(e.n0));
      // Edges inside a flat facet: a face flush with them is flush with the facet, whose normal is an
      // arc end of the facet's boundary edges.
      if (e.theta < 1e-10) continue;
      e.cos_theta = std::cos(e.theta);
      e.sin_theta = std::sin(e.theta);
      h.edges.push_back(e);
    }
  return h;
}

// Vertex maximising p·dir, by steepest ascent on the hull graph from `v` (a local maximum of a linear
// function on a convex polytope's vertex graph is global).
int support(const Hull& h, const Vector3d& dir, int v) {
  double best = h.p[static_cast<size_t>(v)].dot(dir);
  for (;;) {
    int next = v;
    for (int k = h.adj_begin[static_cast<size_t>(v)]; k < h.adj_begin[static_cast<size_t>(v) + 1]; ++k) {
      const int w = h.adj[static_cast<size_t>(k)];
      const double x = h.p[static_cast<size_t>(w)].dot(dir);
      if (x > best) best = x, next = w;
    }
    if (next == v) return v;
    v = next;
  }
}

// Lower bound on the width of the hull over every unit direction within angle ρ of the unit vector u,
// given cos ρ and sin ρ and the support vertices hi (of u) and lo (of −u).
//
// For any point d of the difference body K − K and any unit v in the cap, the width w(v) ≥ d·v ≥
// (d·u) cos ρ − |d − (d·u)u| sin ρ (the smallest value of d·v over the cap). With d = p_hi − p_lo this
// is the cheap bound of the cell loop, whose loss is first order in ρ whenever Δp is not parallel to
// u — on a finely faceted round body Δp leans by about an edge length over the radius, and that term
// alone kept millions of cells of a tessellated sphere alive. But d may be ANY point of K − K (it is
// convex), e.g. a convex combination of differences p_i − q_j of hi's and lo's 1-rings, and the best
// such d lies nearly along u, where the loss is second order (1 − cos ρ). The bound is concave in d,
// so a few Frank–Wolfe steps over conv{p_i − q_j} (linear maximisation separates into one support
// query on each ring; the line search is solved in closed form) find a good d; every iterate is a
// valid bound, so no convergence is needed for soundness. Needs ρ < π/2 (cells have ρ ≤ 0.18): then a
// positive value implies d·u > 0 and ∠(d, u) + ρ < π, where the cap formula is exact.
double cap_width_bound(const Hull& h, const Vector3d& u, int hi, int lo, double cos_rho, double sin_rho) {
  const auto& P = h.p;
  auto f_of = [&](const Vector3d& d) {
    const double a = d.dot(u);
    return a * cos_rho - std::sqrt(std::max(0.0, d.squaredNorm() - a * a)) * sin_rho;
  };
  // Vertex of v's closed 1-ring maximising p·g.
  auto ring_max = [&](int v, const Vector3d& g) {
    int best = v;
    double bv = P[static_cast<size_t>(v)].dot(g);
    for (int k = h.adj_begin[static_cast<size_t>(v)]; k < h.adj_begin[static_cast<size_t>(v) + 1]; ++k) {
      const int w = h.adj[static_cast<size_t>(k)];
      if (const double x = P[static_cast<size_t>(w)].dot(g); x > bv) bv = x, best = w;
    }
    return best;
  };
  Vector3d d = P[static_cast<size_t>(hi)] - P[static_cast<size_t>(lo)];
  double fd = f_of(d);
  for (int it = 0; it < 3; ++it) {
    const double a = d.dot(u);
    const Vector3d e = d - a * u;
    const double n = e.norm();
    Vector3d g = cos_rho * u;
    if (n > 0) g -= (sin_rho / n) * e;
    const Vector3d s = P[static_cast<size_t>(ring_max(hi, g))] - P[static_cast<size_t>(ring_max(lo, -g))];
    const Vector3d step = s - d;
    if (!(step.dot(g) > 1e-15 * std::abs(fd))) break; // no ascent direction left in the rings
    // Exact line search of f(d + γ step) = cos ρ (a + γ a1) − sin ρ |e + γ f|, γ ∈ [0, 1], with
    // a1 = step·u and f = step − a1 u. Where the slope vanishes, (e·f + γ|f|²)/|e + γ f| = k with
    // k = a1 cos ρ / sin ρ; writing q = e·f + γ|f|², |e + γ f|² = c + q²/|f|² with c ≥ 0 the part of
    // |e|² off f, so q = k √(c / (1 − k²/|f|²)) when k² < |f|².
    const double a1 = step.dot(u);
    const Vector3d f = step - a1 * u;
    const double F = f.squaredNorm(), ef = e.dot(f);
    double gamma = 1;
    if (sin_rho > 0 && F > 0) {
      const double k = a1 * cos_rho / sin_rho;
      if (k * k < F) {
        const double c = std::max(0.0, e.squaredNorm() - ef * ef / F);
        const double q = k * std::sqrt(c / (1 - k * k / F));
        gamma = std::clamp((q - ef) / F, 0.0, 1.0);
      } else if (k < 0) {
        gamma = 0;
      }
    }
    const Vector3d dn = d + gamma * step;
    const double fn = f_of(dn);
    if (!(fn > fd)) break;
    d = dn, fd = fn;
  }
  return std::max(0.0, fd);
}

// ---------------------------------------------------------------------------------------------------
// Closed-form roots of the event functions

// First t in (lo, hi) with A cos t + B sin t = 0, or +inf.
double first_root1(double A, double B, double lo, double hi) {
  if (A == 0 && B == 0) return kInf;
  double t = std::atan2(-A, B);
  while (t <= lo) t += kPi;
  while (t - kPi > lo) t -= kPi;
  return t < hi ? t : kInf;
}

// First t in (lo, hi) with P cos²t + Q cos t sin t + R sin²t = 0, or +inf.
double first_root2(double P, double Q, double R, double lo, double hi) {
  const double alpha = 0.5 * (P + R);
  const double bc = 0.5 * (P - R), bs = 0.5 * Q;
  const double beta = std::hypot(bc, bs);
  if (!(beta > 0) || std::abs(alpha) > beta) return kInf;
  const double psi = std::atan2(bs, bc);
  const double gamma = std::acos(std::clamp(-alpha / beta, -1.0, 1.0));
  double best = kInf;
  for (const double base : {0.5 * (psi + gamma), 0.5 * (psi - gamma)}) {
    double t = base;
    while (t <= lo) t += kPi;
    while (t - kPi > lo) t -= kPi;
    if (t < hi) best = std::min(best, t);
  }
  return best;
}

// ---------------------------------------------------------------------------------------------------
// The edge-pair sweep

struct Best {
  double value = kInf;
  Matrix3d axes = Matrix3d::Identity();
};

class Search {
public:
  /// `tol`: relative tolerance of the cell pruning; `budget`: work units (cells, pairs, events), 0 = none.
  Search(const Hull& h, Objective o, double tol, long long budget) : h_(h), o_(o), tol_(tol), budget_(budget) {}

  // Box of all hull vertices in the frame whose columns are `axes`; updates the best when smaller.
  // Every vertex is projected (not only hill-climbed supports), so the best is always a true box even
  // where the hull handed over is not quite convex (see the report on rotated subdivided boxes).
  void consider(Matrix3d axes) {
    // Repeated small rotations (polish) and near-degenerate families drift from orthonormality.
    axes.col(0).normalize();
    axes.col(1) = (axes.col(1) - axes.col(1).dot(axes.col(0)) * axes.col(0)).normalized();
    axes.col(2) = axes.col(0).cross(axes.col(1));
    // Hill-climbed supports are vertices, so their widths are lower bounds of the box's: when those
    // already make the objective no better than the best (with a slack far above their rounding),
    // projecting every vertex cannot change the best. Most of polish's trial frames end here.
    {
      Vector3d w;
      for (int k = 0; k < 3; ++k) {
        int& hi = consider_warm_[static_cast<size_t>(2 * k)];
        int& lo = consider_warm_[static_cast<size_t>(2 * k + 1)];
        const Vector3d u = axes.col(k);
        hi = support(h_, u, hi);
        lo = support(h_, -u, lo);
        w[k] = (h_.p[static_cast<size_t>(hi)] - h_.p[static_cast<size_t>(lo)]).dot(u);
      }
      const double v = objective(o_, w[0], w[1], w[2]);
      if (v * (1 - 1e-10) >= best_.value) return;
    }
    Vector3d lo = Vector3d::Constant(kInf), hi = Vector3d::Constant(-kInf);
    for (const auto& p : h_.p) {
      const Vector3d q = axes.transpose() * p;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const Vector3d w = hi - lo;
    const double v = objective(o_, w[0], w[1], w[2]);
    if (v < best_.value) best_ = {v, axes};
  }

  // Pattern search on the rotation vector from the best box; only ever improves the best.
  void polish(double step = 0.05, double min_step = 1e-9) {
    while (step > min_step) {
      bool improved = false;
      for (int axis = 0; axis < 3; ++axis)
        for (const double s : {step, -step}) {
          const Matrix3d R = Eigen::AngleAxisd(s, Vector3d::Unit(axis)).toRotationMatrix();
          const double before = best_.value;
          consider(best_.axes * R);
          improved = improved || best_.value < before;
        }
      if (!improved) step *= 0.5;
    }
  }

  void sweep_all();

  const Best& best() const { return best_; }
  /// Proven lower bound on the objective over every box of the hull (after sweep_all).
  double lower_bound() const { return std::min(best_.value, lower_); }
  bool exhausted() const { return exhausted_; }
  /// Whether every region was dropped because its bound was no better than the best box (no
  /// tolerance used, budget not reached): the best box is then optimal up to rounding.
  bool proven() const { return !exhausted_ && !(lower_ < best_.value); }
  long long pairs = 0, pruned = 0, events = 0, interior = 0, cells = 0, leaf_cells = 0, work = 0;

private:
  struct Family; // one (e1, e2) pair
  void sweep_pair(const HullEdge& e1, const HullEdge& e2, double tl, double tr);

  const Hull& h_;
  Objective o_;
  double tol_;
  long long budget_;
  bool exhausted_ = false;
  double lower_ = kInf; // smallest bound of the regions dropped by tolerance or left by the budget
  Best best_;
  std::array<int, 6> warm_{}; // warm starts of the six support queries
  std::array<int, 6> consider_warm_{}; // and of consider's
};

// Directions of the family: D1 = u1(t) (unit), D2 = σ u1 × d2, D3 = σ (u1 (u1·d2) − d2); |D2| = |D3|.
struct Search::Family {
  const HullEdge& e1;
  const HullEdge& e2;
  double sigma = 1;

  Vector3d u1(double t) const { return std::cos(t) * e1.n0 + std::sin(t) * e1.t0; }
  void dirs(double t, Vector3d& D1, Vector3d& D2, Vector3d& D3) const {
    D1 = u1(t);
    D2 = sigma * D1.cross(e2.d);
    D3 = sigma * (D1 * D1.dot(e2.d) - e2.d);
  }
  // Widths for fixed contacts c = {max1, min1, max2, min2, max3, min3}.
  Vector3d widths(const Hull& h, const std::array<int, 6>& c, double t) const {
    Vector3d D1, D2, D3;
    dirs(t, D1, D2, D3);
    const double inv = 1.0 / D2.norm();
    auto P = [&](int k) -> const Vector3d& { return h.p[static_cast<size_t>(c[static_cast<size_t>(k)])]; };
    return {(P(0) - P(1)).dot(D1), (P(2) - P(3)).dot(D2) * inv, (P(4) - P(5)).dot(D3) * inv};
  }
  Matrix3d axes(double t) const {
    Vector3d D1, D2, D3;
    dirs(t, D1, D2, D3);
    Matrix3d A;
    A.col(0) = D1;
    A.col(1) = D2.normalized();
    A.col(2) = D1.cross(A.col(1));
    return A;
  }
};

void Search::sweep_pair(const HullEdge& e1, const HullEdge& e2, double tl, double tr) {
  ++pairs;
  ++work;
  Family fam{e1, e2};
  const double tm = 0.5 * (tl + tr);
  {
    const Vector3d c = fam.u1(tm).cross(e2.d);
    if (c.norm() < 1e-12) return; // e2 parallel to u1: its boxes are those of the 2-D problem at u1
    fam.sigma = c.dot(e2.n0 + e2.n1) >= 0 ? 1.0 : -1.0;
  }
  // D1 is a flush normal of e1 and D2 one of e2, so their maxima are at the edges' ends: exact warm
  // starts (the other four supports start from the previous pair's).
  warm_[0] = e1.a;
  warm_[2] = e2.a;
  auto supports = [&](double t, std::array<int, 6>& c) {
    Vector3d D[3];
    fam.dirs(t, D[0], D[1], D[2]);
    for (int k = 0; k < 3; ++k) {
      c[static_cast<size_t>(2 * k)] = support(h_, D[k], warm_[static_cast<size_t>(2 * k)]);
      c[static_cast<size_t>(2 * k + 1)] = support(h_, -D[k], warm_[static_cast<size_t>(2 * k + 1)]);
    }
    warm_ = c;
  };
  std::array<int, 6> c{};
  // Lower bound over the whole interval. The contacts at tm stay inside the hull, so for every t
  // w_k(t) ≥ Δp_k·u_k(t), Δp_k = p_max,k(tm) − p_min,k(tm); and with c_k the largest chord between
  // u_k(t) and u_k(tm), Δp·u ≥ (Δp·u_m)(1 − c²/2) − |Δp − (Δp·u_m)u_m|·c.
  {
    supports(tm, c);
    const Matrix3d Am = fam.axes(tm), Al = fam.axes(tl), Ar = fam.axes(tr);
    double chord[3];
    // u1 moves along e1's arc and u2 along e2's, both monotonically, so their chords from tm are
    // largest at the ends; |Δ(u1 × u2)| ≤ |Δu1| + |Δu2|.
    for (int k = 0; k < 2; ++k)
      chord[k] = std::max((Al.col(k) - Am.col(k)).norm(), (Ar.col(k) - Am.col(k)).norm());
    chord[2] = chord[0] + chord[1];
    double lbw[3];
    for (int k = 0; k < 3; ++k) {
      const Vector3d dp = h_.p[static_cast<size_t>(c[static_cast<size_t>(2 * k)])] -
                          h_.p[static_cast<size_t>(c[static_cast<size_t>(2 * k + 1)])];
      const Vector3d um = Am.col(k);
      const double along = dp.dot(um);
      const double ck = chord[k];
      lbw[k] = std::max(0.0, along * (1 - 0.5 * ck * ck) - (dp - along * um).norm() * ck);
    }
    if (objective(o_, lbw[0], lbw[1], lbw[2]) >= best_.value) {
      ++pruned;
      return;
    }
  }
  const double span = tr - tl;
  const double nudge = 1e-9 * span;
  auto value = [&](const std::array<int, 6>& cc, double t) {
    const Vector3d w = fam.widths(h_, cc, t);
    return objective(o_, w[0], w[1], w[2]);
  };
  auto record = [&](const std::array<int, 6>& cc, double t) {
    // Contact-based values are cheap; confirm any improvement against all vertices.
    if (value(cc, t) < best_.value) consider(fam.axes(t));
  };
  double t = tl;
  supports(std::min(tr, t + nudge), c);
  record(c, t);
  const Vector3d d2 = e2.d;
  const double g0 = d2.dot(e1.n0), g1 = d2.dot(e1.t0); // in every D3 event function of the pair
  while (t < tr) {
    // Next contact change: for contact v (max or min along D_k) and neighbour w, the sign change of
    // s (w − v)·D_k(t), solved in closed form.
    double tn = tr;
    const double lo = t + nudge;
    // A cos t + B sin t has roots π apart, and the family's span is below π (a dihedral exterior
    // angle), so on (lo, tn) it has a root only where it changes sign. With both ends of one sign by
    // more than 1e-12 of |A| + |B| (the root then lies ≥ 1e-12 rad outside, several hundred times
    // the ~2e-15 rad error of first_root1's atan2 and π shifts), first_root1 would return +inf: skip
    // its atan2. (A margin of 1e-9 let through every neighbour whose root lies just before lo, e.g.
    // the contact just left: half of the calls on the synthetic rocks, all of them misses.)
    const double c_lo = std::cos(lo), s_lo = std::sin(lo);
    double c_tn = std::cos(tn), s_tn = std::sin(tn);
    auto root1 = [&](double A, double B) {
      const double f0 = A * c_lo + B * s_lo, f1 = A * c_tn + B * s_tn, margin = 1e-12 * (std::abs(A) + std::abs(B));
      if ((f0 > margin && f1 > margin) || (f0 < -margin && f1 < -margin)) return kInf;
      return first_root1(A, B, lo, tn);
    };
    // P cos²t + Q cos t sin t + R sin²t = α + β cos(2t − ψ) has no root when |α| > β, and none on
    // [lo − δ, tn + δ] when |f(lo)| > 2β (tn − lo + δ) (|f'| ≤ 2β). With δ = 1e-6 rad, far above the
    // error of the roots first_root2 computes (≤ ~1e-8 rad, from its acos near a double root), and
    // margins far above the rounding of these few products, first_root2 would return no root below
    // tn: skip its hypot, atan2 and acos.
    auto root2 = [&](double P, double Q, double R) {
      const double alpha = 0.5 * (P + R), bc = 0.5 * (P - R), bs = 0.5 * Q, b2 = bc * bc + bs * bs;
      const double aa = std::abs(alpha);
      if (aa > 1e-150 && aa < 1e150 && alpha * alpha > b2 * (1 + 1e-9)) return kInf;
      const double f0 = P * c_lo * c_lo + Q * c_lo * s_lo + R * s_lo * s_lo;
      if (std::abs(f0) > 2 * std::sqrt(b2) * (1 + 1e-9) * (tn - lo + 1e-6) + 1e-12 * (std::abs(P) + std::abs(Q) + std::abs(R)))
        return kInf;
      return first_root2(P, Q, R, lo, tn);
    };
    for (int k = 0; k < 6; ++k) {
      const int dir = k / 2;
      const double s = (k % 2 == 0 ? 1.0 : -1.0) * (dir == 0 ? 1.0 : fam.sigma);
      const int v = c[static_cast<size_t>(k)];
      for (int j = h_.adj_begin[static_cast<size_t>(v)]; j < h_.adj_begin[static_cast<size_t>(v) + 1]; ++j) {
        const Vector3d x = s * (h_.p[static_cast<size_t>(h_.adj[static_cast<size_t>(j)])] - h_.p[static_cast<size_t>(v)]);
        double r;
        if (dir == 0) {
          r = root1(x.dot(e1.n0), x.dot(e1.t0));
        } else if (dir == 1) {
          const Vector3d q = d2.cross(x);
          r = root1(e1.n0.dot(q), e1.t0.dot(q));
        } else {
          const double x0 = x.dot(e1.n0), x1 = x.dot(e1.t0), xd = x.dot(d2);
          r = root2(x0 * g0 - xd, x0 * g1 + x1 * g0, x1 * g1 - xd);
        }
        if (r < tn) tn = r, c_tn = std::cos(tn), s_tn = std::sin(tn);
      }
    }
    // Interior minimum of the fixed-contact piece (t, tn): O'Rourke's two-edge, four-vertex case.
    const double h = 1e-6 * (tn - t);
    if (tn - t > 1e-12 && value(c, t + h) < value(c, t) && value(c, tn - h) < value(c, tn)) {
      ++interior;
      double a = t, b = tn;
      const double g = 0.5 * (std::sqrt(5.0) - 1.0);
      double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = value(c, x1), f2 = value(c, x2);
      for (int it = 0; it < 80 && b - a > 1e-15; ++it) {
        if (f1 < f2) {
          b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = value(c, x1);
        } else {
          a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = value(c, x2);
        }
      }
      record(c, 0.5 * (a + b));
    }
    record(c, tn);
    ++events;
    ++work;
    t = tn;
    if (t < tr) supports(std::min(tr, t + nudge), c);
  }
}

// Parameter intervals of e1's arc on which some u2 on e2's arc is orthogonal to u1(t): exactly where
// e2's arc ends lie on opposite sides of u1(t)^⊥. Appends [tl, tr] pairs to `out`.
void family_intervals(const HullEdge& e1, const HullEdge& e2, std::vector<std::pair<double, double>>& out) {
  const double th = e1.theta;
  const double A0 = e2.n0.dot(e1.n0), B0 = e2.n0.dot(e1.t0);
  const double A1 = e2.n1.dot(e1.n0), B1 = e2.n1.dot(e1.t0);
  std::array<double, 4> br{0.0, th, first_root1(A0, B0, 0.0, th), first_root1(A1, B1, 0.0, th)};
  std::sort(br.begin(), br.end());
  double open = -1;
  for (size_t k = 0; k + 1 < br.size() && br[k + 1] < kInf; ++k) {
    const double a = br[k], b = br[k + 1];
    const double tmid = 0.5 * (a + b), c = std::cos(tmid), s = std::sin(tmid);
    const bool crossing = (A0 * c + B0 * s) * (A1 * c + B1 * s) <= 0;
    if (crossing && open < 0) open = a;
    if (!crossing && open >= 0) out.emplace_back(open, a), open = -1;
    if (crossing && (k + 2 >= br.size() || !(br[k + 2] < kInf))) out.emplace_back(open, b), open = -1;
  }
}

// Whether the arc of flush normals of e comes within angle ρ of the unit vector c, given cos ρ and
// sin ρ: the nearest point of the arc is the projection of c onto the arc's great circle when that
// falls inside the arc (distance asin|c·d|), otherwise an end.
bool arc_near(const HullEdge& e, const Vector3d& c, double cos_rho, double sin_rho) {
  if (c.dot(e.n0) >= cos_rho || c.dot(e.n1) >= cos_rho) return true;
  const double x = c.dot(e.n0), y = c.dot(e.t0);
  const bool inside = y >= 0 && e.cos_theta * y - e.sin_theta * x <= 0;
  return inside && std::abs(c.dot(e.d)) <= sin_rho;
}

// The arcs of the hull edges on a voxel grid of the unit sphere's bounding cube, for "which arcs come
// within ρ of this direction" queries. Each arc is registered in the voxels of points sampled along it
// at most one voxel size s apart, so every arc point lies within s/2 of a registered sample.
class ArcIndex {
public:
  ArcIndex(const std::vector<HullEdge>& E, double s) : E_(E), s_(s), n_(static_cast<int>(std::ceil(2.0 / s)) + 1) {
    std::vector<std::pair<long long, int>> entries;
    for (size_t i = 0; i < E.size(); ++i) {
      const int steps = std::max(1, static_cast<int>(std::ceil(E[i].theta / s)));
      long long last = -1;
      for (int j = 0; j <= steps; ++j) {
        const double t = E[i].theta * j / steps;
        // cos 0 = 1 and sin 0 = 0 exactly, and the arc's end angle has its cos and sin at hand.
        const double c = j == 0 ? 1.0 : t == E[i].theta ? E[i].cos_theta : std::cos(t);
        const double sn = j == 0 ? 0.0 : t == E[i].theta ? E[i].sin_theta : std::sin(t);
        const long long key = voxel(c * E[i].n0 + sn * E[i].t0);
        if (key != last) entries.emplace_back(key, static_cast<int>(i)), last = key;
      }
    }
    // Sorted by (voxel, arc). Entries come in arc order, so a stable counting sort by voxel gives
    // that order directly; its table of starts then also answers "the entries of voxel k" (CSR)
    // instead of a binary search per voxel visited. An arc may stay listed twice in a voxel (it left
    // and came back): query's stamp skips the repeat. The grid has ~0.1 m^1.5 voxels for m edges and
    // the list ~2m entries, so the table costs less than sorting the list up to hulls of ~10^5 edges
    // (the 10k-vertex spheroids have 30k: 0.55M voxels, 24M instructions less than std::sort); above
    // 4M voxels (16 MB) the list is sorted instead.
    const long long cells = static_cast<long long>(n_) * n_ * n_;
    const long long n_entries = static_cast<long long>(entries.size());
    if (cells <= 8 * n_entries + 4096 || (cells <= 64 * n_entries && cells <= (1LL << 22))) {
      std::vector<int> start(static_cast<size_t>(cells) + 2, 0);
      for (const auto& en : entries) ++start[static_cast<size_t>(en.first) + 2];
      for (size_t c = 2; c < start.size(); ++c) start[c] += start[c - 1];
      arcs_.resize(entries.size());
      for (const auto& en : entries) arcs_[static_cast<size_t>(start[static_cast<size_t>(en.first) + 1]++)] = en.second;
      start.pop_back(); // voxel k's entries are now [start[k], start[k + 1])
      start_ = std::move(start);
    } else {
      std::sort(entries.begin(), entries.end());
      entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
      keys_.reserve(entries.size());
      arcs_.reserve(entries.size());
      for (const auto& [k, i] : entries) keys_.push_back(k), arcs_.push_back(i);
    }
    stamp_.assign(E.size(), -1);
  }

  // Indices of the arcs within angle rho of the unit vector c; with fresh = false, leaves out the arcs
  // found by the previous query.
  void query(const Vector3d& c, double rho, std::vector<int>& out, bool fresh = true) {
    out.clear();
    if (fresh) ++query_;
    const double r = 2 * std::sin(0.5 * std::min(rho, kPi)) + 0.5 * s_;
    const double cos_rho = std::cos(rho), sin_rho = rho >= 0.5 * kPi ? 1.0 : std::sin(rho);
    std::array<int, 3> lo, hi;
    for (int k = 0; k < 3; ++k) lo[static_cast<size_t>(k)] = coord(c[k] - r), hi[static_cast<size_t>(k)] = coord(c[k] + r);
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z) {
          const long long key = (static_cast<long long>(x) * n_ + y) * n_ + z;
          size_t first, last;
          if (!start_.empty()) {
            first = static_cast<size_t>(start_[static_cast<size_t>(key)]);
            last = static_cast<size_t>(start_[static_cast<size_t>(key) + 1]);
          } else {
            first = static_cast<size_t>(std::lower_bound(keys_.begin(), keys_.end(), key) - keys_.begin());
            last = first;
            while (last < keys_.size() && keys_[last] == key) ++last;
          }
          for (size_t e = first; e < last; ++e) {
            const int i = arcs_[e];
            if (stamp_[static_cast<size_t>(i)] == query_) continue;
            stamp_[static_cast<size_t>(i)] = query_;
            if (arc_near(E_[static_cast<size_t>(i)], c, cos_rho, sin_rho)) out.push_back(i);
          }
        }
  }

private:
  // clamp(floor(v), 0, n − 1): for v > 0 truncation is floor, and v ≤ 0 clamps to 0 either way
  // (GCC inlines floor without SSE4.1 as a dozen instructions; this is a cast and two compares).
  int coord(double x) const {
    const double v = (x + 1.0) / s_;
    return v > 0 ? std::min(static_cast<int>(v), n_ - 1) : 0;
  }
  long long voxel(const Vector3d& u) const {
    return (static_cast<long long>(coord(u[0])) * n_ + coord(u[1])) * n_ + coord(u[2]);
  }

  const std::vector<HullEdge>& E_;
  double s_;
  int n_;
  std::vector<long long> keys_; // voxel of each entry (sparse grids only)
  std::vector<int> arcs_;        // arc of each entry
  std::vector<int> start_;       // first entry of each voxel (dense grids only)
  std::vector<long long> stamp_;
  long long query_ = 0;
};

void Search::sweep_all() {
  const auto& E = h_.edges;
  const size_t m = E.size();
  if (m == 0) return;
  // Spacing of the face normals on the unit sphere if they were spread evenly (2E/3 faces). Leaves of
  // an eighth of it meet few arcs, so few pairs are swept; refining further costs cells (cheap: six
  // warm-started support queries each) rather than pair sweeps (measured best on the benchmark's
  // ellipsoids and random polytopes among 1/2, 1/4, 1/8 and 1/16).
  const double typical = std::sqrt(4 * kPi / (2.0 * static_cast<double>(m) / 3.0));
  // Branch and bound over rotations, in Rodrigues coordinates r = tan(angle/2)·axis. The 24 rotations
  // that permute and flip the box axes map every frame into the cube |r_i| ≤ tan(π/8) (the fundamental
  // zone of the cubic group lies inside it), so that cube holds a copy of every box. A cell of
  // half-width h around c moves each axis by at most ρ = 2 asin(√3 h / |(1, c)|) (its quaternions lie
  // within asin(√3 h / |(1, c)|) of the centre's on S³, and a rotation's angle is twice that). Over a
  // cap of radius ρ around the centre axis u_k, the width is at least Δp·u ≥ |Δp| cos(∠(Δp, u_k) + ρ)
  // with Δp the centre's extreme vertices, tightened by cap_width_bound where that does not prune;
  // the objective is increasing in each width, so the cell's bound is the objective of those three.
  // Cells are refined best first (smallest bound first), so that whenever the work budget runs out
  // the smallest bound left is as large as it can be. A cell is dropped when its bound is no better
  // than the best box, or within the relative tolerance of it (then its bound is kept as a lower
  // bound of the optimum); for the volume, survivors become leaves once ρ ≤ rho_leaf, and their edge
  // pairs are swept exactly. For area and edge sum (no O'Rourke theorem) cells are refined until the
  // tolerance prunes them. Cell centres are boxes too and tighten the best.
  const double zone = 0.41422; // > tan(π/8) = 0.4142136
  const bool pairs_exact = o_ == Objective::Volume;
  const double rho_leaf = pairs_exact ? std::clamp(0.125 * typical, 1e-4, 0.2) : 0.0;
  struct Cell {
    Vector3d c;
    double h = 0, lb = 0, rho = 0;
    long long id = 0;
    int depth = 0;
    std::array<int, 6> warm{};
  };
  long long next_id = 0;
  auto evaluate = [&](Cell& cell) {
    ++cells;
    ++work;
    cell.id = next_id++;
    const Matrix3d R = Eigen::Quaterniond(1.0, cell.c[0], cell.c[1], cell.c[2]).normalized().toRotationMatrix();
    // ρ = 2 asin x: cos ρ = 1 − 2x², sin ρ = 2x√(1 − x²).
    const double x = std::min(1.0, std::sqrt(3.0) * cell.h / std::sqrt(1 + cell.c.squaredNorm()) * (1 + 1e-12) + 1e-15);
    cell.rho = 2 * std::asin(x);
    const double cos_rho = 1 - 2 * x * x, sin_rho = 2 * x * std::sqrt(1 - x * x);
    Vector3d w, lbw;
    for (int k = 0; k < 3; ++k) {
      const Vector3d u = R.col(k);
      int& hi = cell.warm[static_cast<size_t>(2 * k)];
      int& lo = cell.warm[static_cast<size_t>(2 * k + 1)];
      hi = support(h_, u, hi);
      lo = support(h_, -u, lo);
      const Vector3d dp = h_.p[static_cast<size_t>(hi)] - h_.p[static_cast<size_t>(lo)];
      w[k] = dp.dot(u);
      // |Δp| cos(α + ρ) = (Δp·u) cos ρ − |Δp − (Δp·u)u| sin ρ (negative when the cap reaches Δp^⊥).
      const double perp = std::sqrt(std::max(0.0, dp.squaredNorm() - w[k] * w[k]));
      lbw[k] = std::max(0.0, w[k] * cos_rho - perp * sin_rho);
    }
    if (objective(o_, w[0], w[1], w[2]) < best_.value) consider(R);
    if (objective(o_, lbw[0], lbw[1], lbw[2]) < best_.value)
      for (int k = 0; k < 3; ++k)
        lbw[k] = std::max(lbw[k], cap_width_bound(h_, R.col(k), cell.warm[static_cast<size_t>(2 * k)],
                                                  cell.warm[static_cast<size_t>(2 * k + 1)], cos_rho, sin_rho));
    // Rounding slack: the bound's few dozen operations err by far less than 1e-12 relative.
    cell.lb = objective(o_, lbw[0], lbw[1], lbw[2]) * (1 - 1e-12);
  };
  // Whether a cell can be dropped: its bound is no better than the best box, or within the tolerance
  // of it (then the bound is kept in lower_). A cell that can no longer be refined meaningfully
  // (ρ below 1e-13 rad, only for area and edge sum) is dropped with its bound kept too.
  auto settled = [&](const Cell& cell) {
    if (cell.lb >= best_.value) return true;
    if (cell.lb >= best_.value * (1 - tol_) || (!pairs_exact && cell.rho < 1e-13)) {
      lower_ = std::min(lower_, cell.lb);
      return true;
    }
    return false;
  };
  auto later = [](const Cell& a, const Cell& b) { return a.lb != b.lb ? a.lb > b.lb : a.id > b.id; };
  std::vector<Cell> heap, leaves;
  std::vector<char> polished(64, 0);
  auto file = [&](const Cell& cell) {
    if (settled(cell)) return;
    if (cell.rho <= rho_leaf) {
      leaves.push_back(cell);
    } else {
      heap.push_back(cell);
      std::push_heap(heap.begin(), heap.end(), later);
    }
  };
  {
    constexpr int G = 8;
    const double h0 = zone / G;
    std::vector<Cell> first;
    // Each cell's supports start from the previous cell's (its neighbour in the grid), not from the
    // same vertex for all 512: on a 10k-vertex hull that saves climbing across the hull each time.
    std::array<int, 6> chain = warm_;
    for (int i = 0; i < G; ++i)
      for (int j = 0; j < G; ++j)
        for (int k = 0; k < G; ++k) {
          Cell cell;
          cell.c = Vector3d(-zone + (2 * i + 1) * h0, -zone + (2 * j + 1) * h0, -zone + (2 * k + 1) * h0);
          cell.h = h0;
          cell.warm = chain;
          evaluate(cell);
          chain = cell.warm;
          first.push_back(cell);
        }
    polish(0.5 * first.front().rho, 1e-4 * first.front().rho);
    polished[0] = 1;
    for (const Cell& cell : first) file(cell);
  }
  std::array<Cell, 8> kids;
  while (!heap.empty()) {
    if (budget_ > 0 && work >= budget_) {
      exhausted_ = true;
      break;
    }
    std::pop_heap(heap.begin(), heap.end(), later);
    const Cell cell = heap.back();
    heap.pop_back();
    if (settled(cell)) continue;
    const double before = best_.value;
    const double h2 = 0.5 * cell.h;
    for (int q = 0; q < 8; ++q) {
      Cell& kid = kids[static_cast<size_t>(q)];
      kid.c = cell.c + h2 * Vector3d(q & 1 ? 1 : -1, q & 2 ? 1 : -1, q & 4 ? 1 : -1);
      kid.h = h2;
      kid.depth = cell.depth + 1;
      kid.warm = cell.warm;
      evaluate(kid);
    }
    // One pattern search per depth, at the first improvement found there (as often as the
    // level-by-level search did): a good best early makes the pruning effective.
    const size_t d = static_cast<size_t>(std::min(63, cell.depth + 1));
    if (best_.value < before && !polished[d]) {
      polished[d] = 1;
      polish(0.5 * kids[0].rho, 1e-4 * kids[0].rho);
    }
    for (const Cell& kid : kids) file(kid);
  }
  if (exhausted_) {
    for (const Cell& cell : heap)
      if (!settled(cell)) lower_ = std::min(lower_, cell.lb);
    for (const Cell& leaf : leaves)
      if (!settled(leaf)) lower_ = std::min(lower_, leaf.lb);
    return;
  }
  // Every edge pair that can hold a box of a surviving leaf: e1's arc within ρ of one centre axis and
  // e2's within ρ of another.
  ArcIndex index(E, std::max(typical, 1e-3));
  // Each pair keeps the range of e1's parameter t over which u1(t) lies in a cap it was found near:
  // a box of the family outside every such range lies in no surviving leaf.
  struct Want {
    long long key;
    double tl, tr;
  };
  std::vector<Want> want;
  std::array<std::vector<int>, 3> near;
  std::array<std::vector<std::pair<double, double>>, 3> near_range;
  std::vector<int> other;
  for (const Cell& leaf : leaves) {
    if (settled(leaf)) continue;
    ++leaf_cells;
    const Matrix3d R = Eigen::Quaterniond(1.0, leaf.c[0], leaf.c[1], leaf.c[2]).normalized().toRotationMatrix();
    const double rho =
        2 * std::asin(std::min(1.0, std::sqrt(3.0) * leaf.h / std::sqrt(1 + leaf.c.squaredNorm()))) * (1 + 1e-12) + 1e-15;
    const double cos_rho = std::cos(rho);
    // A box axis stands for both of its faces: arcs near u_k and near −u_k.
    for (int k = 0; k < 3; ++k) {
      auto& l = near[static_cast<size_t>(k)];
      index.query(R.col(k), rho, l);
      index.query(-R.col(k), rho, other, false);
      l.insert(l.end(), other.begin(), other.end());
    }
    // t with u1(t)·(±u) ≥ cos ρ: |(A, B)| cos(t − φ) ≥ cos ρ, A = u·n0, B = u·t0.
    auto range = [&](const HullEdge& e, const Vector3d& u, double& lo, double& hi) {
      const double A = u.dot(e.n0), B = u.dot(e.t0), r = std::hypot(A, B);
      if (r < cos_rho) return;
      for (const double sg : {1.0, -1.0}) {
        const double phi = std::atan2(sg * B, sg * A);
        const double delta = std::acos(std::min(1.0, cos_rho / r)) + 1e-9;
        double t0 = phi - delta, t1 = phi + delta;
        while (t1 < 0) t0 += 2 * kPi, t1 += 2 * kPi;
        while (t0 > e.theta) t0 -= 2 * kPi, t1 -= 2 * kPi;
        if (t1 < 0 || t0 > e.theta) continue;
        lo = std::min(lo, std::max(0.0, t0));
        hi = std::max(hi, std::min(e.theta, t1));
      }
    };
    // A pair's range depends only on its first edge and that edge's axis: computed once per arc
    // and axis, not once per pair.
    for (int k = 0; k < 3; ++k) {
      auto& r = near_range[static_cast<size_t>(k)];
      r.clear();
      for (int a : near[static_cast<size_t>(k)]) {
        double lo = kInf, hi = -kInf;
        range(E[static_cast<size_t>(a)], R.col(k), lo, hi);
        if (lo > hi) lo = 0, hi = E[static_cast<size_t>(a)].theta; // rounding: keep the whole arc
        r.emplace_back(lo, hi);
      }
    }
    for (int k = 0; k < 3; ++k)
      for (int j = k + 1; j < 3; ++j) {
        const auto& nk = near[static_cast<size_t>(k)];
        const auto& nj = near[static_cast<size_t>(j)];
        for (size_t x = 0; x < nk.size(); ++x)
          for (size_t y = 0; y < nj.size(); ++y) {
            const int a = nk[x], b = nj[y];
            if (a == b) continue;
            const int i1 = std::min(a, b), i2 = std::max(a, b);
            const auto& [lo, hi] = a < b ? near_range[static_cast<size_t>(k)][x] : near_range[static_cast<size_t>(j)][y];
            want.push_back({static_cast<long long>(i1) * static_cast<long long>(m) + i2, lo, hi});
          }
      }
  }
  // One entry per pair, in key order, with the union of its ranges. On small hulls the leaves are
  // wide and name the same pairs many times: a table over all m² keys is cheaper than sorting.
  std::vector<Want> keys;
  const long long mm = static_cast<long long>(m) * static_cast<long long>(m);
  if (mm <= 4 * static_cast<long long>(want.size()) + 4096) {
    std::vector<std::pair<double, double>> table(static_cast<size_t>(mm), {kInf, -kInf});
    for (const Want& w : want) {
      auto& [tl, tr] = table[static_cast<size_t>(w.key)];
      tl = std::min(tl, w.tl);
      tr = std::max(tr, w.tr);
    }
    for (long long k = 0; k < mm; ++k)
      if (const auto& [tl, tr] = table[static_cast<size_t>(k)]; tl != kInf) keys.push_back({k, tl, tr});
  } else {
    std::sort(want.begin(), want.end(), [](const Want& x, const Want& y) { return x.key < y.key; });
    for (const Want& w : want) {
      if (!keys.empty() && keys.back().key == w.key) {
        keys.back().tl = std::min(keys.back().tl, w.tl);
        keys.back().tr = std::max(keys.back().tr, w.tr);
      } else {
        keys.push_back(w);
      }
    }
  }
  std::vector<std::pair<double, double>> intervals;
  for (const Want& w : keys) {
    if (budget_ > 0 && work >= budget_) {
      // The pairs are shared between leaves, so which leaves are settled is not tracked: all of
      // them keep their bounds.
      exhausted_ = true;
      for (const Cell& leaf : leaves)
        if (leaf.lb < best_.value) lower_ = std::min(lower_, leaf.lb);
      return;
    }
    const HullEdge& e1 = E[static_cast<size_t>(w.key / static_cast<long long>(m))];
    const HullEdge& e2 = E[static_cast<size_t>(w.key % static_cast<long long>(m))];
    intervals.clear();
    family_intervals(e1, e2, intervals);
    for (const auto& [tl, tr] : intervals) {
      const double a = std::max(tl, w.tl), b = std::min(tr, w.tr);
      if (b > a) sweep_pair(e1, e2, a, b);
    }
  }
}

// `seeds` are frames tried before the search; `late_seeds` (may be empty) gives frames tried only when
// the search did not prove its box optimal (so costly seeds are not computed when they cannot win).
Obb best_box(const Vertices& V, Objective o, const std::vector<Matrix3d>& seeds,
             const std::function<std::vector<Matrix3d>()>& late_seeds, const ObbOptions& options,
             const ConvexHull* shared_hull) {
  if (!(options.relative_tolerance >= 0 && options.relative_tolerance < 1))
    throw InvalidInputError("oriented_bounding_box: relative_tolerance must be in [0, 1), got " +
                            std::to_string(options.relative_tolerance));
  if (options.work_budget < 0)
    throw InvalidInputError("oriented_bounding_box: work_budget must be ≥ 0 (0 = unlimited), got " +
                            std::to_string(options.work_budget));
  const Hull h = build_hull(V, shared_hull);
  // Area and edge sum are settled by the tolerance alone: it must be above the bounds' rounding.
  const double tol = o == Objective::Volume ? options.relative_tolerance : std::max(options.relative_tolerance, 1e-10);
  Search s(h, o, tol, options.work_budget);
  for (const auto& A : seeds) s.consider(A);
  s.consider(h.pca_axes);
  s.polish(0.1, 1e-3); // a good first bound makes the pruning effective
  s.sweep_all();
  if (late_seeds && !s.proven())
    for (const auto& A : late_seeds()) s.consider(A);
  if (o != Objective::Volume) s.polish(); // O'Rourke's theorem is about volume: make sure of a local minimum
  Obb box = box_in_frame(V, s.best().axes);
  box.method = options.method;
  // The objective of the box as box_in_frame measured it (from the original points, which differ
  // from the hull's centred copies by rounding), against the search's proven bound.
  const double value = objective(o, box.extents[0], box.extents[1], box.extents[2]);
  if (s.proven()) {
    box.lower_bound = value;
    box.optimality_gap = 0;
  } else {
    box.lower_bound = std::min(s.lower_bound(), value);
    box.optimality_gap = value > 0 ? std::max(0.0, (value - box.lower_bound) / value) : 0.0;
  }
  return box;
}

} // namespace

std::string to_string(ObbMethod m) {
  switch (m) {
  case ObbMethod::Aabb: return "aabb";
  case ObbMethod::Pca: return "pca";
  case ObbMethod::Inertia: return "inertia";
  case ObbMethod::Cgal: return "cgal";
  case ObbMethod::MinVolume: return "min_volume";
  case ObbMethod::MinArea: return "min_area";
  case ObbMethod::MinEdgeSum: return "min_edge_sum";
  }
  return "unknown";
}

ObbMethod obb_method_from_string(const std::string& name) {
  for (const ObbMethod m : {ObbMethod::Aabb, ObbMethod::Pca, ObbMethod::Inertia, ObbMethod::Cgal,
                            ObbMethod::MinVolume, ObbMethod::MinArea, ObbMethod::MinEdgeSum})
    if (to_string(m) == name) return m;
  throw InvalidInputError("unknown OBB method '" + name +
                          "' (known: aabb, pca, inertia, cgal, min_volume, min_area, min_edge_sum)");
}

Obb box_in_frame(const Vertices& points, const Eigen::Matrix3d& axes) {
  if (points.rows() == 0) throw InvalidInputError("box_in_frame: no points");
  if (!axes.allFinite() || !(axes.transpose() * axes).isApprox(Matrix3d::Identity(), 1e-9))
    throw InvalidInputError("box_in_frame: the columns of axes are not orthonormal");
  // Project relative to the first point so that far-away inputs keep their digits.
  const Vector3d o = points.row(0).transpose();
  Vector3d lo = Vector3d::Constant(kInf), hi = Vector3d::Constant(-kInf);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Vector3d q = axes.transpose() * (points.row(i).transpose() - o);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const Vector3d w = hi - lo;
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return w[a] < w[b]; });
  Obb box;
  Matrix3d A;
  for (int k = 0; k < 3; ++k) {
    A.col(k) = axes.col(order[static_cast<size_t>(k)]);
    box.extents[k] = w[order[static_cast<size_t>(k)]];
  }
  box.axes = canonical_axes(A);
  box.center = o + axes * (0.5 * (lo + hi));
  box.volume = box.extents.prod();
  box.surface_area = 2.0 * (box.extents[0] * box.extents[1] + box.extents[1] * box.extents[2] +
                            box.extents[2] * box.extents[0]);
  return box;
}

Obb oriented_bounding_box(const Mesh& mesh, const ObbOptions& options) {
  return internal::oriented_bounding_box(mesh, options, {});
}

Obb internal::oriented_bounding_box(const Mesh& mesh, const ObbOptions& options, const SharedPieces& shared) {
  const auto principal_axes = [&] { return (shared.mass ? *shared.mass : mass_properties(mesh)).principal_axes; };
  const std::string name = to_string(options.method);
  check_points(mesh.V, name.c_str());
  Obb box;
  switch (options.method) {
  case ObbMethod::Aabb: box = box_in_frame(mesh.V, Matrix3d::Identity()); break;
  case ObbMethod::Pca: box = box_in_frame(mesh.V, surface_pca_axes(mesh)); break;
  case ObbMethod::Inertia: box = box_in_frame(mesh.V, principal_axes()); break;
  case ObbMethod::Cgal: box = box_in_frame(mesh.V, internal::cgal_obb_axes(mesh.V, options.seed)); break;
  case ObbMethod::MinVolume:
  case ObbMethod::MinArea:
  case ObbMethod::MinEdgeSum: {
    const Objective o = options.method == ObbMethod::MinVolume ? Objective::Volume
                        : options.method == ObbMethod::MinArea ? Objective::Area
                                                                : Objective::EdgeSum;
    // The other methods' frames seed the search, so the result is never worse than theirs. A proven
    // minimum volume cannot be beaten by them, so for the volume they are computed only when the
    // search stops short of a proof (their surface and mass integrals cost more than the whole search
    // on a large scanned mesh with a small hull: 0.06 s of 0.11 s on stone_flake_1.ply).
    auto mesh_frames = [&mesh, &principal_axes] {
      std::vector<Matrix3d> frames;
      if (mesh.F.rows() > 0) {
        try {
          frames.push_back(surface_pca_axes(mesh));
          frames.push_back(principal_axes());
        } catch (const Error&) {
          // open or degenerate surfaces: the hull alone decides
        }
      }
      return frames;
    };
    std::vector<Matrix3d> seeds{Matrix3d::Identity()};
    std::function<std::vector<Matrix3d>()> late;
    if (o == Objective::Volume) {
      late = mesh_frames;
    } else {
      const auto frames = mesh_frames();
      seeds.insert(seeds.end(), frames.begin(), frames.end());
    }
    box = best_box(mesh.V, o, seeds, late, options, shared.hull);
    return box;
  }
  }
  box.method = options.method;
  return box;
}

} // namespace grainshape
