#pragma once
/// \file clump_command.h
/// `grainshape clump FILE... --method favier|fm|edt|optimised ...`: build a multi-sphere clump of every
/// particle, write it as `x,y,z,r` CSV (and optionally its surface), and report its quality as JSON
/// (docs/clump.md); over many particles with --jobs, --jsonl and --resume (sample_run.h).

#include "inputs.h"
#include "sample_run.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace grainshape::cli {

struct ClumpCommandOptions {
  std::vector<std::string> files;
  std::string method = "optimised"; ///< favier, fm, edt, optimised
  int spheres = 10;                 ///< favier/edt/optimised: N; fm: cap (0 = none)
  std::string distance = "min";     ///< favier: min, mean, max
  double dmin = 0, rmin = 0, rstep = 0, pmax = 1; ///< fm (rmin also edt)
  std::uint64_t seed = 5;           ///< fm
  int div = 50;                     ///< edt
  double voxel_size = 0, overlap = 0.6, rmax_ratio = 1; ///< edt
  int resolution = 96;              ///< optimised
  int restarts = 1;                 ///< optimised: k-means starts besides the greedy one
  std::uint64_t kmeans_seed = 1;    ///< optimised: k-means++ seed
  bool mass_first = false;          ///< optimised: no surface refinement (the generator before it)
  double surface_weight = 30;       ///< optimised: weight of the symmetric difference in the refinement
  double min_radius = 0;            ///< optimised: smallest radius / d_eq
  double max_overlap = 0;           ///< optimised: largest overlap depth / d_eq (0 = none)
  std::string out_path;             ///< clump CSV; empty = none; particle k > 1 of the run: FILE_k.ext
  std::string surface_path;         ///< clump surface mesh; empty = none; numbered as out_path
  std::string json_path;            ///< empty = stdout
  bool no_quality = false;          ///< skip the (grid + Hausdorff) quality metrics
  bool timing = false;              ///< report the generator's wall-clock "seconds" (not deterministic)
  InputOptions input;               ///< images (--image-voxel-size, ...), tetrahedral meshes, point clouds
  RunOptions run;                   ///< --jobs, --jsonl, --resume, --quiet, --verbose
};

/// Registers the subcommand and its options on `app`; returns it (test ->parsed() after parsing).
CLI::App* add_clump_command(CLI::App& app, ClumpCommandOptions& options);

/// Runs it: JSON on stdout or json_path (one particle: its report; several: "particles" and "errors"), a
/// line per clump on stderr (or a progress bar and a summary line for many), errors as
/// "grainshape: <file>: <problem>". Returns 0, 1 for a bad --method/--distance, 2 when an input cannot
/// be read or a particle not clumped (the others are still clumped).
int run_clump(const ClumpCommandOptions& options);

} // namespace grainshape::cli
