// Self-intersection test on a triangle soup: candidate pairs from the faces' bounding boxes, each pair
// decided exactly for the input doubles. Works on non-manifold and open meshes, which
// CGAL::Polygon_mesh_processing::self_intersections (it needs a Surface_mesh) would reject. Pairs sharing
// an edge or a vertex are treated as in PMP: neighbours intersect only where they overlap beyond their
// shared element.
//
// Broad phase (docs/core.md, "Self-intersections"): a uniform grid of cells about as wide as the mean
// face box, the boxes bucketed by cell with a counting sort (linear time), each overlapping pair reported
// once — by the cell holding the lower corner of the two boxes' intersection. The few boxes spanning
// many cells go to CGAL's box_intersection_d instead. Narrow phase: the plane-side tests that settle
// almost every pair (a neighbour's far edge strictly on one side of the other face's plane; Möller 1997,
// "A fast triangle-triangle intersection test", J. Graphics Tools 2(2)) in floating point with
// Shewchuk's certified error bound for orient3d (Discrete Comput. Geom. 18:305–363, 1997); an uncertain
// or positive filter hands the pair to CGAL's exact predicates (Epick). Cells are processed in parallel
// (TBB); the count is a sum of integers, identical for any thread count.
#include "grainshape/core/checks.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/support/huge_page_allocator.h"
#include "internal/validate.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace grainshape {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Segment = K::Segment_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int, CGAL::Box_intersection_d::ID_EXPLICIT>;

Point point(const Mesh& m, int i) { return {m.V(i, 0), m.V(i, 1), m.V(i, 2)}; }

// The exact decision (CGAL's predicates) for faces f and g.
bool pair_intersects_exact(const Mesh& m, int f, int g) {
  const int a[3] = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
  const int b[3] = {m.F(g, 0), m.F(g, 1), m.F(g, 2)};
  int shared = 0, ia = -1, ib = -1; // positions of one shared vertex
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) {
        ++shared;
        ia = i;
        ib = j;
      }
  if (shared >= 3) return false; // duplicate face: reported as such by check_mesh, not here
  const Triangle ta(point(m, a[0]), point(m, a[1]), point(m, a[2])), tb(point(m, b[0]), point(m, b[1]), point(m, b[2]));
  if (shared == 0) return CGAL::do_intersect(ta, tb);
  if (shared == 2) {
    // Opposite vertices p (of f) and q (of g) of the shared edge (u, v): the faces overlap only when
    // they are coplanar and p, q lie on the same side of the edge.
    int p = -1, q = -1;
    for (int i = 0; i < 3; ++i)
      if (a[i] != b[0] && a[i] != b[1] && a[i] != b[2]) p = a[i];
    for (int j = 0; j < 3; ++j)
      if (b[j] != a[0] && b[j] != a[1] && b[j] != a[2]) q = b[j];
    int u = -1, v = -1;
    for (int i = 0; i < 3; ++i)
      if (a[i] != p) (u < 0 ? u : v) = a[i];
    const Point U = point(m, u), W = point(m, v), Pp = point(m, p), Q = point(m, q);
    if (!CGAL::coplanar(U, W, Pp, Q)) return false;
    return CGAL::coplanar_orientation(U, W, Pp, Q) == CGAL::POSITIVE;
  }
  // One shared vertex s: the faces meet elsewhere iff the edge opposite s in one meets the other face.
  const Segment ea(point(m, a[(ia + 1) % 3]), point(m, a[(ia + 2) % 3]));
  const Segment eb(point(m, b[(ib + 1) % 3]), point(m, b[(ib + 2) % 3]));
  return CGAL::do_intersect(ea, tb) || CGAL::do_intersect(eb, ta);
}

// Sign of orient3d(a, b, c, d) when the double evaluation certifies it (Shewchuk's bound A, taken 30 %
// larger), else 0. Outside [1e-250, 1e250] the bound's own arithmetic could under- or overflow: 0.
int orient_filtered(const double* pa, const double* pb, const double* pc, const double* pd) {
  const double adx = pa[0] - pd[0], bdx = pb[0] - pd[0], cdx = pc[0] - pd[0];
  const double ady = pa[1] - pd[1], bdy = pb[1] - pd[1], cdy = pc[1] - pd[1];
  const double adz = pa[2] - pd[2], bdz = pb[2] - pd[2], cdz = pc[2] - pd[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  if (!(permanent > 1e-250 && permanent < 1e250)) return 0;
  const double bound = 1.0e-15 * permanent; // Shewchuk: (7 + 56 eps) eps = 7.77e-16
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 0;
}

// A face's plane for repeated side tests: n = (t1 − t0) × (t2 − t0) in double and the weights of its
// error bound, as in convex_hull.cpp's side(): each difference correctly rounded, so
// |fl(n·r) − n·r| ≤ 8.1 ε Σ M_i |r_i| for r = q − t0 (M_x = |u_y w_z| + |u_z w_y|, ...); outside twice
// that the sign is certain.
struct Plane {
  double n[3], m[3];
  const double* a; // t0
  /// The certain sign of orient(t0, t1, t2, q) up to the sign convention (+1 / −1), or 0.
  int side(const double* q) const {
    const double rx = q[0] - a[0], ry = q[1] - a[1], rz = q[2] - a[2];
    const double d = n[0] * rx + n[1] * ry + n[2] * rz;
    const double bound = 2e-15 * (m[0] * std::abs(rx) + m[1] * std::abs(ry) + m[2] * std::abs(rz));
    if (!(bound > 1e-280 && bound < 1e280)) return 0;
    return d > bound ? 1 : d < -bound ? -1 : 0;
  }
};

Plane plane_of(const double* const t[3]) {
  Plane p;
  const double ux = t[1][0] - t[0][0], uy = t[1][1] - t[0][1], uz = t[1][2] - t[0][2];
  const double wx = t[2][0] - t[0][0], wy = t[2][1] - t[0][1], wz = t[2][2] - t[0][2];
  p.n[0] = uy * wz - uz * wy;
  p.n[1] = uz * wx - ux * wz;
  p.n[2] = ux * wy - uy * wx;
  p.m[0] = std::abs(uy * wz) + std::abs(uz * wy);
  p.m[1] = std::abs(uz * wx) + std::abs(ux * wz);
  p.m[2] = std::abs(ux * wy) + std::abs(uy * wx);
  p.a = t[0];
  return p;
}

// True when every point of q[0..n) is certainly strictly on one side of the plane.
bool strictly_one_side(const Plane& t, const double* const* q, int n) {
  const int s = t.side(q[0]);
  if (s == 0) return false;
  for (int i = 1; i < n; ++i)
    if (t.side(q[i]) != s) return false;
  return true;
}

// True when segment pq certainly misses triangle t (plane pt): both ends strictly on one side of its
// plane, or the line through p and q passing certainly outside one of its edges (the signs of
// orient3d(p, q, t_i, t_j) over the three edges are not all equal: some certainly positive, some
// certainly negative).
bool segment_misses(const double* const t[3], const Plane& pt, const double* p, const double* q) {
  const int sp = pt.side(p);
  if (sp != 0 && sp == pt.side(q)) return true;
  bool positive = false, negative = false;
  for (int i = 0; i < 3; ++i) {
    const int e = orient_filtered(p, q, t[i], t[(i + 1) % 3]);
    positive = positive || e > 0;
    negative = negative || e < 0;
  }
  return positive && negative;
}

bool pair_intersects(const Mesh& m, int f, int g) {
  const int a[3] = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
  const int b[3] = {m.F(g, 0), m.F(g, 1), m.F(g, 2)};
  int shared = 0, ia = -1, ib = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) {
        ++shared;
        ia = i;
        ib = j;
      }
  if (shared >= 3) return false;
  const double* A[3] = {&m.V(a[0], 0), &m.V(a[1], 0), &m.V(a[2], 0)};
  const double* B[3] = {&m.V(b[0], 0), &m.V(b[1], 0), &m.V(b[2], 0)};
  const Plane pa = plane_of(A), pb = plane_of(B);
  if (shared == 0) {
    // Disjoint when one triangle lies strictly on one side of the other's plane, or (two triangles that
    // are not coplanar meet only where an edge of one meets the other) when every edge misses.
    if (strictly_one_side(pa, B, 3) || strictly_one_side(pb, A, 3)) return false;
    bool miss = true;
    for (int i = 0; i < 3 && miss; ++i)
      miss = segment_misses(B, pb, A[i], A[(i + 1) % 3]) && segment_misses(A, pa, B[i], B[(i + 1) % 3]);
    if (miss) return false;
  } else if (shared == 1) {
    // The edges opposite the shared vertex: the faces meet elsewhere iff one of them meets the other face.
    if (segment_misses(B, pb, A[(ia + 1) % 3], A[(ia + 2) % 3]) &&
        segment_misses(A, pa, B[(ib + 1) % 3], B[(ib + 2) % 3]))
      return false;
  } else {
    // Not coplanar: no overlap. The opposite vertex of g against f's plane.
    int q = -1;
    for (int j = 0; j < 3; ++j)
      if (b[j] != a[0] && b[j] != a[1] && b[j] != a[2]) q = j;
    if (pa.side(B[q]) != 0) return false;
  }
  return pair_intersects_exact(m, f, g);
}

struct FaceBox {
  float lo[3], hi[3]; // the face's box, rounded outward to float (a superset: the narrow phase is exact)
};

} // namespace

std::int64_t count_self_intersections(const Mesh& mesh) {
  internal::validate_mesh(mesh, "count_self_intersections");
  const auto nf = mesh.F.rows();
  // Faces that can intersect anything: not repeating an index, not collinear (degenerate faces are
  // counted by check_mesh).
  std::vector<char> keep(static_cast<size_t>(nf), 0);
  internal::HugeVector<FaceBox> box(static_cast<size_t>(nf));
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, nf, 4096), [&](const tbb::blocked_range<Eigen::Index>& r) {
    for (Eigen::Index f = r.begin(); f != r.end(); ++f) {
      const int i = mesh.F(f, 0), j = mesh.F(f, 1), k = mesh.F(f, 2);
      if (i == j || j == k || i == k) continue;
      if (CGAL::collinear(point(mesh, i), point(mesh, j), point(mesh, k))) continue;
      keep[static_cast<size_t>(f)] = 1;
      FaceBox& b = box[static_cast<size_t>(f)];
      for (int a = 0; a < 3; ++a) {
        const double lo = std::min({mesh.V(i, a), mesh.V(j, a), mesh.V(k, a)});
        const double hi = std::max({mesh.V(i, a), mesh.V(j, a), mesh.V(k, a)});
        b.lo[a] = static_cast<float>(lo);
        if (static_cast<double>(b.lo[a]) > lo) b.lo[a] = std::nextafter(b.lo[a], -INFINITY);
        b.hi[a] = static_cast<float>(hi);
        if (static_cast<double>(b.hi[a]) < hi) b.hi[a] = std::nextafter(b.hi[a], INFINITY);
      }
    }
  });
  std::vector<int> faces;
  faces.reserve(static_cast<size_t>(nf));
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY}, size = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    faces.push_back(static_cast<int>(f));
    const FaceBox& b = box[static_cast<size_t>(f)];
    double e = 0;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], static_cast<double>(b.lo[a]));
      hi[a] = std::max(hi[a], static_cast<double>(b.hi[a]));
      e = std::max(e, static_cast<double>(b.hi[a]) - b.lo[a]);
    }
    size += e;
  }
  keep.clear();
  keep.shrink_to_fit();
  if (faces.size() < 2) return 0;

  // Cells 1.5 mean box extents wide (at most 2^20 per axis, so a cell is one 60-bit key).
  double cell = 1.5 * size / static_cast<double>(faces.size());
  for (int a = 0; a < 3; ++a) cell = std::max(cell, (hi[a] - lo[a]) / 1048000.0);
  if (!(cell > 0) || !std::isfinite(cell)) cell = 1; // every box a point: one cell
  const double inv = 1.0 / cell;
  // x >= lo[a] for every box coordinate, so truncation is the floor.
  const auto cell_of = [&](double x, int a) { return static_cast<std::int64_t>((x - lo[a]) * inv); };
  constexpr int max_cells = 27; // boxes spanning more go to box_intersection_d
  std::vector<int> small, large;
  std::vector<std::uint8_t> single(static_cast<size_t>(nf), 0); // the face's box is in one cell
  for (int f : faces) {
    const FaceBox& b = box[static_cast<size_t>(f)];
    std::int64_t n = 1;
    for (int a = 0; a < 3; ++a) n *= cell_of(b.hi[a], a) - cell_of(b.lo[a], a) + 1;
    (n <= max_cells ? small : large).push_back(f);
    single[static_cast<size_t>(f)] = n == 1;
  }
  faces.clear();
  faces.shrink_to_fit();

  // Entries (cell key, face) bucketed by a hash of the key, by a two-pass counting sort.
  const auto key_of = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(x) | static_cast<std::uint64_t>(y) << 20 | static_cast<std::uint64_t>(z) << 40;
  };
  const auto for_each_cell = [&](int f, auto&& visit) {
    const FaceBox& b = box[static_cast<size_t>(f)];
    const std::int64_t x0 = cell_of(b.lo[0], 0), x1 = cell_of(b.hi[0], 0), y0 = cell_of(b.lo[1], 1),
                       y1 = cell_of(b.hi[1], 1), z0 = cell_of(b.lo[2], 2), z1 = cell_of(b.hi[2], 2);
    for (std::int64_t z = z0; z <= z1; ++z)
      for (std::int64_t y = y0; y <= y1; ++y)
        for (std::int64_t x = x0; x <= x1; ++x) visit(key_of(x, y, z));
  };
  std::size_t buckets = 1024;
  while (buckets < 2 * small.size()) buckets *= 2;
  const auto bucket_of = [&](std::uint64_t key) {
    std::uint64_t h = key * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>((h ^ (h >> 31)) & (buckets - 1));
  };
  internal::HugeVector<std::uint32_t> start(buckets + 1, 0);
  for (int f : small) for_each_cell(f, [&](std::uint64_t key) { ++start[bucket_of(key) + 1]; });
  for (std::size_t i = 1; i <= buckets; ++i) start[i] += start[i - 1];
  internal::HugeVector<std::uint64_t> entry_key(start[buckets]);
  internal::HugeVector<int> entry_face(start[buckets]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (int f : small)
      for_each_cell(f, [&](std::uint64_t key) {
        const std::uint32_t e = fill[bucket_of(key)]++;
        entry_key[e] = key;
        entry_face[e] = f;
      });
  }
  // A grid suits faces of similar size. Where many faces crowd into one cell (small faces clustered
  // among large ones) the pairs per cell grow quadratically: then all go to box_intersection_d.
  double pairs = 0;
  for (std::size_t bk = 0; bk < buckets; ++bk) {
    const double k = static_cast<double>(start[bk + 1] - start[bk]);
    pairs += k * (k - 1) / 2;
  }
  if (pairs > 64.0 * static_cast<double>(entry_key.size()) + 1e6) {
    entry_key.clear();
    entry_face.clear();
    large.insert(large.end(), small.begin(), small.end());
    small.clear();
  }
  const auto overlap = [&](int f, int g) {
    const FaceBox &a = box[static_cast<size_t>(f)], &b = box[static_cast<size_t>(g)];
    for (int k = 0; k < 3; ++k)
      if (a.lo[k] > b.hi[k] || b.lo[k] > a.hi[k]) return false;
    return true;
  };
  std::int64_t count =
      small.empty()
          ? 0
          : tbb::parallel_reduce(
                tbb::blocked_range<std::size_t>(0, buckets, 256), std::int64_t{0},
                [&](const tbb::blocked_range<std::size_t>& r, std::int64_t sum) {
                  for (std::size_t bk = r.begin(); bk != r.end(); ++bk)
                    for (std::uint32_t i = start[bk]; i < start[bk + 1]; ++i)
                      for (std::uint32_t j = i + 1; j < start[bk + 1]; ++j) {
                        const std::uint64_t key = entry_key[i];
                        const int f = entry_face[i], g = entry_face[j];
                        if (key != entry_key[j] || !overlap(f, g)) continue;
                        // Count the pair only in the cell of the lower corner of the boxes' intersection (a pair
                        // with a box in a single cell meets in that cell only).
                        const FaceBox &a = box[static_cast<size_t>(f)], &b = box[static_cast<size_t>(g)];
                        if (!single[static_cast<size_t>(f)] && !single[static_cast<size_t>(g)] &&
                            key_of(cell_of(std::max(a.lo[0], b.lo[0]), 0), cell_of(std::max(a.lo[1], b.lo[1]), 1),
                                   cell_of(std::max(a.lo[2], b.lo[2]), 2)) != key)
                          continue;
                        if (pair_intersects(mesh, f, g)) ++sum;
                      }
                  return sum;
                },
                [](std::int64_t a, std::int64_t b) { return a + b; });
  entry_key = {};
  entry_face = {};

  if (!large.empty()) {
    const auto to_box = [&](int f) {
      const FaceBox& b = box[static_cast<size_t>(f)];
      return Box(CGAL::Bbox_3(b.lo[0], b.lo[1], b.lo[2], b.hi[0], b.hi[1], b.hi[2]), f);
    };
    std::vector<Box> big, rest;
    for (int f : large) big.push_back(to_box(f));
    for (int f : small) rest.push_back(to_box(f));
    const auto report = [&](const Box& x, const Box& y) {
      if (pair_intersects(mesh, x.info(), y.info())) ++count;
    };
    try {
      CGAL::box_self_intersection_d<CGAL::Sequential_tag>(big.begin(), big.end(), report);
      if (!rest.empty())
        CGAL::box_intersection_d<CGAL::Sequential_tag>(big.begin(), big.end(), rest.begin(), rest.end(), report);
    } catch (const CGAL::Failure_exception& e) {
      throw SolverError(std::string("count_self_intersections: CGAL failed: ") + e.what());
    }
  }
  return count;
}

} // namespace grainshape
