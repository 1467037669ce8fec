#pragma once
/// \file roughness_command.h
/// `grainshape roughness FILE...`: form removal, ISO 16610 Gaussian filtering and ISO 25178-2 / ISO 21920-2
/// parameters of height maps and profiles, as JSON (docs/roughness.md, "Command line").

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace grainshape::cli {

struct RoughnessCommandOptions {
  std::vector<std::string> files;
  std::string form = "plane"; ///< none, mean, plane, poly<N>, sphere, cylinder
  double lambda_c = 0;        ///< L-filter cut-off in the file's length unit; 0 = none
  double lambda_s = 0;        ///< S-filter cut-off; 0 = none
  bool periodic = false;      ///< periodic filter edges instead of renormalised ones
  bool robust = false;        ///< robust Gaussian regression L-filter (ISO 16610-71 / -31); needs lambda_c
  int robust_order = 0;       ///< its regression order: 0, 1 (local plane) or 2 (local quadratic); needs robust
  std::string slope = "forward"; ///< forward, common, central, shape (areal); forward, central, seven (profiles)
  std::string json_path;      ///< empty = stdout
  std::string channel;        ///< --channel: name or index of the channel of multi-channel files; empty = the first
  double dx = 0;              ///< --dx: column step of text matrices that state none; 0 = none given
  double dy = 0;              ///< --dy: their row step; 0 = dx
  std::string units;          ///< --units: their length unit
};

/// Registers the subcommand and its options on `app`; returns it (test ->parsed() after parsing).
CLI::App* add_roughness_command(CLI::App& app, RoughnessCommandOptions& options);

/// Runs the command: JSON on stdout or json_path, one summary line per file on stderr, errors as
/// "grainshape: <file>: <problem>". Returns 0, or 2 when a file failed (the others are still reported);
/// a bad --form or --slope is 1 (usage).
int run_roughness(const RoughnessCommandOptions& options);

/// `grainshape convert IN OUT.x3p` for height data (any format of roughness::surface_formats() that is read):
/// roughness::convert_to_x3p. Returns 0, or 2 with "grainshape: <file>: <problem>" on stderr.
int run_convert_surface(const std::string& input, const std::string& output, const std::string& channel);

/// Whether `path` is height data that `convert` should write as X3P (a known height format by content or
/// extension, and not a mesh).
bool is_height_data(const std::string& path);

/// The height-data format table printed by `grainshape formats` after the mesh formats.
void print_surface_formats();

} // namespace grainshape::cli
