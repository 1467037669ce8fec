#pragma once
/// \file export_command.h
/// `grainshape export FILE... --to TARGET --density RHO --units m|mm [--out PATH]`: write meshes or clump
/// files (x,y,z,r CSV) for a DEM/FEM code with the export module (docs/export.md, docs/cli.md), and
/// `grainshape convert IN OUT --to TARGET ...`, the same for one input file.

#include "commands.h"
#include "sample_run.h"

#include <CLI/CLI.hpp>

#include <limits>
#include <string>
#include <vector>

namespace grainshape::cli {

struct ExportCommandOptions {
  std::vector<std::string> files;
  std::string target;                                      ///< --to: a name of grainshape::export_targets() (targets.h)
  double density = std::numeric_limits<double>::quiet_NaN(); ///< --density (required: NaN = missing)
  std::string units;                                       ///< --units of the input (required)
  std::string out_units = "m";                             ///< --out-units of the written file
  std::string out;                                         ///< --out; empty = <stem of first FILE>_<target><ext>
  std::string json_path;                                   ///< --json; empty = no JSON report
  std::string name = "grain";                              ///< --name of templates/bodies
  bool original_pose = false;                              ///< --original-pose
  std::string element = "c3d4";                            ///< abaqus: c3d4 | c3d10
  double element_size = -1;                                ///< abaqus: Mesh_3 element size (input units)
  double young_modulus = std::numeric_limits<double>::quiet_NaN(); ///< abaqus *ELASTIC
  double poisson_ratio = std::numeric_limits<double>::quiet_NaN();
  double ls_spacing = 0;        ///< yade-levelset: grid spacing in the written file's units (0: from d_eq)
  double ls_cells_per_deq = 20; ///< yade-levelset: cells per equivalent diameter when ls_spacing is 0
  int ls_surface_nodes = 0;     ///< yade-levelset: YADE's nSurfNodes (0: about one per cell of surface)
  InputOptions input; ///< images, tetrahedral meshes, point clouds (inputs.h); convert: ConvertOptions::inputs
  RunOptions run;     ///< --jobs, --jsonl, --resume, --quiet, --verbose (export only, not convert --to)
};

/// Registers `export` on `app`; returns it (test ->parsed() after parsing).
CLI::App* add_export_command(CLI::App& app, ExportCommandOptions& options);

/// Adds --to and the export options to the `convert` subcommand (options.files stays empty).
void add_convert_export_options(CLI::App* convert, ExportCommandOptions& options);

/// Runs export: each particle (or clump file) written alone for the target into a scratch folder, in
/// parallel (--jobs), which is its check and its JSONL row; then the batch file of every particle that
/// passed, in input order. One stderr line per particle written (a progress bar and a summary line for
/// many), errors as "grainshape: <file>: <problem>", the JSON report in json_path. Returns 0; 1 for a usage error (unknown target, missing --density/--units);
/// 2 when some input could not be read or written (the other particles are still written).
int run_export(const ExportCommandOptions& options);

/// `convert IN OUT --to TARGET`: run_export of IN into OUT. --repair, --ascii and --binary do not apply
/// (usage error).
int run_convert_export(const ConvertOptions& convert, ExportCommandOptions options);

} // namespace grainshape::cli
