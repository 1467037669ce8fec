// Throughput of the core stages and of `grainshape info` per particle against the face count, beside
// CGAL's raw functions for the same sub-tasks in the same process (validation/README.md, docs/core.md
// "Performance"). Open3D and skimage run from validation/throughput_peers.py on the same files, in the
// same run (validation/run.sh).
//
// Inputs: icospheres (every vertex on the hull) of 1,280–1,310,720 faces and tori (about half the vertices
// inside the hull) of 1,000–1,000,000 faces, written as binary STL into WORK_DIR; the shared real grains
// (../shared/data) when present; optionally a labelled image (validation/throughput_inputs writes the
// 300³ one of 3,000 grains).
//
// Stages (grainshape): read = read_mesh of the binary STL, welding included; check = check_mesh without
// self-intersections; self_intersections = count_self_intersections; mass_properties; hull = convex_hull;
// info = read + analyse_particle with `grainshape info`'s options (the checks with self-intersections,
// mass properties, hull). Peers (tool cgal): self_intersections = CGAL::Polygon_mesh_processing::
// self_intersections on a Surface_mesh (every pair listed), mass_properties = PMP::volume (the volume
// only; ours adds area, centroid and inertia), hull = CGAL::convex_hull_3 (Epick) of the vertices; the conversion to
// a Surface_mesh is not timed. Wall time, best of 3 (1 above 300k faces), one thread where the library
// is serial; grainshape's self-intersection test and image meshing use every core (TBB), reported as such.
// For the image: image_mesh = label_surfaces_streamed per label, image_info = analyse_particle per label,
// faces = the mean faces per label.
//
// Usage: throughput OUT_CSV WORK_DIR [--max-faces N] [--image IMAGE.mhd] [--shared DIR]
// CSV: input,kind,faces,stage,tool,seconds
#include <grainshape/analysis/analyse_particle.h>
#include <grainshape/core/checks.h>
#include <grainshape/core/convex_hull.h>
#include <grainshape/core/io.h>
#include <grainshape/core/mass_properties.h>
#include <grainshape/core/primitives.h>
#include <grainshape/imaging/label_surfaces_streamed.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::FILE* out = nullptr;

double best_of(int runs, const std::function<void()>& f) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

void row(const std::string& input, const char* kind, long long faces, const char* stage, const char* tool, double s) {
  std::fprintf(out, "%s,%s,%lld,%s,%s,%.6g\n", input.c_str(), kind, faces, stage, tool, s);
  std::fflush(out);
  std::fprintf(stderr, "%-24s %9lld faces  %-22s %-10s %.4f s\n", input.c_str(), faces, stage, tool, s);
}

SurfaceMesh to_surface_mesh(const grainshape::Mesh& m) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(static_cast<size_t>(m.V.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) v.push_back(sm.add_vertex(K::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) sm.add_face(v[m.F(f, 0)], v[m.F(f, 1)], v[m.F(f, 2)]);
  return sm;
}

void mesh_file(const std::string& path, const std::string& name, const char* kind) {
  using namespace grainshape;
  const Mesh m = read_mesh(path);
  const long long nf = m.F.rows();
  const int runs = nf > 300000 ? 1 : 3;
  row(name, kind, nf, "read", "grainshape", best_of(runs, [&] { (void)read_mesh(path); }));
  CheckOptions topology;
  topology.self_intersections = false;
  row(name, kind, nf, "check", "grainshape", best_of(runs, [&] { (void)check_mesh(m, topology); }));
  std::int64_t ours = 0;
  row(name, kind, nf, "self_intersections", "grainshape", best_of(runs, [&] { ours = count_self_intersections(m); }));
  const bool closed = check_mesh(m, topology).is_integrable();
  if (closed) row(name, kind, nf, "mass_properties", "grainshape", best_of(runs, [&] { (void)mass_properties(m); }));
  row(name, kind, nf, "hull", "grainshape", best_of(runs, [&] { (void)convex_hull(m); }));
  ParticleAnalysisOptions info; // `grainshape info`: checks with self-intersections, mass properties, hull
  row(name, kind, nf, "info", "grainshape", best_of(runs, [&] {
        const Particle p{path, name, read_mesh(path)};
        (void)analyse_particle(p, info);
      }));

  // CGAL's raw functions on the same mesh.
  const SurfaceMesh sm = to_surface_mesh(m);
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  row(name, kind, nf, "self_intersections", "cgal", best_of(runs, [&] {
        pairs.clear();
        PMP::self_intersections(faces(sm), sm, std::back_inserter(pairs));
      }));
  if (static_cast<std::int64_t>(pairs.size()) != ours)
    std::fprintf(stderr, "%s: self-intersecting pairs: grainshape %lld, CGAL %zu\n", name.c_str(),
                 static_cast<long long>(ours), pairs.size());
  volatile double sink = 0; // keeps the volume from being optimised away
  if (closed) row(name, kind, nf, "mass_properties", "cgal", best_of(runs, [&] { sink = sink + PMP::volume(sm); }));
  std::vector<K::Point_3> pts(sm.points().begin(), sm.points().end());
  row(name, kind, nf, "hull", "cgal", best_of(runs, [&] {
        SurfaceMesh hull;
        CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
      }));
}

void image(const std::string& path) {
  using namespace grainshape;
  imaging::StreamedLabelSurfaceResult r;
  const double mesh_s = best_of(1, [&] { r = imaging::label_surfaces_streamed(path); });
  const auto labels = static_cast<long long>(r.surfaces.size());
  if (labels == 0) return;
  long long faces = 0;
  for (const auto& s : r.surfaces) faces += s.mesh.F.rows();
  const long long mean_faces = faces / labels;
  const std::string name = std::filesystem::path(path).stem().string() + " (" + std::to_string(labels) + " labels)";
  row(name, "image", mean_faces, "image_mesh", "grainshape", mesh_s / static_cast<double>(labels));
  ParticleAnalysisOptions info;
  const double info_s = best_of(1, [&] {
    for (const auto& s : r.surfaces) (void)analyse_particle(Particle{path, "", s.mesh}, info);
  });
  row(name, "image", mean_faces, "image_info", "grainshape", info_s / static_cast<double>(labels));
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: throughput OUT_CSV WORK_DIR [--max-faces N] [--image IMAGE.mhd] [--shared DIR]\n");
    return 1;
  }
  out = std::fopen(argv[1], "w");
  if (!out) {
    std::perror(argv[1]);
    return 1;
  }
  const std::string work = argv[2];
  long long max_faces = 1310720;
  std::string image_path, shared;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--max-faces") max_faces = std::atoll(argv[i + 1]);
    else if (flag == "--image") image_path = argv[i + 1];
    else if (flag == "--shared") shared = argv[i + 1];
    else {
      std::fprintf(stderr, "throughput: unknown option %s\n", flag.c_str());
      return 1;
    }
  }
  std::filesystem::create_directories(work);
  std::fprintf(out, "input,kind,faces,stage,tool,seconds\n");
  std::vector<std::pair<std::string, grainshape::Mesh>> solids;
  for (int s = 3; s <= 8; ++s) solids.emplace_back("icosphere_" + std::to_string(s), grainshape::icosphere(1, s));
  for (int n : {22, 71, 224, 707}) // nu = 2n, nv = n/2 ... faces = 2 nu nv = 2n²: 1k, 10k, 100k, 1M
    solids.emplace_back("torus_" + std::to_string(2 * (2 * n) * (n / 2)), grainshape::torus(3, 1, 2 * n, n / 2));
  for (const auto& [name, mesh] : solids) {
    if (mesh.F.rows() > max_faces) continue;
    const std::string path = work + "/" + name + ".stl";
    grainshape::write_mesh(path, mesh);
    mesh_file(path, name, "synthetic");
  }
  if (!shared.empty())
    for (const char* rel : {"grains/stone_flake_1.ply", "clump/Human_femur.stl", "synthetic_grains/rock_000.ply"}) {
      const std::string path = shared + "/" + rel;
      if (std::filesystem::exists(path)) mesh_file(path, std::filesystem::path(path).stem().string(), "real");
    }
  if (!image_path.empty()) image(image_path);
  std::fclose(out);
  return 0;
}
