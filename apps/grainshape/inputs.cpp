#include "inputs.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#include "grainshape/core/remove_unreferenced.h"
#include "grainshape/imaging/load_particles.h"

#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

namespace grainshape::cli {

using Json = nlohmann::ordered_json;

namespace {

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// The JSON entry of each particle's provenance (docs/cli.md), from imaging::load_particles' typed one.
Json info_json(const imaging::ParticleInfo& info, const std::string& name) {
  if (info.image) {
    const imaging::ImageParticleInfo& s = *info.image;
    const imaging::LabelStatistics& st = s.statistics;
    Json j{{"label", st.label},
           {"voxel_count", st.voxel_count},
           {"voxel_volume", s.voxel_volume},
           {"mesh_volume", s.mesh_volume},
           {"surface", imaging::to_string(s.surface)},
           {"under_resolved", s.under_resolved},
           {"touches_border", st.touches_border},
           {"voxel_size", vec3(s.voxel_size)},
           {"box_min", st.box_min},
           {"box_max", st.box_max}};
    if (s.under_resolved)
      j["warning"] = "under-resolved: " + std::to_string(st.voxel_count) + " voxels (below " +
                     std::to_string(imaging::under_resolved_voxels) +
                     "); area, sphericity, curvature and roundness are unreliable (docs/imaging.md)";
    return j;
  }
  if (info.tet) {
    const imaging::TetParticleInfo& t = *info.tet;
    return Json{{"body", name}, // a body's particle is named after it
                {"element_type", t.element_type},
                {"tetrahedra", t.tetrahedra},
                {"tet_volume", t.tet_volume},
                {"surface_volume", t.surface_volume},
                {"inverted_repaired", t.inverted_repaired},
                {"unused_nodes", t.unused_nodes}};
  }
  const imaging::CloudParticleInfo& c = *info.cloud;
  return Json{{"points", c.points},
              {"reconstruction", imaging::to_string(c.method)},
              {"normals", c.normals_estimated ? "estimated" : "file"},
              {"unoriented_normals", c.unoriented_normals},
              {"holes_filled", c.holes_filled},
              {"unused_points", c.unused_points},
              {"max_distance", c.max_distance},
              {"rms_distance", c.rms_distance},
              {"mesh_volume", c.mesh_volume}};
}

// The CLI's InputKind (inputs.h, which builds without the imaging module) mirrors imaging::InputKind.
static_assert(static_cast<int>(InputKind::Mesh) == static_cast<int>(imaging::InputKind::Mesh) &&
              static_cast<int>(InputKind::Image) == static_cast<int>(imaging::InputKind::Image) &&
              static_cast<int>(InputKind::TetMesh) == static_cast<int>(imaging::InputKind::TetMesh) &&
              static_cast<int>(InputKind::PointCloud) == static_cast<int>(imaging::InputKind::PointCloud));

imaging::LoadParticlesOptions library_options(const InputOptions& o) {
  imaging::LoadParticlesOptions r;
  if (o.voxel_size.size() == 1)
    r.voxel_size = Eigen::Vector3d::Constant(o.voxel_size[0]);
  else if (o.voxel_size.size() == 3)
    r.voxel_size = Eigen::Vector3d(o.voxel_size[0], o.voxel_size[1], o.voxel_size[2]);
  else if (!o.voxel_size.empty())
    throw InvalidInputError("--voxel-size takes 1 or 3 values, got " + std::to_string(o.voxel_size.size()));
  r.surfaces.min_voxels = o.min_voxels;
  r.surfaces.labels = o.labels;
  r.surfaces.surface.method = imaging::surface_method_from_string(o.surface);
  r.reconstruction.method = imaging::reconstruction_method_from_string(o.reconstruction);
  r.reconstruction.neighbours = o.neighbours;
  if (o.xyz_normals == "none") {
    r.cloud.xyz_normals = imaging::XyzNormals::None;
  } else if (o.xyz_normals != "auto") {
    r.cloud.xyz_normals = imaging::XyzNormals::Columns;
    r.cloud.normal_column = std::stoi(o.xyz_normals) - 1; // validated by add_input_options
  }
  r.remove_isolated_vertices = o.drop_isolated_vertices;
  return r;
}

} // namespace

InputKind input_kind(const std::string& path) {
  return static_cast<InputKind>(imaging::input_kind(path));
}

LoadedInput load_input(const std::string& path, const InputOptions& options) {
  LoadedInput out;
  std::vector<std::int64_t> isolated;
  imaging::ParticleInput in;
  try {
    in = imaging::load_particles(path, library_options(options));
  } catch (const InvalidInputError& e) { // an option's message (the library's start with the path)
    const std::string m = e.what();
    if (m.rfind(path, 0) == 0) throw;
    throw InvalidInputError(path + ": " + m);
  }
  print_read_warnings(in.warnings);
  out.kind = static_cast<InputKind>(in.kind);
  out.particles = std::move(in.particles);
  out.info_key = in.kind == imaging::InputKind::Mesh ? "" : imaging::to_string(in.kind);
  for (std::size_t i = 0; i < in.info.size(); ++i) {
    isolated.push_back(in.info[i].isolated_vertices_removed);
    if (in.kind == imaging::InputKind::Mesh) continue;
    out.info.push_back(info_json(in.info[i], out.particles[i].name));
  }
  for (std::size_t i = 0; i < out.particles.size(); ++i) {
    const std::int64_t n = isolated[i];
    const Particle& p = out.particles[i];
    if (n > 0)
      std::cerr << "grainshape: warning: " << path << (p.name.empty() ? "" : " [" + p.name + "]") << ": " << n
                << (n == 1 ? " isolated vertex (in no face) ignored\n" : " isolated vertices (in no face) ignored\n");
  }
  return out;
}

void print_read_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "grainshape: warning: " << w << '\n';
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
}

} // namespace grainshape::cli
