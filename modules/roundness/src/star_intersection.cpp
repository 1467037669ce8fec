#include "grainshape/roundness/star_intersection.h"

#include "internal/mesh_adjacency.h"
#include "internal/star_intersection.h"

#include <grainshape/core/exceptions.h>

#include <Eigen/Geometry>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "grainshape/support/validate_mesh.h"

namespace grainshape {

namespace {

using Vec3 = Eigen::Vector3d;

/// A convex polygon: a triangle clipped by four planes has at most 7 vertices; rounding can make a
/// near-degenerate polygon cross a plane more than twice, which adds at most n/2 + 1 vertices per clip,
/// so 3 → 4 → 6 → 9 → 13 vertices at worst.
struct Polygon {
  std::array<Vec3, 16> p;
  int n = 0;
};

/// Sutherland–Hodgman: the part of `in` where m·x + k ≥ 0. Interpolating along the polygon's own edges
/// keeps the points on the polygon's plane.
void clip(const Polygon& in, const Vec3& m, double k, Polygon& out) {
  out.n = 0;
  if (in.n == 0) return;
  std::array<double, 16> v;
  for (int i = 0; i < in.n; ++i) v[i] = m.dot(in.p[i]) + k;
  for (int i = 0; i < in.n; ++i) {
    const int j = i + 1 == in.n ? 0 : i + 1;
    const double vi = v[i], vj = v[j];
    const Vec3& a = in.p[i];
    const Vec3& b = in.p[j];
    if (vi >= 0) out.p[out.n++] = a;
    if ((vi >= 0) != (vj >= 0)) out.p[out.n++] = a + (vi / (vi - vj)) * (b - a);
  }
}

/// Signed volume of the cone from the origin over a planar polygon (positive when it is counter-clockwise
/// seen from the origin).
double signed_cone_volume(const Polygon& q) {
  double s = 0;
  for (int i = 1; i + 1 < q.n; ++i) s += q.p[0].dot(q.p[i].cross(q.p[i + 1]));
  return s / 6;
}

/// The star-shaped mesh relative to its centre: per face the plane n·x = d (d > 0) and the three planes
/// through the centre that bound its cone (e_i·u ≥ 0 inside), its edge neighbours (for walking) and the
/// faces around each vertex (for visiting every face whose cone meets a given one).
struct Star {
  std::vector<Vec3> q;
  std::vector<std::array<int, 3>> faces;
  std::vector<Vec3> normal;
  std::vector<double> offset;
  std::vector<std::array<Vec3, 3>> edge_normal;
  std::vector<std::array<int, 3>> across; ///< face across edge (q_i, q_{i+1})
  std::vector<int> vertex_faces_begin, vertex_faces;
};

/// Star-shapedness as documented in the header; the mesh relative to `centre` in `s` when it holds.
bool build_star(const Mesh& m, const Eigen::Vector3d& centre, Star& s) {
  const Eigen::Index nv = m.num_vertices(), nf = m.num_faces();
  s.q.resize(static_cast<std::size_t>(nv));
  for (Eigen::Index i = 0; i < nv; ++i) s.q[i] = m.V.row(i).transpose() - centre;
  s.faces.resize(static_cast<std::size_t>(nf));
  s.normal.resize(static_cast<std::size_t>(nf));
  s.offset.resize(static_cast<std::size_t>(nf));
  s.edge_normal.resize(static_cast<std::size_t>(nf));
  s.across.assign(static_cast<std::size_t>(nf), {-1, -1, -1});
  double solid_angle = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    const std::array<int, 3> v = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
    s.faces[fi] = v;
    const Vec3 &a = s.q[v[0]], &b = s.q[v[1]], &c = s.q[v[2]];
    const double det = a.dot(b.cross(c));
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    if (!(det > 1e-12 * la * lb * lc)) return false;
    // Van Oosterom & Strackee 1983: tan(Ω/2) = det / (|a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|).
    solid_angle += 2 * std::atan2(det, la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
    s.normal[fi] = (b - a).cross(c - a);
    s.offset[fi] = s.normal[fi].dot(a);
    if (!(s.offset[fi] > 0)) return false;
    for (int k = 0; k < 3; ++k) s.edge_normal[fi][k] = s.q[v[k]].cross(s.q[v[(k + 1) % 3]]);
  }
  if (!(std::abs(solid_angle / (4 * std::numbers::pi) - 1) < 1e-9)) return false;
  s.vertex_faces_begin.assign(static_cast<std::size_t>(nv + 1), 0);
  for (const auto& f : s.faces)
    for (const int v : f) ++s.vertex_faces_begin[v + 1];
  for (std::size_t i = 0; i < static_cast<std::size_t>(nv); ++i) s.vertex_faces_begin[i + 1] += s.vertex_faces_begin[i];
  s.vertex_faces.resize(static_cast<std::size_t>(3 * nf));
  std::vector<int> fill(s.vertex_faces_begin.begin(), s.vertex_faces_begin.end() - 1);
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    for (const int v : s.faces[f]) s.vertex_faces[static_cast<std::size_t>(fill[v]++)] = static_cast<int>(f);
  // Each directed edge i -> j must have exactly one twin j -> i (closed, manifold, consistently oriented).
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = s.faces[f][k], j = s.faces[f][(k + 1) % 3];
      int twins = 0;
      for (int t = s.vertex_faces_begin[j]; t < s.vertex_faces_begin[j + 1]; ++t) {
        const int h = s.vertex_faces[t];
        const auto& g = s.faces[h];
        for (int l = 0; l < 3; ++l)
          if (g[l] == j && g[(l + 1) % 3] == i) {
            s.across[f][k] = h;
            ++twins;
          }
      }
      if (twins != 1) return false;
    }
  return true;
}

/// Per-thread scratch: the face last located (a good start for the next, nearby face) and visit stamps.
struct Scratch {
  int hint = 0;
  int generation = 0;
  std::vector<int> stamp;
  std::vector<int> queue;
  std::vector<std::pair<int, double>> terms;
};

/// The face of the star whose cone contains the direction u: a walk across the edges that u lies
/// outside of, from `hint`; if it has not arrived after a bounded number of steps (a walk can cycle on
/// a non-Delaunay triangulation), the face whose cone u is deepest inside, by a scan of all faces.
int locate(const Star& s, const Vec3& u, int hint) {
  int g = hint;
  const int limit = 64 + 4 * static_cast<int>(std::sqrt(static_cast<double>(s.faces.size())));
  for (int step = 0; step < limit; ++step) {
    const auto& e = s.edge_normal[g];
    int worst = -1;
    double worst_value = 0;
    for (int k = 0; k < 3; ++k) {
      const double value = e[k].dot(u);
      if (value < worst_value) {
        worst_value = value;
        worst = k;
      }
    }
    if (worst < 0) return g;
    g = s.across[g][worst];
  }
  int best = 0;
  double best_depth = -std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    double depth = std::numeric_limits<double>::infinity();
    for (const Vec3& e : s.edge_normal[f]) depth = std::min(depth, e.dot(u) / e.norm());
    if (depth > best_depth) {
      best_depth = depth;
      best = static_cast<int>(f);
    }
  }
  return best;
}

/// V(conv(o, f) ∩ S) for the triangle (a, b, c) relative to the centre o: the sum over the star's faces g
/// whose cones meet cone(f), found by visiting the faces around the vertices of every face that does.
/// The terms are summed in the order of g so that the value does not depend on where the visit started.
double clipped_tetrahedron(const Star& s, const Vec3& a, const Vec3& b, const Vec3& c, Scratch& w) {
  const int start = locate(s, a + b + c, w.hint);
  w.hint = start;
  if (++w.generation == 0) {
    std::fill(w.stamp.begin(), w.stamp.end(), 0);
    w.generation = 1;
  }
  w.queue.assign(1, start);
  w.stamp[start] = w.generation;
  w.terms.clear();
  Polygon tri, p1, p2, cone, above;
  tri.p[0] = a;
  tri.p[1] = b;
  tri.p[2] = c;
  tri.n = 3;
  for (std::size_t k = 0; k < w.queue.size(); ++k) {
    const int g = w.queue[k];
    const auto gi = static_cast<std::size_t>(g);
    const auto& e = s.edge_normal[gi];
    // The triangle's vertices against the cone's three planes: all outside one plane, no overlap; all
    // inside every plane, no clipping.
    bool outside = false, inside = true;
    for (int k = 0; k < 3; ++k) {
      const double va = e[k].dot(a), vb = e[k].dot(b), vc = e[k].dot(c);
      outside = outside || (va < 0 && vb < 0 && vc < 0);
      inside = inside && va >= 0 && vb >= 0 && vc >= 0;
    }
    if (outside && g != start) continue;
    if (inside) {
      for (int i = 0; i < 3; ++i) cone.p[i] = tri.p[i];
      cone.n = 3;
    } else {
      clip(tri, e[0], 0, p1);
      clip(p1, e[1], 0, p2);
      clip(p2, e[2], 0, cone);
    }
    if (cone.n < 3 && g != start) continue;
    const Vec3& n = s.normal[gi];
    const double d = s.offset[gi];
    // Below g's plane the ray leaves S after it crosses f: the cone over the polygon on f's plane. Beyond
    // it the ray leaves S at g first: there the cone over the part beyond, Q+, is replaced by the cone
    // over Q+ projected onto g's plane. Written as cone(Q) − [cone(Q+) − cone(Q+ projected)], the bracket
    // (the volume between the two planes over Q+) vanishes as f and g become coplanar, whatever Q+ the
    // clipping finds: where every vertex is within rounding of g's plane the signs that split the polygon
    // are noise, and clipping both ways can return overlapping halves.
    bool any_below = false, any_above = false;
    for (int i = 0; i < cone.n; ++i) {
      const double h = n.dot(cone.p[i]) - d;
      any_below = any_below || h < 0;
      any_above = any_above || h > 0;
    }
    double volume = signed_cone_volume(cone);
    if (any_above) {
      if (any_below) {
        clip(cone, n, -d, above);
      } else {
        above = cone;
      }
      const double on_f = signed_cone_volume(above);
      for (int i = 0; i < above.n; ++i) above.p[i] *= d / n.dot(above.p[i]);
      volume -= on_f - signed_cone_volume(above);
    }
    // The polygons keep the orientation of f as seen from o (a radial projection preserves it).
    if (volume != 0) w.terms.emplace_back(g, std::abs(volume));
    for (const int v : s.faces[gi])
      for (int j = s.vertex_faces_begin[v]; j < s.vertex_faces_begin[v + 1]; ++j) {
        const int h = s.vertex_faces[j];
        if (w.stamp[h] != w.generation) {
          w.stamp[h] = w.generation;
          w.queue.push_back(h);
        }
      }
  }
  std::sort(w.terms.begin(), w.terms.end());
  double sum = 0;
  for (const auto& t : w.terms) sum += t.second;
  return sum;
}

/// Σ_f sign(f) V(conv(o, f) ∩ S) over the faces of `particle` (coordinates relative to the star's centre).
double cone_sum(const Star& s, const Mesh& particle, const Eigen::Vector3d& centre) {
  const Eigen::Index nf = particle.num_faces();
  std::vector<double> term(static_cast<std::size_t>(nf), 0.0);
  tbb::enumerable_thread_specific<Scratch> scratch([&] {
    Scratch w;
    w.stamp.assign(s.faces.size(), 0);
    return w;
  });
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, nf, 256), [&](const tbb::blocked_range<Eigen::Index>& r) {
    Scratch& w = scratch.local();
    for (Eigen::Index f = r.begin(); f != r.end(); ++f) {
      const Vec3 a = particle.V.row(particle.F(f, 0)).transpose() - centre;
      const Vec3 b = particle.V.row(particle.F(f, 1)).transpose() - centre;
      const Vec3 c = particle.V.row(particle.F(f, 2)).transpose() - centre;
      const double det = a.dot(b.cross(c));
      if (det == 0) continue;
      const double v = clipped_tetrahedron(s, a, b, c, w);
      term[f] = det > 0 ? v : -v;
    }
  });
  // Neumaier 1974 compensated sum in face order: independent of the thread count.
  double sum = 0, compensation = 0;
  for (const double t : term) {
    const double s2 = sum + t;
    compensation += std::abs(sum) >= std::abs(t) ? (sum - s2) + t : (t - s2) + sum;
    sum = s2;
  }
  return sum + compensation;
}

const char* const kNotStar = "the star mesh is not star-shaped about the centre (a face seen edge-on or clockwise "
                             "from it, or a surface that is open, non-manifold or does not wind once around it)";

} // namespace

bool is_star_shaped_about(const Mesh& star, const Eigen::Vector3d& centre) {
  internal::require_valid_mesh(star, "is_star_shaped_about");
  if (!centre.allFinite()) throw InvalidInputError("is_star_shaped_about: the centre is not finite");
  Star s;
  return build_star(star, centre, s);
}

struct StarShapedSolid::Impl {
  Star star;
  Eigen::Vector3d centre;
};

StarShapedSolid::StarShapedSolid(const Mesh& star, const Eigen::Vector3d& centre) : impl_(std::make_unique<Impl>()) {
  internal::require_valid_mesh(star, "StarShapedSolid");
  if (!centre.allFinite()) throw InvalidInputError("StarShapedSolid: the centre is not finite");
  if (!build_star(star, centre, impl_->star)) throw InvalidInputError(std::string("StarShapedSolid: ") + kNotStar);
  impl_->centre = centre;
}

StarShapedSolid::StarShapedSolid(StarShapedSolid&&) noexcept = default;
StarShapedSolid& StarShapedSolid::operator=(StarShapedSolid&&) noexcept = default;
StarShapedSolid::~StarShapedSolid() = default;

const Eigen::Vector3d& StarShapedSolid::centre() const { return impl_->centre; }

double StarShapedSolid::intersection_volume(const Mesh& particle) const {
  internal::require_solid(particle, "StarShapedSolid::intersection_volume (particle)");
  return cone_sum(impl_->star, particle, impl_->centre);
}

namespace internal {

double StarShapedSolidAccess::signed_cone_sum(const StarShapedSolid& solid, const Mesh& surface) {
  return cone_sum(solid.impl_->star, surface, solid.impl_->centre);
}

} // namespace internal

double star_intersection_volume(const Mesh& particle, const Mesh& star, const Eigen::Vector3d& centre) {
  internal::require_solid(particle, "star_intersection_volume (particle)");
  internal::require_valid_mesh(star, "star_intersection_volume (star)");
  if (!centre.allFinite()) throw InvalidInputError("star_intersection_volume: the centre is not finite");
  Star s;
  if (!build_star(star, centre, s)) throw InvalidInputError(std::string("star_intersection_volume: ") + kNotStar);
  return cone_sum(s, particle, centre);
}

} // namespace grainshape
