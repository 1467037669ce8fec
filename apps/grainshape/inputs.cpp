#include "inputs.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#ifdef GRAINSHAPE_HAVE_IMAGING // imaging module (issue 9)
#include "grainshape/imaging/image_io.h"
#include "grainshape/imaging/label_surfaces.h"
#include "grainshape/imaging/label_surfaces_streamed.h"
#include "grainshape/imaging/point_cloud_io.h"
#include "grainshape/imaging/surface_reconstruction.h"
#include "grainshape/imaging/tet_mesh_io.h"
#endif

#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

namespace grainshape::cli {

using Json = nlohmann::ordered_json;

namespace {

// The library's messages start with the path; add it where one does not (e.g. a reconstruction error).
[[noreturn]] void rethrow_with_path(const std::string& path) {
  try {
    throw;
  } catch (const Error& e) {
    const std::string m = e.what();
    if (m.rfind(path, 0) == 0) throw;
    if (dynamic_cast<const SolverError*>(&e)) throw SolverError(path + ": " + m);
    if (dynamic_cast<const TopologyError*>(&e)) throw TopologyError(path + ": " + m);
    if (dynamic_cast<const InvalidInputError*>(&e)) throw InvalidInputError(path + ": " + m);
    throw IOError(path + ": " + m);
  }
}

#ifdef GRAINSHAPE_HAVE_IMAGING
Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

LoadedInput load_image(const std::string& path, const InputOptions& o) {
  imaging::ImageReadOptions read;
  if (o.voxel_size.size() == 1)
    read.voxel_size = Eigen::Vector3d::Constant(o.voxel_size[0]);
  else if (o.voxel_size.size() == 3)
    read.voxel_size = Eigen::Vector3d(o.voxel_size[0], o.voxel_size[1], o.voxel_size[2]);
  else if (!o.voxel_size.empty())
    throw InvalidInputError("--voxel-size takes 1 or 3 values, got " + std::to_string(o.voxel_size.size()));
  imaging::LabelSurfaceOptions surfaces;
  surfaces.min_voxels = o.min_voxels;
  surfaces.labels = o.labels;
  surfaces.surface.method = imaging::surface_method_from_string(o.surface);
  // Streamed: memory near one slice plus the open labels' boxes, not the whole image (docs/imaging.md).
  imaging::StreamedLabelSurfaceResult streamed = imaging::label_surfaces_streamed(path, read, surfaces);
  LoadedInput out;
  out.kind = InputKind::Image;
  out.info_key = "image";
  for (imaging::LabelSurface& s : streamed.surfaces) {
    const imaging::LabelStatistics& st = s.statistics;
    out.info.push_back(Json{{"label", st.label},
                            {"voxel_count", st.voxel_count},
                            {"voxel_volume", s.voxel_volume},
                            {"mesh_volume", s.mesh_volume},
                            {"surface", imaging::to_string(s.method)},
                            {"under_resolved", s.under_resolved},
                            {"touches_border", st.touches_border},
                            {"voxel_size", vec3(streamed.voxel_size)},
                            {"box_min", st.box_min},
                            {"box_max", st.box_max}});
    if (s.under_resolved)
      out.info.back()["warning"] = "under-resolved: " + std::to_string(st.voxel_count) + " voxels (below " +
                                   std::to_string(imaging::under_resolved_voxels) +
                                   "); area, sphericity, curvature and roundness are unreliable (docs/imaging.md)";
    out.particles.push_back(Particle{path, "label " + std::to_string(st.label), std::move(s.mesh)});
  }
  if (out.particles.empty()) throw IOError(path + ": no labels to mesh (all background, filtered or below --min-voxels)");
  return out;
}

LoadedInput load_tet_mesh(const std::string& path) {
  const imaging::TetMesh tets = imaging::read_tet_mesh(path);
  imaging::TetBoundaryResult r = imaging::tet_mesh_boundaries(tets);
  LoadedInput out;
  out.kind = InputKind::TetMesh;
  out.info_key = "tet_mesh";
  for (imaging::TetBody& b : r.bodies) {
    out.info.push_back(Json{{"body", b.name},
                            {"element_type", tets.element_type},
                            {"tetrahedra", b.tetrahedra},
                            {"tet_volume", b.tet_volume},
                            {"surface_volume", b.surface_volume},
                            {"inverted_repaired", r.inverted_repaired},
                            {"unused_nodes", r.unused_nodes}});
    out.particles.push_back(Particle{path, b.name, std::move(b.surface)});
  }
  return out;
}

LoadedInput load_point_cloud(const std::string& path, const InputOptions& o) {
  imaging::ReconstructionOptions ro;
  ro.method = imaging::reconstruction_method_from_string(o.reconstruction);
  ro.neighbours = o.neighbours;
  imaging::PointCloudReadOptions read;
  if (o.xyz_normals == "none") {
    read.xyz_normals = imaging::XyzNormals::None;
  } else if (o.xyz_normals != "auto") {
    read.xyz_normals = imaging::XyzNormals::Columns;
    read.normal_column = std::stoi(o.xyz_normals) - 1; // validated by add_input_options
  }
  const imaging::PointCloud cloud = imaging::read_point_cloud(path, read);
  print_read_warnings(cloud.warnings);
  imaging::Reconstruction r = imaging::reconstruct_surface(cloud, ro);
  LoadedInput out;
  out.kind = InputKind::PointCloud;
  out.info_key = "point_cloud";
  out.info.push_back(Json{{"points", cloud.points.rows()},
                          {"reconstruction", imaging::to_string(ro.method)},
                          {"normals", r.normals_estimated ? "estimated" : "file"},
                          {"unoriented_normals", r.unoriented_normals},
                          {"holes_filled", r.holes_filled},
                          {"unused_points", r.unused_points},
                          {"max_distance", r.max_distance},
                          {"rms_distance", r.rms_distance},
                          {"mesh_volume", r.volume}});
  out.particles.push_back(Particle{path, "reconstruction", std::move(r.mesh)});
  return out;
}
#endif

} // namespace

InputKind input_kind(const std::string& path) {
#ifdef GRAINSHAPE_HAVE_IMAGING
  if (imaging::is_image_path(path)) return InputKind::Image;
  if (imaging::is_tet_mesh_path(path)) return InputKind::TetMesh;
  if (imaging::is_point_cloud_path(path)) return InputKind::PointCloud;
#endif
  (void)path;
  return InputKind::Mesh;
}

LoadedInput load_input(const std::string& path, const InputOptions& options) {
  LoadedInput out;
  try {
    switch (input_kind(path)) {
#ifdef GRAINSHAPE_HAVE_IMAGING
    case InputKind::Image: out = load_image(path, options); break;
    case InputKind::TetMesh: out = load_tet_mesh(path); break;
    case InputKind::PointCloud: out = load_point_cloud(path, options); break;
#endif
    default: {
      std::vector<std::string> warnings;
      ReadOptions read;
      read.warnings = &warnings;
      out.particles = read_particles(path, read);
      print_read_warnings(warnings);
      break;
    }
    }
  } catch (const Error&) {
    rethrow_with_path(path);
  }
  if (out.particles.empty()) throw IOError(path + ": no particles in file");
  for (Particle& p : out.particles) {
    if (p.source.empty()) p.source = path;
    if (!options.drop_isolated_vertices) continue;
    if (const std::int64_t n = drop_isolated_vertices(p.mesh); n > 0)
      std::cerr << "grainshape: warning: " << path << (p.name.empty() ? "" : " [" + p.name + "]") << ": " << n
                << (n == 1 ? " isolated vertex (in no face) ignored\n" : " isolated vertices (in no face) ignored\n");
  }
  return out;
}

void print_read_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "grainshape: warning: " << w << '\n';
}

std::int64_t drop_isolated_vertices(Mesh& mesh) {
  std::vector<int> map(static_cast<std::size_t>(mesh.V.rows()), -1);
  for (Eigen::Index i = 0; i < mesh.F.size(); ++i) {
    const int v = mesh.F.data()[i];
    if (v >= 0 && v < mesh.V.rows()) map[static_cast<std::size_t>(v)] = 0;
  }
  int kept = 0;
  for (int& m : map)
    if (m == 0) m = kept++;
  const std::int64_t removed = mesh.V.rows() - kept;
  if (removed == 0 || kept == 0) return 0; // nothing to do, or no faces at all (left to the checks)
  Vertices V(kept, 3), N(mesh.N.rows() == mesh.V.rows() ? kept : 0, 3);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const int m = map[static_cast<std::size_t>(v)];
    if (m < 0) continue;
    V.row(m) = mesh.V.row(v);
    if (N.rows()) N.row(m) = mesh.N.row(v);
  }
  for (Eigen::Index i = 0; i < mesh.F.size(); ++i) {
    int& v = mesh.F.data()[i];
    if (v >= 0 && v < static_cast<int>(map.size())) v = map[static_cast<std::size_t>(v)];
  }
  mesh.V = std::move(V);
  mesh.N = std::move(N);
  return removed;
}

namespace {
/// A finite number x with lo <= x <= hi (lo_open: lo < x; hi_open: x < hi), else the message.
CLI::Validator finite_validator(double lo, double hi, bool lo_open, bool hi_open, const std::string& what) {
  return CLI::Validator(
      [=](const std::string& s) -> std::string {
        try {
          std::size_t used = 0;
          const double d = std::stod(s, &used);
          if (used == s.size() && std::isfinite(d) && (lo_open ? d > lo : d >= lo) && (hi_open ? d < hi : d <= hi))
            return {};
        } catch (const std::exception&) {
        }
        return "must be " + what + ", got '" + s + "'";
      },
      "NUMBER");
}
} // namespace

CLI::Validator finite_positive() {
  return finite_validator(0, std::numeric_limits<double>::max(), true, false, "a finite number > 0");
}

CLI::Validator finite_range(double lo, double hi, bool lo_open, bool hi_open) {
  std::ostringstream what;
  what << "a finite number in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  return finite_validator(lo, hi, lo_open, hi_open, what.str());
}

void add_input_options(CLI::App* cmd, InputOptions& o, const std::string& voxel_size_flag,
                       const std::string& surface_flag) {
#ifdef GRAINSHAPE_HAVE_IMAGING // imaging module (issue 9)
  cmd->add_option_function<std::vector<double>>(
         voxel_size_flag,
         [&o, voxel_size_flag](const std::vector<double>& v) {
           if (v.size() == 2) throw CLI::ValidationError(voxel_size_flag, "takes one value or three (x y z), got 2");
           o.voxel_size = v;
         },
         "Labelled images (.tif .mhd .nrrd): voxel size, one value or x y z (default: the file's)")
      ->expected(1, 3)
      ->check(finite_positive());
  cmd->add_option("--min-voxels", o.min_voxels, "Labelled images: skip labels with fewer voxels (default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--labels", o.labels, "Labelled images: only these labels, e.g. 1,2,5 (default all)")->delimiter(',');
  cmd->add_option(surface_flag, o.surface,
                  "Labelled images: surface placement: smooth (default; blurred indicator at the volume-preserving "
                  "level, kept within the voxels), thin_plate (Lempitsky 2010) or staircase (voxel-edge midpoints)")
      ->check(CLI::IsMember({"smooth", "thin_plate", "staircase"}));
  cmd->add_option("--reconstruction", o.reconstruction,
                  "Point clouds (.xyz, .ply without faces): advancing_front (default) or hull")
      ->check(CLI::IsMember({"advancing_front", "hull"}));
  cmd->add_option("--neighbours", o.neighbours, "Point clouds: neighbours for normal estimation (default 18)")
      ->check(CLI::Range(3, 1000));
  cmd->add_option("--xyz-normals", o.xyz_normals,
                  "XYZ point clouds: auto (default: the columns a header comment names nx ny nz, else columns 4-6 of "
                  "6-column files unless they hold integer colours), none, or the 1-based column of nx")
      ->check(CLI::Validator(
          [](const std::string& s) -> std::string {
            if (s == "auto" || s == "none") return {};
            std::size_t used = 0;
            try {
              const int c = std::stoi(s, &used);
              if (used == s.size() && c >= 1 && c <= 1000) return {};
            } catch (const std::exception&) {
            }
            return "expected auto, none or a column number 1..1000, got '" + s + "'";
          },
          "auto|none|COLUMN"));
#else
  (void)cmd;
  (void)o;
  (void)voxel_size_flag;
  (void)surface_flag;
#endif
}

} // namespace grainshape::cli
