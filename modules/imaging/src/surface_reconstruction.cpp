// The one CGAL translation unit of the imaging module: normal estimation and orientation, advancing-front
// reconstruction, hole filling and point-to-surface distances.
#include "grainshape/imaging/surface_reconstruction.h"

#include "grainshape/core/convex_hull.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Advancing_front_surface_reconstruction_cell_base_3.h>
#include <CGAL/Advancing_front_surface_reconstruction_vertex_base_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <unordered_map>
#include <vector>

// CGAL's advancing front (5.5) breaks ties by heap addresses in two places, so on inputs with tied criteria
// (points on a grid, symmetric shapes) the surface depended on what the process had allocated and freed
// before — in a batch, on the earlier particles (an 8x8x8 grid cube gave volume 512, 511 or 470.5):
// - vertex and cell handles compare by address (the vertex removals of its post-processing, the std::map
//   that lists the facets). With a time stamp in both bases, CGAL compares and hashes them by creation
//   order instead (what CGAL's own Alpha_wrap_3 does);
// - the front is a std::set<std::pair<double, IO_edge_type*>>: tied candidates are taken in the address
//   order of their front slots. The std::less below, declared before the set is instantiated, takes them
//   in the order the reconstruction first met each slot. A slot keeps its address while the reconstruction
//   lives (CGAL's pools only grow), so the order is as strict and stable as the address order it replaces;
//   the table is per thread and emptied around each reconstruction.
#include "grainshape/support/validate_mesh.h"

namespace grainshape::imaging::internal {

template <class Base>
struct WithTimestamp : Base {
  using Base::Base;
  WithTimestamp() = default;
  using Has_timestamp = CGAL::Tag_true;
  std::size_t time_stamp() const { return time_stamp_; }
  void set_time_stamp(const std::size_t& ts) { time_stamp_ = ts; }
  template <class Tds>
  struct Rebind_TDS {
    using Other = WithTimestamp<typename Base::template Rebind_TDS<Tds>::Other>;
  };
  std::size_t time_stamp_ = std::size_t(-1);
};

using AfsrKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using AfsrTriangulation = CGAL::Delaunay_triangulation_3<
    AfsrKernel,
    CGAL::Triangulation_data_structure_3<WithTimestamp<CGAL::Advancing_front_surface_reconstruction_vertex_base_3<AfsrKernel>>,
                                         WithTimestamp<CGAL::Advancing_front_surface_reconstruction_cell_base_3<AfsrKernel>>>>;
using AfsrFrontEntry = AfsrTriangulation::Vertex::Radius_ptr_type;
using AfsrFrontSlot = AfsrTriangulation::Vertex::IO_edge_type;
inline thread_local std::unordered_map<const AfsrFrontSlot*, std::uint64_t> afsr_slot_rank;
inline std::uint64_t afsr_rank(const AfsrFrontSlot* slot) {
  return afsr_slot_rank.try_emplace(slot, afsr_slot_rank.size()).first->second;
}

} // namespace grainshape::imaging::internal

template <>
struct std::less<grainshape::imaging::internal::AfsrFrontEntry> {
  bool operator()(const grainshape::imaging::internal::AfsrFrontEntry& a,
                  const grainshape::imaging::internal::AfsrFrontEntry& b) const {
    if (a.first < b.first) return true;
    if (b.first < a.first || a.second == b.second) return false;
    return grainshape::imaging::internal::afsr_rank(a.second) < grainshape::imaging::internal::afsr_rank(b.second);
  }
};

#include <CGAL/Advancing_front_surface_reconstruction.h>

namespace grainshape::imaging {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Triangle = K::Triangle_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

// Unit normals (estimated when absent), consistently oriented where the spanning tree reaches.
Vertices point_normals(const PointCloud& cloud, int k, bool& estimated, std::int64_t& unoriented) {
  const Eigen::Index n = cloud.points.rows();
  Vertices out(n, 3);
  if (cloud.has_normals()) {
    estimated = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double len = cloud.normals.row(i).norm();
      out.row(i) = len > 0 && std::isfinite(len) ? Eigen::RowVector3d(cloud.normals.row(i) / len)
                                                 : Eigen::RowVector3d::Zero();
    }
    return out;
  }
  estimated = true;
  using Item = std::tuple<Point, Vector, std::size_t>;
  std::vector<Item> items;
  items.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    items.emplace_back(Point(cloud.points(i, 0), cloud.points(i, 1), cloud.points(i, 2)), Vector(0, 0, 0),
                       static_cast<std::size_t>(i));
  const auto params = CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<0, Item>())
                          .normal_map(CGAL::Nth_of_tuple_property_map<1, Item>());
  const unsigned kk = static_cast<unsigned>(std::min<Eigen::Index>(k, n - 1));
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(items, kk, params);
  const auto first_unoriented = CGAL::mst_orient_normals(items, kk, params);
  unoriented = static_cast<std::int64_t>(std::distance(first_unoriented, items.end()));
  for (const Item& it : items) {
    const Vector& v = std::get<1>(it);
    const double len = std::sqrt(v.squared_length());
    const auto i = static_cast<Eigen::Index>(std::get<2>(it));
    out.row(i) = len > 0 ? Eigen::RowVector3d(v.x() / len, v.y() / len, v.z() / len) : Eigen::RowVector3d::Zero();
  }
  return out;
}

Mesh advancing_front(const PointCloud& cloud, const ReconstructionOptions& options, std::int64_t& holes) {
  const Eigen::Index n = cloud.points.rows();
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) points.emplace_back(cloud.points(i, 0), cloud.points(i, 1), cloud.points(i, 2));
  std::vector<std::array<std::size_t, 3>> facets;
  struct ClearRanks {
    ClearRanks() { internal::afsr_slot_rank.clear(); }
    ~ClearRanks() { internal::afsr_slot_rank.clear(); }
  };
  {
    // As CGAL::advancing_front_surface_reconstruction(points, out, ratio, beta), with the bases above.
    std::vector<std::pair<internal::AfsrKernel::Point_3, std::size_t>> indexed;
    indexed.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) indexed.emplace_back(points[i], i);
    const ClearRanks clear;
    internal::AfsrTriangulation dt(indexed.begin(), indexed.end());
    CGAL::Advancing_front_surface_reconstruction<internal::AfsrTriangulation> afsr(dt);
    afsr.run(options.radius_ratio_bound, options.beta);
    CGAL::write_triple_indices(std::back_inserter(facets), afsr);
  }
  if (facets.empty()) throw SolverError("advancing-front reconstruction produced no surface");
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(facets.size());
  for (const auto& f : facets) polygons.push_back({f[0], f[1], f[2]});
  // Orienting may duplicate points where the facets meet non-manifoldly (a pinched vertex stays two).
  PMP::orient_polygon_soup(points, polygons);
  // CGAL checks this only by an assertion (gone with NDEBUG): test it before building the mesh.
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw SolverError("the advancing-front facets do not form a manifold surface (try the convex hull)");
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  holes = 0;
  if (options.fill_holes) {
    std::vector<SurfaceMesh::Halfedge_index> borders;
    for (auto h : sm.halfedges())
      if (sm.is_border(h)) borders.push_back(h);
    std::vector<char> done(sm.number_of_halfedges(), 0);
    for (auto h : borders) {
      if (done[h.idx()] || !sm.is_border(h)) continue;
      // mark the whole loop, then fill it
      auto g = h;
      do {
        done[g.idx()] = 1;
        g = sm.next(g);
      } while (g != h);
      std::vector<SurfaceMesh::Face_index> added;
      PMP::triangulate_hole(sm, h, std::back_inserter(added));
      ++holes;
    }
  }
  if (!CGAL::is_closed(sm))
    throw SolverError("the advancing-front surface is open" +
                      std::string(options.fill_holes ? " after hole filling" : "") +
                      " (too few or too noisy points: try the convex hull)");
  Mesh m;
  m.V.resize(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  std::vector<int> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  int next = 0;
  for (auto v : sm.vertices()) {
    const Point& p = sm.point(v);
    index[v.idx()] = next;
    m.V.row(next++) = Eigen::RowVector3d(p.x(), p.y(), p.z());
  }
  m.F.resize(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (auto face : sm.faces()) {
    int c = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(face), sm)) {
      if (c < 3) m.F(f, c) = index[v.idx()];
      ++c;
    }
    if (c != 3) throw SolverError("advancing-front surface has a non-triangular face");
    ++f;
  }
  if (signed_volume(m) < 0) m.F.col(1).swap(m.F.col(2));
  return m;
}

} // namespace

ReconstructionMethod reconstruction_method_from_string(const std::string& name) {
  if (name == "advancing_front" || name == "afsr") return ReconstructionMethod::AdvancingFront;
  if (name == "hull" || name == "convex_hull") return ReconstructionMethod::ConvexHull;
  throw InvalidInputError("unknown reconstruction method '" + name + "' (advancing_front, hull)");
}

std::string to_string(ReconstructionMethod method) {
  return method == ReconstructionMethod::ConvexHull ? "hull" : "advancing_front";
}

Reconstruction reconstruct_surface(const PointCloud& cloud, const ReconstructionOptions& options) {
  const Eigen::Index n = cloud.points.rows();
  if (n < 4) throw InvalidInputError("point cloud has " + std::to_string(n) + " points, at least 4 are needed");
  grainshape::internal::require_finite_points(cloud.points, "point cloud");
  if (cloud.normals.rows() != 0 && cloud.normals.rows() != n)
    throw InvalidInputError("point cloud has " + std::to_string(cloud.normals.rows()) + " normals for " +
                            std::to_string(n) + " points");
  if (options.neighbours < 3) throw InvalidInputError("neighbours must be at least 3");
  {
    // Coplanar (or collinear) clouds bound no solid: the smallest principal spread is ~0.
    const Eigen::RowVector3d c = cloud.points.colwise().mean();
    const Eigen::MatrixXd d = cloud.points.rowwise() - c;
    const Eigen::Matrix3d cov = d.transpose() * d / static_cast<double>(n);
    Eigen::Vector3d moments;
    Eigen::Matrix3d axes;
    principal_frame(cov, moments, axes);
    if (!(moments(0) > 1e-20 * moments(2))) throw InvalidInputError("point cloud is flat (coplanar points bound no solid)");
  }
  Reconstruction r;
  r.normals = point_normals(cloud, options.neighbours, r.normals_estimated, r.unoriented_normals);
  if (options.method == ReconstructionMethod::ConvexHull) {
    r.mesh = convex_hull(cloud.points).mesh;
  } else {
    try {
      r.mesh = advancing_front(cloud, options, r.holes_filled);
    } catch (const CGAL::Failure_exception& e) {
      throw SolverError(std::string("advancing-front reconstruction failed: ") + e.what());
    }
  }
  r.volume = signed_volume(r.mesh);

  // Distances of the points to the surface, and the one global flip of the normals.
  std::vector<Triangle> triangles;
  triangles.reserve(static_cast<std::size_t>(r.mesh.num_faces()));
  auto point = [&](int v) { return Point(r.mesh.V(v, 0), r.mesh.V(v, 1), r.mesh.V(v, 2)); };
  for (Eigen::Index f = 0; f < r.mesh.num_faces(); ++f)
    triangles.emplace_back(point(r.mesh.F(f, 0)), point(r.mesh.F(f, 1)), point(r.mesh.F(f, 2)));
  using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Tree tree(triangles.cbegin(), triangles.cend());
  tree.accelerate_distance_queries();
  double sum = 0, agree = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Point p(cloud.points(i, 0), cloud.points(i, 1), cloud.points(i, 2));
    const auto [closest, primitive] = tree.closest_point_and_primitive(p);
    const double d2 = CGAL::squared_distance(p, closest);
    sum += d2;
    r.max_distance = std::max(r.max_distance, std::sqrt(d2));
    const Vector fn = CGAL::normal(primitive->vertex(0), primitive->vertex(1), primitive->vertex(2));
    agree += r.normals(i, 0) * fn.x() + r.normals(i, 1) * fn.y() + r.normals(i, 2) * fn.z() >= 0 ? 1 : -1;
  }
  r.rms_distance = std::sqrt(sum / static_cast<double>(n));
  if (agree < 0) r.normals = -r.normals;
  // Mesh vertices are (copies of) input points; count the points that are not.
  {
    std::vector<std::array<double, 3>> used;
    used.reserve(static_cast<std::size_t>(r.mesh.num_vertices()));
    for (Eigen::Index v = 0; v < r.mesh.num_vertices(); ++v) used.push_back({r.mesh.V(v, 0), r.mesh.V(v, 1), r.mesh.V(v, 2)});
    std::sort(used.begin(), used.end());
    for (Eigen::Index i = 0; i < n; ++i)
      if (!std::binary_search(used.begin(), used.end(), std::array<double, 3>{cloud.points(i, 0), cloud.points(i, 1), cloud.points(i, 2)}))
        ++r.unused_points;
  }
  return r;
}

} // namespace grainshape::imaging
