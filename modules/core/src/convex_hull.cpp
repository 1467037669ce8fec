// Convex hull with exact predicates (CGAL's Epick orientation test; no coordinate is ever rounded:
// hull vertices are input points): our quickhull, with CGAL::convex_hull_3 as a safety net and an
// option. validation/ charts the cost against Epeck and both algorithms.
#include "grainshape/core/convex_hull.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/support/huge_page_allocator.h"
#include "internal/topology.h"
#include "internal/validate.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <string>
#include <tuple>
#include <vector>

namespace grainshape {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// The input points as CGAL points, made on access (the hull of a large mesh then needs no copy of them).
class PointView {
public:
  explicit PointView(const Vertices& V) : V_(&V) {}
  Point operator[](size_t i) const {
    const auto r = static_cast<Eigen::Index>(i);
    return {(*V_)(r, 0), (*V_)(r, 1), (*V_)(r, 2)};
  }
  [[nodiscard]] size_t size() const { return static_cast<size_t>(V_->rows()); }

private:
  const Vertices* V_;
};

// True when the points span 3-D (exact orientation test).
bool spans_3d(const PointView& P) {
  if (P.size() < 4) return false;
  const Point a = P[0];
  size_t i = 1;
  while (i < P.size() && P[i] == a) ++i;
  if (i == P.size()) return false;
  const Point b = P[i];
  size_t j = i + 1;
  while (j < P.size() && CGAL::collinear(a, b, P[j])) ++j;
  if (j == P.size()) return false;
  const Point c = P[j];
  for (size_t k = j + 1; k < P.size(); ++k)
    if (CGAL::orientation(a, b, c, P[k]) != CGAL::COPLANAR) return true;
  return false;
}

// Quickhull (Barber, Dobkin & Huhdanpaa 1996, "The Quickhull algorithm for convex hulls", ACM TOMS
// 22(4)) with every visibility decision exact (side(): a floating-point filter, then CGAL's exact
// orientation predicate); only the choice of the next point (the farthest of a facet's outside set)
// uses floating point, which cannot make the result wrong. A facet coplanar with the new point p is
// replaced like a visible one: the replaced region is then the facets whose closed upper half-space
// holds p, which around every vertex v is a contiguous fan (the sign of n·(p − v) over v's normal
// cone), so the horizon is one simple cycle and no cone facet is degenerate (p lies strictly below
// the kept facet of each horizon edge). Points on the boundary of the current hull are dropped: they
// are convex combinations of its vertices, never extreme. run() returns false only if the
// horizon is not a simple cycle (which exact predicates rule out; the caller then runs
// CGAL::convex_hull_3).
class Quickhull {
public:
  explicit Quickhull(const PointView& P) : P_(P) {}

  /// Hull facets as outward triangles of indices into P; false when no initial tetrahedron exists or
  /// a horizon is not a simple cycle (the caller then runs CGAL::convex_hull_3).
  bool run(internal::HugeVector<std::array<int, 3>>& out) {
    if (!initial_simplex()) return false;
    // Facets with large outside sets first, largest first (the size is fixed when a facet is made):
    // that discards interior points early; the rest last in, first out, which keeps the work local.
    constexpr int large = 32;
    std::priority_queue<std::pair<int, int>> big;
    std::vector<int> small;
    const auto schedule = [&](int f) {
      const int count = F_[f].count;
      if (count >= large)
        big.emplace(count, f);
      else
        small.push_back(f);
    };
    for (int f = 0; f < 4; ++f)
      if (F_[f].count > 0) schedule(f);
    std::vector<int> visible, new_faces;
    std::vector<std::pair<int, int>> horizon; // (visible face, edge slot)
    std::vector<int> start_at(P_.size(), -1), end_at(P_.size(), -1);
    int stamp = 0;
    std::vector<int> seen; // per face: stamp when visible (+) or invisible (−) this round
    while (!big.empty() || !small.empty()) {
      int f0;
      if (!big.empty()) {
        f0 = big.top().second;
        big.pop();
      } else {
        f0 = small.back();
        small.pop_back();
      }
      if (!F_[f0].alive || F_[f0].count == 0) continue;
      const Outside p = nodes_[static_cast<size_t>(F_[f0].far)];
      ++stamp;
      seen.resize(F_.size(), 0);
      visible.assign(1, f0);
      seen[f0] = stamp;
      horizon.clear();
      for (size_t i = 0; i < visible.size(); ++i) {
        const int vf = visible[i];
        for (int k = 0; k < 3; ++k) {
          const int g = F_[vf].nb[k];
          if (seen[g] == stamp) continue;
          if (seen[g] != -stamp) {
            if (side(g, p) != CGAL::NEGATIVE) { // coplanar facets are replaced too
              seen[g] = stamp;
              visible.push_back(g);
              continue;
            }
            seen[g] = -stamp;
          }
          horizon.emplace_back(vf, k);
        }
      }
      // Cone of new facets from p over the horizon (a simple cycle: checked).
      new_faces.clear();
      for (const auto& [vf, k] : horizon) {
        const int a = F_[vf].v[k], b = F_[vf].v[(k + 1) % 3], g = F_[vf].nb[k];
        if (start_at[a] >= 0) return false;
        const int nf = add_face(a, b, p.i);
        F_[nf].nb[0] = g;
        int slot = 0;
        while (slot < 3 && F_[g].nb[slot] != vf) ++slot;
        if (slot == 3) return false;
        F_[g].nb[slot] = nf;
        start_at[a] = nf;
        end_at[b] = nf;
        new_faces.push_back(nf);
      }
      for (int nf : new_faces) {
        const int a = F_[nf].v[0], b = F_[nf].v[1];
        if (start_at[b] < 0 || end_at[a] < 0) return false;
        F_[nf].nb[1] = start_at[b];
        F_[nf].nb[2] = end_at[a];
      }
      for (int nf : new_faces) start_at[F_[nf].v[0]] = end_at[F_[nf].v[1]] = -1;
      // Outside points of the removed facets can only be above the new ones (the cone from p over
      // the old hull contains every point above a visible facet that the new hull does not).
      for (int vf : visible) {
        F_[vf].alive = false;
        for (int k = F_[vf].head; k >= 0; k = nodes_[static_cast<size_t>(k)].next) {
          const Outside q = nodes_[static_cast<size_t>(k)]; // push() may move nodes_
          if (q.i != p.i)
            for (int nf : new_faces)
              if (double d; side(nf, q, d) == CGAL::POSITIVE) {
                push(nf, q, d);
                break;
              }
        }
        release(F_[vf]);
      }
      free_.insert(free_.end(), visible.begin(), visible.end()); // reused from the next round on
      for (int nf : new_faces)
        if (F_[nf].count > 0) schedule(nf);
    }
    out.clear();
    for (const Face& f : F_)
      if (f.alive) out.push_back(f.v);
    return true;
  }

private:
  struct Outside {
    double x, y, z;
    int i;         ///< index into P
    int next = -1; ///< in nodes_: the next point of the same outside set (in the padding of the above)
  };
  struct Face {
    std::array<int, 3> v{};  ///< outward: (v1 − v0) × (v2 − v0) points out of the hull
    std::array<int, 3> nb{}; ///< nb[k]: the facet across edge (v[k], v[k+1])
    double n[3] = {0, 0, 0}; ///< that cross product in floating point
    float m[3] = {0, 0, 0};  ///< its error bound's weights (see side()), rounded up to float
    int head = -1, tail = -1, count = 0; ///< its outside set: a list in nodes_, in insertion order
    int far = -1;                        ///< the farthest point of the outside set (its node)
    double far_d = 0;
    bool alive = true;
  };

  // Exact side of q relative to facet f (POSITIVE: above). The facet's cross product n = u × w
  // (u = B − A, w = C − A) and r = Q − A are evaluated in double: each difference is correctly rounded
  // (relative error ≤ ε = 2⁻⁵³), so |fl(n·r) − n·r| ≤ 8.1 ε Σ M_i |r_i| with M_x = |u_y w_z| + |u_z w_y|
  // etc. (a forward error analysis of the 3×3 determinant, as for Shewchuk's 1997 orient3d filter,
  // Discrete Comput. Geom. 18:305–363, and CGAL's static filters). Outside twice that bound the sign
  // is certain; inside it (or on underflow, overflow, NaN) CGAL's exact predicate decides. d receives
  // fl(n·r), a distance scaled by |n|, for the farthest point.
  CGAL::Orientation side(int f, const Outside& q, double& d) const {
    const Face& face = F_[f];
    const Point a = P_[static_cast<size_t>(face.v[0])];
    const double rx = q.x - a.x(), ry = q.y - a.y(), rz = q.z - a.z();
    d = face.n[0] * rx + face.n[1] * ry + face.n[2] * rz;
    const double bound = 2e-15 * (face.m[0] * std::abs(rx) + face.m[1] * std::abs(ry) + face.m[2] * std::abs(rz));
    if (bound > 1e-280 && bound < 1e280) {
      if (d > bound) return CGAL::POSITIVE;
      if (d < -bound) return CGAL::NEGATIVE;
    }
    const auto& v = face.v;
    return CGAL::orientation(P_[v[0]], P_[v[1]], P_[v[2]], P_[static_cast<size_t>(q.i)]);
  }
  CGAL::Orientation side(int f, const Outside& q) const {
    double d;
    return side(f, q, d);
  }
  Outside outside(int i) const {
    const Point Q = P_[static_cast<size_t>(i)];
    return {Q.x(), Q.y(), Q.z(), i};
  }

  int add_face(int a, int b, int c) {
    const int index = free_.empty() ? static_cast<int>(F_.size()) : free_.back();
    if (index == static_cast<int>(F_.size()))
      F_.emplace_back();
    else
      free_.pop_back();
    Face& f = F_[static_cast<size_t>(index)];
    f.v = {a, b, c};
    const Point A = P_[static_cast<size_t>(a)], B = P_[static_cast<size_t>(b)], C = P_[static_cast<size_t>(c)];
    const double ux = B.x() - A.x(), uy = B.y() - A.y(), uz = B.z() - A.z();
    const double wx = C.x() - A.x(), wy = C.y() - A.y(), wz = C.z() - A.z();
    f.n[0] = uy * wz - uz * wy;
    f.n[1] = uz * wx - ux * wz;
    f.n[2] = ux * wy - uy * wx;
    const double m[3] = {std::abs(uy * wz) + std::abs(uz * wy), std::abs(uz * wx) + std::abs(ux * wz),
                         std::abs(ux * wy) + std::abs(uy * wx)};
    for (int k = 0; k < 3; ++k) { // a larger bound only sends more tests to the exact predicate
      f.m[k] = static_cast<float>(m[k]);
      if (static_cast<double>(f.m[k]) < m[k]) f.m[k] = std::nextafter(f.m[k], INFINITY);
    }
    f.head = f.tail = -1;
    f.count = 0;
    f.far = -1;
    f.far_d = 0;
    f.alive = true;
    return index;
  }

  void push(int f, const Outside& q, double d) {
    int node = free_node_;
    if (node >= 0) {
      free_node_ = nodes_[static_cast<size_t>(node)].next;
      nodes_[static_cast<size_t>(node)] = q;
      nodes_[static_cast<size_t>(node)].next = -1;
    } else {
      node = static_cast<int>(nodes_.size());
      nodes_.push_back(q);
      nodes_.back().next = -1;
    }
    Face& face = F_[f];
    if (face.count == 0 || d > face.far_d) {
      face.far = node;
      face.far_d = d;
    }
    (face.tail >= 0 ? nodes_[static_cast<size_t>(face.tail)].next : face.head) = node;
    face.tail = node;
    ++face.count;
  }

  // Returns the face's outside set to the free list.
  void release(Face& face) {
    if (face.head < 0) return;
    nodes_[static_cast<size_t>(face.tail)].next = free_node_;
    free_node_ = face.head;
    face.head = face.tail = -1;
    face.count = 0;
  }

  double dist2(int i, int j) const { return CGAL::to_double(CGAL::squared_distance(P_[i], P_[j])); }

  bool initial_simplex() {
    const int n = static_cast<int>(P_.size());
    // A hull of h ≤ n vertices has 2h − 4 facets; about as many again are made and freed on the way
    // (their slots are reused).
    // Reserved address space costs no memory until used: room for the largest hull of n points (2n − 4
    // facets) and a round's new facets, so that F_ never regrows (a copy of the whole array each time).
    F_.reserve(2 * static_cast<size_t>(n) + 1024);
    nodes_.reserve(static_cast<size_t>(n));
    // Extremes along the axes; the farthest pair of them, the point farthest from their line, the
    // point farthest from the plane of those three.
    int ext[6] = {0, 0, 0, 0, 0, 0};
    for (int i = 1; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        if (P_[i][k] < P_[ext[2 * k]][k]) ext[2 * k] = i;
        if (P_[i][k] > P_[ext[2 * k + 1]][k]) ext[2 * k + 1] = i;
      }
    int i0 = ext[0], i1 = ext[1];
    double best = -1;
    for (int a = 0; a < 6; ++a)
      for (int b = a + 1; b < 6; ++b)
        if (const double d = dist2(ext[a], ext[b]); d > best) {
          best = d;
          i0 = ext[a];
          i1 = ext[b];
        }
    const Eigen::Vector3d A(P_[i0].x(), P_[i0].y(), P_[i0].z());
    const Eigen::Vector3d u = Eigen::Vector3d(P_[i1].x(), P_[i1].y(), P_[i1].z()) - A;
    int i2 = -1;
    best = -1;
    for (int i = 0; i < n; ++i) {
      const double d = (Eigen::Vector3d(P_[i].x(), P_[i].y(), P_[i].z()) - A).cross(u).squaredNorm();
      if (d > best) {
        best = d;
        i2 = i;
      }
    }
    if (i2 < 0 || CGAL::collinear(P_[i0], P_[i1], P_[i2])) { // nearly collinear data: decide exactly
      i2 = 0;
      while (i2 < n && CGAL::collinear(P_[i0], P_[i1], P_[i2])) ++i2;
      if (i2 == n) return false;
    }
    const Eigen::Vector3d nrm = u.cross(Eigen::Vector3d(P_[i2].x(), P_[i2].y(), P_[i2].z()) - A);
    int i3 = -1;
    best = -1;
    for (int i = 0; i < n; ++i) {
      const double d = std::abs(nrm.dot(Eigen::Vector3d(P_[i].x(), P_[i].y(), P_[i].z()) - A));
      if (d > best) {
        best = d;
        i3 = i;
      }
    }
    CGAL::Orientation o = CGAL::orientation(P_[i0], P_[i1], P_[i2], P_[i3]);
    if (o == CGAL::ZERO) { // nearly coplanar data: decide exactly
      for (i3 = 0; i3 < n && o == CGAL::ZERO; ++i3) o = CGAL::orientation(P_[i0], P_[i1], P_[i2], P_[i3]);
      if (o == CGAL::ZERO) return false;
      --i3;
    }
    if (o == CGAL::POSITIVE) std::swap(i1, i2); // i3 must lie below facet (i0, i1, i2)
    const int t[4] = {i0, i1, i2, i3};
    add_face(t[0], t[1], t[2]);
    add_face(t[0], t[3], t[1]);
    add_face(t[1], t[3], t[2]);
    add_face(t[2], t[3], t[0]);
    for (int f = 0; f < 4; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = F_[f].v[k], b = F_[f].v[(k + 1) % 3];
        for (int g = 0; g < 4; ++g)
          for (int m = 0; m < 3; ++m)
            if (F_[g].v[m] == b && F_[g].v[(m + 1) % 3] == a) F_[f].nb[k] = g;
      }
    for (int f = 0; f < 4; ++f) {
      const int opposite = t[0] + t[1] + t[2] + t[3] - F_[f].v[0] - F_[f].v[1] - F_[f].v[2];
      if (side(f, outside(opposite)) != CGAL::NEGATIVE) return false; // cannot happen: orientation checked above
    }
    for (int q = 0; q < n; ++q) {
      if (q == i0 || q == i1 || q == i2 || q == i3) continue;
      const Outside o = outside(q);
      for (int f = 0; f < 4; ++f)
        if (double d; side(f, o, d) == CGAL::POSITIVE) {
          push(f, o, d);
          break;
        }
    }
    return true;
  }

  PointView P_;
  // Faces are plain data. Their outside sets (the points strictly above, with their coordinates) are
  // lists in one pool of nodes: a point is in one set at a time, so the pool stays near n nodes (per-face
  // vectors kept every capacity they ever reached, several times n in all on large hulls).
  internal::HugeVector<Face> F_;
  internal::HugeVector<Outside> nodes_;
  int free_node_ = -1;
  std::vector<int> free_; // removed facets, their slots to reuse
};

// Canonical hull from points and outward triangles indexing them (unused points ignored): vertices in
// lexicographic order, each face rotated to start at its smallest index (orientation kept), faces sorted.
template <class Points>
ConvexHull canonical_hull(const Points& P, internal::HugeVector<std::array<int, 3>> faces) {
  std::vector<int> used;
  {
    std::vector<char> is_used(P.size(), 0);
    for (const auto& t : faces)
      for (int v : t) is_used[static_cast<size_t>(v)] = 1;
    for (size_t i = 0; i < P.size(); ++i)
      if (is_used[i]) used.push_back(static_cast<int>(i));
  }
  std::sort(used.begin(), used.end(), [&](int a, int b) {
    return std::make_tuple(P[a].x(), P[a].y(), P[a].z()) < std::make_tuple(P[b].x(), P[b].y(), P[b].z());
  });
  ConvexHull hull;
  hull.mesh.V.resize(static_cast<Eigen::Index>(used.size()), 3);
  std::vector<int> rank(P.size(), -1);
  for (size_t r = 0; r < used.size(); ++r) {
    rank[static_cast<size_t>(used[r])] = static_cast<int>(r);
    const Point p = P[static_cast<size_t>(used[r])];
    hull.mesh.V.row(static_cast<Eigen::Index>(r)) << p.x(), p.y(), p.z();
  }
  for (auto& t : faces) {
    for (int& v : t) v = rank[static_cast<size_t>(v)];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end()); // keeps the orientation
  }
  std::sort(faces.begin(), faces.end());
  hull.mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) hull.mesh.F(static_cast<Eigen::Index>(f), k) = faces[f][k];
  hull.volume = signed_volume(hull.mesh);
  hull.surface_area = surface_area(hull.mesh);
  return hull;
}

ConvexHull cgal_hull(const std::vector<Point>& P) {
  SurfaceMesh sm;
  try {
    CGAL::convex_hull_3(P.begin(), P.end(), sm);
  } catch (const CGAL::Failure_exception& e) {
    throw SolverError(std::string("convex_hull: CGAL failed: ") + e.what());
  }
  std::vector<Point> pts;
  std::vector<int> position(sm.num_vertices() + sm.number_of_removed_vertices(), -1);
  for (auto v : sm.vertices()) {
    position[v.idx()] = static_cast<int>(pts.size());
    pts.push_back(sm.point(v));
  }
  internal::HugeVector<std::array<int, 3>> faces;
  for (auto face : sm.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(face), sm)) {
      if (k < 3) t[k] = position[v.idx()];
      ++k;
    }
    if (k != 3) throw SolverError("convex_hull: CGAL returned a non-triangular facet");
    faces.push_back(t);
  }
  // CGAL's output order depends on internal state that differs between the first and later calls in
  // one process; the canonical form makes the hull a function of the input alone.
  ConvexHull hull = canonical_hull(pts, std::move(faces));
  hull.algorithm = HullAlgorithm::cgal;
  return hull;
}

} // namespace

ConvexHull convex_hull(const Vertices& points, const ConvexHullOptions& options) {
  internal::validate_points(points, "convex_hull");
  if (points.rows() < 4)
    throw InvalidInputError("convex_hull: need at least 4 points, got " + std::to_string(points.rows()));
  const PointView view(points);
  if (!spans_3d(view)) throw InvalidInputError("convex_hull: all points are coplanar (the hull has no volume)");
  if (options.algorithm != HullAlgorithm::cgal) {
    internal::HugeVector<std::array<int, 3>> faces;
    if (Quickhull(view).run(faces)) {
      ConvexHull hull = canonical_hull(view, std::move(faces));
      hull.algorithm = HullAlgorithm::quickhull;
      return hull;
    }
    if (options.algorithm == HullAlgorithm::quickhull)
      throw SolverError("convex_hull: quickhull found its own state inconsistent (please report the input)");
  }
  std::vector<Point> P;
  P.reserve(static_cast<size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) P.emplace_back(points(i, 0), points(i, 1), points(i, 2));
  return cgal_hull(P);
}

ConvexHull convex_hull(const Mesh& mesh, const ConvexHullOptions& options) {
  internal::validate_mesh(mesh, "convex_hull");
  return convex_hull(mesh.V, options);
}

double convexity(const Mesh& mesh) {
  internal::validate_mesh(mesh, "convexity");
  if (!internal::is_closed(mesh.F)) throw TopologyError("convexity: mesh is not closed");
  const double v = signed_volume(mesh);
  const auto hull = convex_hull(mesh.V);
  return v / hull.volume;
}

} // namespace grainshape
