#pragma once
/// \file fidelity_command.h
/// `grainshape fidelity FILE... --faces 500,250,... --spheres 50,40,... --method edt,...`: characterise each
/// particle, its convex hull and every simplification level, report every descriptor with its error
/// (JSON, CSV, an SVG chart per descriptor); with `--select --tol volume=0.02,...` find per particle the
/// fewest faces (and spheres per clump method) within the tolerances and write the chosen models
/// (docs/fidelity.md).

#include "inputs.h"
#include "sample_run.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace grainshape::cli {

struct FidelityCommandOptions {
  std::vector<std::string> files;
  std::vector<long> faces = {500, 250, 125, 50, 25};
  std::vector<int> spheres;              ///< empty = no sphere levels
  std::vector<std::string> methods = {"edt"}; ///< clump methods of the sphere levels
  std::string policy = "quadric_volume"; ///< decimation policy
  bool convex = false, isochoric = false, no_hausdorff = false, roundness = false;
  std::vector<std::string> dims = {"min_volume", "ellipsoid_lsq"}; ///< dimension sources
  std::string json_path, csv_path, charts_dir;
  bool select = false;
  bool select_spheres = false; ///< also select spheres per method (implied by --spheres)
  std::string tolerances;   ///< --tol
  long fixed_faces = 0;     ///< cost baseline: 0 = the largest --faces level
  int fixed_spheres = 0;    ///< cost baseline: 0 = the largest --spheres level
  int max_spheres = 200;
  std::string out_dir;      ///< chosen models are written here
  std::string format = "stl";
  long match_level = 0;     ///< --match-distribution: the face level whose models are matched (0 = off)
  int bins = 5;             ///< ternary bins per side
  std::vector<double> sieves; ///< sieve limits (size classes by the intermediate dimension I)
  long sample_size = 0;     ///< 0 = as many as the originals
  bool no_replacement = false;
  std::uint64_t match_seed = 1;
  std::string match_csv;    ///< the selection list as CSV
  InputOptions input;
  RunOptions run; ///< --jobs, --jsonl, --resume, --quiet, --verbose
};

/// Registers the subcommand on `app`.
CLI::App* add_fidelity_command(CLI::App& app, FidelityCommandOptions& options);

/// Runs it. A particle that fails is reported in the JSON and the others go on. Returns 0; 1 for a bad
/// option value (unknown method, policy, source or tolerance name); 2 when some input could not be read
/// or processed, or an output not written.
int run_fidelity(const FidelityCommandOptions& options);

} // namespace grainshape::cli
