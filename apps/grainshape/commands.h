#pragma once
/// \file commands.h
/// The subcommands of the grainshape tool. Each takes its parsed options and returns the process exit
/// code; none throws: every failure is reported on stderr (and in the JSON report for `info`).

#include "inputs.h"

#include "grainshape/core/io.h"

#include <cmath>
#include <string>
#include <vector>

namespace grainshape::cli {

inline constexpr int exit_success = 0;
inline constexpr int exit_usage = 1; ///< bad command line
inline constexpr int exit_input = 2; ///< some input could not be read, processed or written

/// The tool's version (the CMake project version).
const char* version();

struct InfoOptions {
  std::vector<std::string> files;
  bool repair = false;             ///< repair() each particle; each component is reported as a particle
  bool exact = false;              ///< Arithmetic::Exact for mass properties
  double density = 1.0;            ///< mass per unit volume
  bool self_intersections = true;  ///< run the (costlier) self-intersection check
  /// --strict: refuse what CharacteriseOptions::reorient_inward and ::from_vertices accept: an inward
  /// surface keeps its negative volume and is not characterised, a surface bounding no solid gets no form.
  bool strict = false;
  std::string json_path;           ///< empty = JSON to stdout
  int jobs = 0;                    ///< --jobs: particles in parallel; 0 = every core, 1 = serial
  std::string jsonl_path;          ///< --jsonl: one JSON object per particle, appended as each finishes
  bool resume = false;             ///< --resume: skip the particles jsonl_path already holds
  bool quiet = false;              ///< --quiet: no progress bar, per-particle or summary lines
  bool verbose = false;            ///< --verbose: a summary line per particle even for large runs
  /// Images, tetrahedral meshes, point clouds (imaging module): --voxel-size, --min-voxels, --labels,
  /// --reconstruction, --neighbours (inputs.h).
  InputOptions input;
};

/// `grainshape info FILE...`: JSON report on stdout or json_path, one summary line per particle on stderr.
int run_info(const InfoOptions& options);

/// The roundness part of `characterise` (used only when built with the roundness module).
struct RoundnessCommandOptions {
  bool enabled = true;                   ///< add "curvature" and "roundness" to each particle
  std::string estimator = "jet";         ///< --curvature: meyer | jet
  std::string curvature_out;             ///< --curvature-out: per-vertex PLY/VTK (empty = none)
  std::string angularity_ellipsoid = "inertia"; ///< --angularity-ellipsoid: lsq | inertia | mvee
};

struct CharacteriseCommandOptions {
  InfoOptions info;                         ///< files, repair, exact, density, checks, JSON path
  std::vector<std::string> dims;            ///< dimension sources (empty = min_volume)
  std::vector<std::string> obb_methods;     ///< extra boxes; "all" = every method
  std::vector<std::string> ellipsoid_methods; ///< extra ellipsoids; "all" = every method
  bool bounding_sphere = true;
  bool inscribed_sphere = true;
  bool orientation_tensor = true;
  std::string csv_path; ///< empty = no CSV
  RoundnessCommandOptions roundness;
  double roughness_patch = 0;  ///< --roughness-patch R: patch radius (mesh length units); 0 = no "roughness"
  double roughness_cutoff = 0; ///< --roughness-lc: λc of the smoothed reference surface; 0 = the patch radius
  long long obb_work_budget = 1'000'000; ///< --obb-budget: ObbOptions::work_budget of the exact boxes; 0 = none
  double obb_tolerance = 1e-9;           ///< --obb-tolerance: ObbOptions::relative_tolerance of the exact boxes
};

/// `grainshape characterise FILE...`: the `info` report plus boxes, ellipsoids, spheres, orientation
/// tensor and form indices per particle (docs/cli.md), optionally also as CSV. Unknown method or source
/// names are usage errors.
int run_characterise(const CharacteriseCommandOptions& options);

struct ConvertOptions {
  std::string input;
  std::string output;
  bool repair = false; ///< repair every particle and write all components concatenated into one mesh
  Encoding encoding = Encoding::Default;
  InputOptions inputs;       ///< images, tetrahedral meshes, point clouds (inputs.h)
  std::string format = "ply"; ///< --format of the files written into an output folder: stl | ply | obj
  std::string channel;        ///< height data (roughness module): --channel of a multi-channel file
};

/// `grainshape convert IN OUT`: a surface mesh IN is written to the mesh file OUT. An image, tetrahedral
/// mesh or point cloud IN gives one mesh per label/body in the folder OUT (created; files
/// `<stem of IN>_<particle name>.<format>`), or, when OUT is a mesh file name and there is one particle,
/// that file.
int run_convert(const ConvertOptions& options);

/// The image / tetrahedral mesh / point cloud part of run_convert (convert_particles.cpp).
int run_convert_particles(const ConvertOptions& options);

/// `grainshape formats`: the table of supported_formats() on stdout.
int run_formats();

/// Writes `text` to `path` (binary, truncating); false when the file cannot be written.
bool write_text(const std::string& path, const std::string& text);

/// Prints "grainshape: message" on stderr.
void report_error(const std::string& message);

/// x with 6 significant digits (%.6g), for summary lines.
std::string number(double x);

/// `s` as one CSV field: RFC 4180 quoting where needed.
std::string csv_field(const std::string& s);

/// A finite number as JSON, NaN and ±inf as null (JSON has no non-finite numbers).
inline nlohmann::ordered_json json_number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }

/// `message` as it should follow "grainshape: ": prefixed with "source: " unless it already names source
/// (the library's IOError messages start with the file name).
std::string with_source(const std::string& source, const std::string& message);

} // namespace grainshape::cli
