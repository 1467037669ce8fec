// grainshape command-line tool: parses the command line and dispatches to commands.cpp.
#include "commands.h"
#include "report_command.h"
#include "inputs.h"
#include "clump_command.h"
#include "export_command.h"
#include "fidelity_command.h"
#include "roughness_command.h"

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <exception>
#include <optional>
#include <iostream>
#include <string>

namespace {

using namespace grainshape::cli;

int run(int argc, char** argv) {
  CLI::App app{"grainshape: shape of 3-D particles (checks, repair, mass properties, convex hull, form)"};
  app.set_version_flag("--version", std::string("grainshape ") + version());
  bool list_formats = false;
  app.add_flag("--formats", list_formats, "List the supported file formats and exit");
  app.require_subcommand(0, 1);

  // The options info and characterise share.
  auto add_info_options = [](CLI::App* cmd, InfoOptions& info, bool& no_self_intersections) {
    cmd->add_option("files", info.files, "Mesh files (each may hold several particles), labelled images, tetrahedral meshes, point clouds")->required();
    cmd->add_flag("--repair", info.repair, "Repair each particle first; every component becomes a particle");
    cmd->add_flag("--exact", info.exact, "Exact rational arithmetic (GMP) for the mass properties");
    cmd->add_option("--density", info.density, "Mass per unit volume (default 1); scales mass and inertia")
        ->check(CLI::Validator(
            [](const std::string& s) -> std::string {
              try {
                std::size_t used = 0;
                const double d = std::stod(s, &used);
                if (used == s.size() && std::isfinite(d) && d > 0) return {};
              } catch (const std::exception&) {
              }
              return "density must be a finite number > 0, got '" + s + "'";
            },
            "POSITIVE"));
    cmd->add_flag("--no-self-intersections", no_self_intersections, "Skip the (costlier) self-intersection test");
    cmd->add_flag("--strict", info.strict,
                  "Do not reverse a closed surface wound inward (its volume stays negative, no form), and give a "
                  "surface that bounds no solid no form from its vertices");
    cmd->add_option("--json", info.json_path, "Write the JSON report to this file instead of stdout");
    cmd->add_option("--jobs,-j", info.jobs, "Particles analysed in parallel (default 0 = every core; 1 = serial); output identical for any value")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--jsonl", info.jsonl_path,
                    "Append one JSON object per particle to this file as each finishes (in input order), with its key");
    cmd->add_flag("--resume", info.resume,
                  "With --jsonl: keep the particles an earlier run of the same command already wrote and do the rest");
    cmd->add_flag("--quiet,-q", info.quiet, "No progress bar, per-particle or summary lines (warnings and errors still)");
    cmd->add_flag("--verbose,-v", info.verbose, "A summary line per particle even for large runs");
    add_input_options(cmd, info.input); // images, tetrahedral meshes, point clouds (inputs.h)
  };

  InfoOptions info;
  bool no_self_intersections = false;
  CLI::App* info_cmd = app.add_subcommand("info", "Check each particle and report its mass properties as JSON");
  add_info_options(info_cmd, info, no_self_intersections);

  CharacteriseCommandOptions characterise;
  bool char_no_self_intersections = false;
  CLI::App* char_cmd = app.add_subcommand(
      "characterise", "The info report plus bounding boxes, ellipsoids, spheres, orientation tensor and form indices");
  char_cmd->alias("characterize");
  add_info_options(char_cmd, characterise.info, char_no_self_intersections);
  char_cmd
      ->add_option("--dims", characterise.dims,
                   "Dimension sources of the form indices, comma-separated (default min_volume): any --obb method, "
                   "ellipsoid_<m> for any --ellipsoid method, or lsq / mvee")
      ->delimiter(',');
  char_cmd
      ->add_option("--obb", characterise.obb_methods,
                   "Extra bounding boxes: aabb, pca, inertia, cgal, min_volume, min_area, min_edge_sum, all")
      ->delimiter(',');
  char_cmd->add_option("--ellipsoid", characterise.ellipsoid_methods, "Extra ellipsoids: lsq, inertia, mvee, all")
      ->delimiter(',');
  char_cmd
      ->add_option("--obb-budget", characterise.obb_work_budget,
                   "Work budget of the exact boxes (min_volume, min_area, min_edge_sum), in cells/pairs/events "
                   "(default 1000000, 0 = unlimited); when it runs out the box has optimality_gap > 0")
      ->check(CLI::NonNegativeNumber);
  char_cmd
      ->add_option("--obb-tolerance", characterise.obb_tolerance,
                   "Relative optimality tolerance of the exact boxes (default 1e-9), in [0, 1)")
      ->check(finite_range(0.0, 0.999999));
  bool no_bounding = false, no_inscribed = false, no_tensor = false;
  char_cmd->add_flag("--no-bounding-sphere", no_bounding, "Skip the minimal bounding sphere");
  char_cmd->add_flag("--no-inscribed-sphere", no_inscribed,
                     "Skip the maximal inscribed sphere (costly for non-convex particles)");
  char_cmd->add_flag("--no-orientation-tensor", no_tensor, "Skip the surface orientation tensor");
  char_cmd->add_option("--csv", characterise.csv_path, "Also write one CSV row per particle to this file");
  bool no_roundness = false;
  char_cmd->add_option("--curvature", characterise.roundness.estimator, "Curvature estimator: jet (default), meyer")
      ->check(CLI::IsMember({"jet", "meyer"}));
  char_cmd->add_option("--curvature-out", characterise.roundness.curvature_out,
                       "Write per-vertex curvature to this .ply/.vtk file (particle k > 1 gets _k before the extension)");
  char_cmd
      ->add_option("--angularity-ellipsoid", characterise.roundness.angularity_ellipsoid,
                   "Ellipsoid of the Harkness-Zervos angularity: inertia (default), lsq, mvee")
      ->check(CLI::IsMember({"inertia", "lsq", "mvee"}));
  char_cmd->add_flag("--no-roundness", no_roundness, "Skip curvature, roundness and angularity");
  char_cmd
      ->add_option("--roughness-patch", characterise.roughness_patch,
                   "Add area-weighted roughness (Sa ... Sdr) over surface patches of this radius (mesh length units)")
      ->check(finite_positive());
  char_cmd
      ->add_option("--roughness-lc", characterise.roughness_cutoff,
                   "Cut-off of the smoothed reference surface for --roughness-patch (default: the patch radius)")
      ->check(finite_positive());

  ReportOptions report;
  CLI::App* report_cmd = app.add_subcommand(
      "report", "Sample statistics, class counts, grading curve and charts of characterise results (JSON or JSONL)");
  report_cmd
      ->add_option("results", report.inputs,
                   "characterise --json reports or --jsonl logs (each file is a series), and clump --json/--jsonl "
                   "results (each clump drawn with its particle)")
      ->required();
  report_cmd
      ->add_option("--out", report.out_dir,
                   "Folder to write (created): summary.json, summary.csv, SVG charts and their PNG copies, index.html")
      ->required();
  report_cmd->add_option("--dims", report.dims,
                         "Dimension source of the sizes and charts (default: the first in each file, e.g. min_volume)");
  bool report_no_meshes = false;
  report_cmd->add_flag("--no-meshes", report_no_meshes,
                       "Do not re-read the particles' surfaces for the 3-D view of index.html (boxes and spheres only)");
  bool report_no_png = false;
  report_cmd->add_flag("--no-png", report_no_png, "Do not write PNG copies of the SVG charts (rsvg-convert)");

  ConvertOptions convert;
  CLI::App* convert_cmd = app.add_subcommand("convert", "Convert a mesh file to another format (height data: to X3P)");
  convert_cmd->add_option("input", convert.input, "Input mesh, labelled image, tetrahedral mesh or point cloud")->required();
  convert_cmd->add_option("output", convert.output, "Output mesh file (format from its extension), or a folder for one mesh per label/body")
      ->required();
  convert_cmd->add_flag("--repair", convert.repair,
                        "Repair each particle; all components are written into the one output mesh");
  bool ascii = false, binary = false;
  CLI::Option* ascii_opt = convert_cmd->add_flag("--ascii", ascii, "ASCII STL/PLY");
  CLI::Option* binary_opt = convert_cmd->add_flag("--binary", binary, "Binary STL/PLY (the default)");
  ascii_opt->excludes(binary_opt);
  add_input_options(convert_cmd, convert.inputs);
  convert_cmd->add_option("--format", convert.format,
                          "Images, tetrahedral meshes, point clouds: format of the meshes written into the output "
                          "folder: ply (default), stl, obj")
      ->check(CLI::IsMember({"ply", "stl", "obj"}));
  convert_cmd->add_option("--channel", convert.channel,
                          "Height data: channel of a multi-channel file (name or index) to write as X3P");

  CLI::App* formats_cmd = app.add_subcommand("formats", "List the supported file formats");
  ClumpCommandOptions clump;
  CLI::App* clump_cmd = add_clump_command(app, clump);
  ExportCommandOptions export_options, convert_export;
  CLI::App* export_cmd = add_export_command(app, export_options);
  add_convert_export_options(convert_cmd, convert_export);
  FidelityCommandOptions fidelity;
  CLI::App* fidelity_cmd = add_fidelity_command(app, fidelity);
  RoughnessCommandOptions roughness;
  CLI::App* roughness_cmd = add_roughness_command(app, roughness);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and --version are "errors" with exit code 0; every real parse error is a usage error.
    const int code = app.exit(e);
    return code == 0 ? exit_success : exit_usage;
  }

  if (list_formats || formats_cmd->parsed()) return run_formats();
  if (report_cmd->parsed()) {
    report.meshes = !report_no_meshes;
    report.png = !report_no_png;
    return run_report(report);
  }
  // --jobs N bounds every thread of the run, the stages inside one particle (jet fits, overlaps, image
  // meshing) included, so --jobs 1 is serial; results are the same for any N.
  std::optional<tbb::global_control> threads;
  const auto limit_threads = [&](int jobs) {
    if (jobs > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(jobs));
  };
  if (info_cmd->parsed()) limit_threads(info.jobs);
  if (char_cmd->parsed()) limit_threads(characterise.info.jobs);
  if (clump_cmd->parsed()) limit_threads(clump.run.jobs);
  if (export_cmd->parsed()) limit_threads(export_options.run.jobs);
  if (fidelity_cmd->parsed()) limit_threads(fidelity.run.jobs);
  if (info_cmd->parsed()) {
    info.self_intersections = !no_self_intersections;
    return run_info(info);
  }
  if (char_cmd->parsed()) {
    characterise.info.self_intersections = !char_no_self_intersections;
    characterise.bounding_sphere = !no_bounding;
    characterise.inscribed_sphere = !no_inscribed;
    characterise.orientation_tensor = !no_tensor;
    characterise.roundness.enabled = !no_roundness;
    return run_characterise(characterise);
  }
  if (clump_cmd->parsed()) return run_clump(clump);
  if (export_cmd->parsed()) return run_export(export_options);
  if (fidelity_cmd->parsed()) return run_fidelity(fidelity);
  if (roughness_cmd->parsed()) return run_roughness(roughness);
  if (convert_cmd->parsed()) {
    convert.encoding = ascii ? grainshape::Encoding::Ascii
                     : binary ? grainshape::Encoding::Binary
                              : grainshape::Encoding::Default;
    if (!convert_export.target.empty()) return run_convert_export(convert, convert_export);
    return run_convert(convert);
  }
  std::cerr << app.help();
  return exit_usage;
}

} // namespace

int main(int argc, char** argv) {
  // The commands report their own failures; this is the last line of defence against a stack trace.
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "grainshape: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "grainshape: unknown error\n";
  }
  return exit_input;
}
