// `grainshape convert` (surface meshes; images, tetrahedral meshes and point clouds: convert_particles.cpp)
// and `grainshape formats`.
#include "commands.h"

#include "inputs.h"

#include "grainshape/core/combine.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/repair.h"
#include "roughness_command.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace grainshape::cli {

namespace {
/// STL and the assimp formats hold 32-bit floats: a mesh far from the origin for its size (a scan in
/// survey coordinates) loses its shape silently. Warn when rounding moves a vertex by more than 1e-6 of
/// the bounding-box diagonal (float's own resolution near the origin is ~6e-8 of the coordinates).
void warn_float_rounding(const std::string& path, const Mesh& mesh) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext.empty() || mesh.V.rows() == 0) return;
  ext = ext.substr(1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::vector<FileFormat> formats = supported_formats();
  const auto f = std::find_if(formats.begin(), formats.end(), [&](const FileFormat& x) { return x.extension == ext; });
  if (f == formats.end() || f->double_precision) return;
  double moved = 0;
  for (Eigen::Index i = 0; i < mesh.V.size(); ++i) {
    const double x = mesh.V.data()[i];
    moved = std::max(moved, std::abs(static_cast<double>(static_cast<float>(x)) - x));
  }
  const double diag = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
  if (!(moved > 1e-6 * diag)) return;
  std::cerr << "grainshape: warning: " << path << ": 32-bit float coordinates move vertices by up to " << number(moved)
            << " (" << number(diag > 0 ? moved / diag : 0) << " of the bounding-box diagonal): the mesh lies far "
            << "from the origin for its size; write .ply, .obj or .off (doubles) or move it first\n";
}
} // namespace

int run_convert(const ConvertOptions& options) {
  if (is_height_data(options.input) || !options.channel.empty()) {
    std::string ext = std::filesystem::path(options.output).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".x3p") {
      report_error(with_source(options.input, "height data converts to X3P only: name the output <name>.x3p"));
      return exit_usage;
    }
    return run_convert_surface(options.input, options.output, options.channel);
  }
  if (input_kind(options.input) != InputKind::Mesh) return run_convert_particles(options);
  Mesh mesh;
  std::string note;
  try {
    if (options.repair) {
      std::vector<Mesh> pieces;
      int changes = 0;
      std::vector<std::string> warnings;
      ReadOptions read_options;
      read_options.warnings = &warnings;
      const ParticleSet particles = read_particles(options.input, read_options);
      print_read_warnings(warnings);
      for (const Particle& p : particles) {
        RepairResult r = repair(p.mesh);
        changes += static_cast<int>(r.report.log.size());
        for (Mesh& m : r.meshes) pieces.push_back(std::move(m));
      }
      if (pieces.empty()) throw TopologyError("repair left no component to write");
      mesh = combine(pieces);
      note = ", " + std::to_string(pieces.size()) + " component" + (pieces.size() == 1 ? "" : "s") +
             " after repair (" + std::to_string(changes) + " repair steps)";
    } else {
      std::vector<std::string> warnings;
      ReadOptions read_options;
      read_options.keep_normals = true;
      read_options.warnings = &warnings;
      mesh = read_mesh(options.input, read_options);
      print_read_warnings(warnings);
    }
  } catch (const std::exception& e) {
    report_error(with_source(options.input, e.what()));
    return exit_input;
  }
  try {
    WriteOptions write_options;
    write_options.encoding = options.encoding;
    write_mesh(options.output, mesh, write_options);
  } catch (const std::exception& e) {
    report_error(with_source(options.output, e.what()));
    return exit_input;
  }
  std::cerr << options.input << " -> " << options.output << ": " << mesh.num_vertices() << " V, "
            << mesh.num_faces() << " F" << note << '\n';
  warn_float_rounding(options.output, mesh);
  return exit_success;
}

int run_formats() {
  const std::vector<FileFormat> formats = supported_formats();
  const std::vector<std::string> header = {"extension", "read", "write", "double", "backend", "description"};
  std::vector<std::vector<std::string>> rows;
  auto yes_no = [](bool b) { return std::string(b ? "yes" : "no"); };
  for (const FileFormat& f : formats)
    rows.push_back({f.extension, yes_no(f.readable), yes_no(f.writable), yes_no(f.double_precision), f.backend,
                    f.description});
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& r : rows) width[c] = std::max(width[c], r[c].size());
  }
  auto print = [&](const std::vector<std::string>& r) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) {
      line += r[c];
      if (c + 1 < r.size()) line += std::string(width[c] - r[c].size() + 2, ' ');
    }
    std::cout << line << '\n';
  };
  print(header);
  for (const auto& r : rows) print(r);
  std::cout << std::flush;
  print_surface_formats();
  return exit_success;
}

} // namespace grainshape::cli
