// `grainshape export` and `grainshape convert --to` (docs/cli.md): the command line of the
// export module. Reads meshes and clump CSV files, writes one engine file (or the format's file set) for
// the whole batch, and reports each particle; a particle that cannot be read or written is reported and
// left out, the others are still written (exit 2 at the end).
#include "export_command.h"

#include "commands.h"

#include "grainshape/analysis/analyse_sample.h"
#include "grainshape/analysis/ordered_parallel.h"
#include "grainshape/clump/clump.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#include "grainshape/export/targets.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>

#include <unistd.h>

namespace grainshape::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json vec(const Eigen::Vector3d& v) { return Json::array({json_number(v(0)), json_number(v(1)), json_number(v(2))}); }
Json mat(const Eigen::Matrix3d& m) {
  Json rows = Json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(vec(m.row(i).transpose()));
  return rows;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool clump_extension(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  return ext == ".csv" || ext == ".txt";
}

/// Content test for files without a .csv/.txt extension: the first line that is not blank or a `#`
/// comment holds exactly four comma-separated numbers.
bool looks_like_clump_csv(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    int fields = 0;
    std::size_t start = 0;
    while (true) {
      const auto comma = line.find(',', start);
      const std::string field = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      try {
        std::size_t used = 0;
        std::stod(field, &used);
        if (field.find_first_not_of(" \t\r", used) != std::string::npos) return false;
      } catch (const std::exception&) {
        return false;
      }
      ++fields;
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return fields == 4;
  }
  return false;
}

using Item = RunItem;

/// Write items (all of one kind) with the target's writer (targets.h).
ExportReport write_items(const ExportTarget& target, const std::vector<const Item*>& items, const std::string& path,
                         const ExportOptions& eo, const ExportTargetOptions& to) {
  ParticleSet ps;
  ClumpSet cs;
  for (const Item* it : items) {
    if (it->is_clump)
      cs.push_back(it->clump);
    else
      ps.push_back(it->particle);
  }
  return write_export(target.name, ps, cs, path, eo, to);
}

/// The key of a clump file: its source and a hash of its spheres (centres, then radii as rows (r, 0, 0)).
Json clump_key(const std::string& source, const Clump& c) {
  Mesh m;
  m.V.resize(2 * c.size(), 3);
  m.V.topRows(c.size()) = c.centres;
  m.V.bottomRows(c.size()).setZero();
  m.V.bottomRows(c.size()).col(0) = c.radii;
  return Json{{"source", source}, {"name", ""}, {"hash", geometry_hash(m)}};
}

Json exported_json(const Item& it, const ExportedParticle& p) {
  return Json{{"source", it.source},
              {"name", it.particle.name},
              {"kind", it.is_clump ? "clump" : "mesh"},
              {"written_as", p.name},
              {"volume", json_number(p.volume)},
              {"mass", json_number(p.mass)},
              {"centroid", vec(p.centroid)},
              {"principal_moments", vec(p.principal_moments)},
              {"elements", p.elements},
              {"pose", Json{{"rotation", mat(p.pose.rotation)}, {"translation", vec(p.pose.translation)}}}};
}

void add_common_options(CLI::App* c, ExportCommandOptions& o) {
  c->add_option("--density", o.density,
                "Mass per unit volume in the written file's units (kg/m^3 for m); required");
  c->add_option("--units", o.units, "Length unit of the input: m or mm; required");
  c->add_option("--out-units", o.out_units, "Length unit of the written file: m (default) or mm");
  c->add_option("--json", o.json_path, "Write the JSON report (pose back, volume, mass, moments) to this file");
  c->add_option("--name", o.name, "Base name of templates/bodies (letters, digits, _; default grain)");
  c->add_flag("--original-pose", o.original_pose,
              "Write particles where they are (textClumps, Polyhedra, VTK, LMGC90, 3DEC, Abaqus); default: "
              "each at its centroid in its principal frame");
  c->add_option("--element", o.element, "abaqus: c3d4 (default) or c3d10");
  c->add_option("--element-size", o.element_size,
                "abaqus: upper bound on the tetrahedra's circumradius (input units; default 1/10 of the "
                "bounding-box diagonal)")
      ->check(finite_positive());
  c->add_option("--young", o.young_modulus, "abaqus: Young's modulus for *ELASTIC (with --poisson)")
      ->check(finite_positive());
  c->add_option("--poisson", o.poisson_ratio, "abaqus: Poisson's ratio for *ELASTIC (with --young), in (-1, 0.5)")
      ->check(finite_range(-1, 0.5, true, true));
  c->add_option("--ls-spacing", o.ls_spacing,
                "yade-levelset: grid spacing in the written file's length unit (default: d_eq / --ls-cells-per-deq)")
      ->check(finite_positive());
  c->add_option("--ls-cells-per-deq", o.ls_cells_per_deq,
                "yade-levelset: grid cells per volume-equivalent diameter (default 20)")
      ->check(finite_positive());
  c->add_option("--ls-surface-nodes", o.ls_surface_nodes,
                "yade-levelset: YADE's nSurfNodes (default: about one per grid cell of surface, at least 102)")
      ->check(CLI::Range(3, 10000000));
}

std::string target_list() { return export_target_names(); }

} // namespace

CLI::App* add_export_command(CLI::App& app, ExportCommandOptions& o) {
  CLI::App* c = app.add_subcommand(
      "export", "Write meshes or clump files (x,y,z,r CSV) for a DEM/FEM code: YADE, LAMMPS, LIGGGHTS, PFC, EDEM, "
                "MercuryDPM, LMGC90, BlazeDEM, 3DEC, Abaqus, VTK");
  c->add_option("files", o.files, "Mesh files (any readable format), labelled images, tetrahedral meshes, point clouds, or clump files (.csv/.txt x,y,z,r)")->required();
  c->add_option("--to", o.target, "Target: " + target_list())->required();
  c->add_option("--out", o.out, "Output file (directory for mercurydpm); default <stem of first FILE>_<target>...");
  add_common_options(c, o);
  add_input_options(c, o.input);
  add_run_options(c, o.run);
  return c;
}

void add_convert_export_options(CLI::App* convert, ExportCommandOptions& o) {
  convert->add_option("--to", o.target,
                      "Write OUT for a DEM/FEM code instead of as a mesh (as `export --to`): " + target_list());
  add_common_options(convert, o);
}

int run_export(const ExportCommandOptions& o) {
  // Usage checks first: nothing is read before the command line is known to be complete.
  const ExportTarget* target = find_export_target(o.target);
  if (target == nullptr) {
    std::cerr << "grainshape: --to must be one of " << target_list() << ", got '" << o.target << "'\n";
    return exit_usage;
  }
  if (o.units.empty()) {
    std::cerr << "grainshape: --units m|mm is required for --to " << o.target
              << " (the length unit of the input; there is no default)\n";
    return exit_usage;
  }
  const std::optional<LengthUnit> in_unit = parse_length_unit(o.units);
  if (!in_unit) {
    std::cerr << "grainshape: --units must be m or mm, got '" << o.units << "'\n";
    return exit_usage;
  }
  const std::optional<LengthUnit> out_unit = parse_length_unit(o.out_units);
  if (!out_unit) {
    std::cerr << "grainshape: --out-units must be m or mm, got '" << o.out_units << "'\n";
    return exit_usage;
  }
  if (std::isnan(o.density)) {
    std::cerr << "grainshape: --density RHO is required for --to " << o.target
              << " (mass per unit volume in the written file's units; there is no default)\n";
    return exit_usage;
  }
  if (!std::isfinite(o.density) || o.density <= 0) {
    std::cerr << "grainshape: --density must be a finite number > 0, got " << o.density << '\n';
    return exit_usage;
  }
  if (o.element != "c3d4" && o.element != "c3d10") {
    std::cerr << "grainshape: --element must be c3d4 or c3d10, got '" << o.element << "'\n";
    return exit_usage;
  }
  if (std::isnan(o.young_modulus) != std::isnan(o.poisson_ratio)) {
    std::cerr << "grainshape: --young and --poisson go together\n";
    return exit_usage;
  }
  ExportOptions eo;
  eo.input_unit = in_unit;
  eo.output_unit = *out_unit;
  eo.density = o.density;
  eo.original_pose = o.original_pose;
  eo.name = o.name;
  ExportTargetOptions to;
  to.abaqus.element = o.element == "c3d10" ? AbaqusElement::C3D10 : AbaqusElement::C3D4;
  to.abaqus.young_modulus = o.young_modulus;
  to.abaqus.poisson_ratio = o.poisson_ratio;
  to.tetrahedra.element_size = o.element_size;
  to.levelset.grid.spacing = o.ls_spacing;
  to.levelset.grid.cells_per_d_eq = o.ls_cells_per_deq;
  to.levelset.surface_nodes = o.ls_surface_nodes;
  try {
    validate_export_options(eo);
  } catch (const std::exception& e) {
    std::cerr << "grainshape: " << e.what() << '\n';
    return exit_usage;
  }

  if (o.run.resume && o.run.jsonl_path.empty()) {
    std::cerr << "grainshape: --resume needs --jsonl PATH (the log of the run to resume)\n";
    return exit_usage;
  }
  Json errors = Json::array();
  bool failed = false;
  std::size_t refused = 0, unread = 0;
  // Read every file; a file that cannot be read (or is the wrong kind for the target) is reported.
  auto load = [&](const std::string& file) -> std::vector<Item> {
    const bool as_clump = clump_extension(file) || (fs::is_regular_file(file) && looks_like_clump_csv(file));
    if (as_clump) {
      if (!target->takes_clumps)
        throw InvalidInputError("--to " + target->name + " takes surface meshes, not clump files (x,y,z,r spheres)");
      std::vector<Item> one(1);
      one[0].is_clump = true;
      one[0].clump = read_clump_csv(file);
      one[0].key = clump_key(file, one[0].clump);
      return one;
    }
    if (!target->takes_meshes)
      throw InvalidInputError("--to " + target->name +
                              " takes clump files (x,y,z,r CSV), not meshes: make one with `grainshape clump " + file +
                              " --out CLUMP.csv`");
    return load_run_items(file, o.input); // meshes, images, tet meshes, point clouds
  };
  // A particle written alone into a scratch folder: its check (the writer refuses it or not) and its row.
  const std::string scratch_name = o.out.empty() ? "particle" + target->suffix : fs::path(o.out).filename().string();
  auto alone = [&](const Item& it) {
    Json row{{"source", it.source}, {"name", it.particle.name}, {"kind", it.is_clump ? "clump" : "mesh"}};
    std::error_code ec;
    const fs::path scratch = fs::temp_directory_path(ec) /
                             ("grainshape_export_" + std::to_string(::getpid()) + "_" + std::to_string(it.ordinal));
    try {
      fs::create_directories(scratch, ec);
      const ExportReport r = write_items(*target, {&it}, (scratch / scratch_name).string(), eo, to);
      Json written = Json::array();
      for (const ExportedParticle& p : r.particles) {
        Json e = exported_json(it, p);
        for (const char* k : {"source", "name", "kind", "written_as"}) e.erase(k);
        written.push_back(std::move(e));
      }
      row["written"] = written;
    } catch (const std::exception& e) {
      row["error"] = with_source(it.source, (it.particle.name.empty() ? "" : it.particle.name + ": ") + e.what());
    }
    fs::remove_all(scratch, ec);
    return row;
  };
  // With --jsonl every particle is checked alone as it is read (in parallel), which is its logged row, so
  // a resumed run skips it; the batch below then holds only the particles that passed. Without a log the
  // batch is written at once and particles are checked alone (in parallel) only when it fails, to find the
  // ones the writer refuses: the writer then runs once per particle, not twice.
  const bool check_each = !o.run.jsonl_path.empty();
  auto work = [&](Item& it) {
    it.rows = {check_each ? alone(it) : Json{{"source", it.source}, {"name", it.particle.name}}};
  };
  std::vector<std::pair<std::size_t, Json>> ordered_errors; // (ordinal, error): written in input order
  auto add_error = [&](std::size_t ordinal, const std::string& source, const std::string& message) {
    ordered_errors.emplace_back(ordinal, Json{{"source", source}, {"message", message}});
    failed = true;
  };
  std::vector<Item> items;
  std::optional<ParticleRun> run;
  try {
    run.emplace(o.run, o.files.size());
    run->keep_geometry(true); // the batch file needs every particle that passed
    run->run(o.files, load, work, [&](Item& it) {
      if (!it.source_error.empty()) {
        add_error(it.ordinal, it.source, it.source_error);
        ++unread;
        return;
      }
      const Json& row = it.rows.front();
      if (row.contains("error")) {
        const std::string message = row["error"].get<std::string>();
        if (!it.restored) run->error(message);
        add_error(it.ordinal, it.source, message);
        ++refused;
        return;
      }
      items.push_back(std::move(it));
    });
  } catch (const IOError& e) {
    std::cerr << "grainshape: " << e.what() << '\n';
    return exit_input;
  }

  std::string out = o.out;
  if (out.empty() && !items.empty()) out = fs::path(items.front().source).stem().string() + target->suffix;

  // VTK takes meshes and clumps: clumps go to <stem>_clumps<ext> when there are meshes too.
  std::vector<std::pair<std::string, std::vector<const Item*>>> groups;
  {
    std::vector<const Item*> meshes, clumps;
    for (const Item& it : items) (it.is_clump ? clumps : meshes).push_back(&it);
    if (!meshes.empty()) groups.emplace_back(out, meshes);
    if (!clumps.empty()) {
      groups.emplace_back(meshes.empty() ? out : export_clumps_path(out), clumps);
    }
  }

  Json particles = Json::array();
  Json files = Json::array();
  Json warnings = Json::array();
  for (auto& [path, group] : groups) {
    ExportReport report;
    std::vector<const Item*> kept = group;
    try {
      report = write_items(*target, kept, path, eo, to);
    } catch (const std::exception& batch_error) {
      std::vector<const Item*> good;
      if (!check_each) { // find the particles the writer refuses: each alone, in parallel
        std::vector<Json> rows(group.size());
        std::size_t next = 0;
        run_in_order<std::size_t>(
            o.run.jobs,
            [&]() -> std::optional<std::size_t> { return next < group.size() ? std::optional(next++) : std::nullopt; },
            [&](std::size_t& i) { rows[i] = alone(*group[i]); }, [](std::size_t&&) {});
        for (std::size_t i = 0; i < group.size(); ++i) {
          if (rows[i].contains("error")) {
            const std::string message = rows[i]["error"].get<std::string>();
            run->error(message);
            add_error(group[i]->ordinal, group[i]->source, message);
            ++refused;
          } else {
            good.push_back(group[i]);
          }
        }
      }
      if (check_each || good.size() == group.size()) { // each alone is fine: the batch itself failed (e.g. the output)
        run->progress().clear();
        std::cerr << "grainshape: " << with_source(path, batch_error.what()) << '\n';
        add_error(std::numeric_limits<std::size_t>::max(), path, with_source(path, batch_error.what()));
        continue;
      }
      kept = good;
      if (kept.empty()) continue;
      try {
        report = write_items(*target, kept, path, eo, to);
      } catch (const std::exception& e) {
        run->progress().clear();
        std::cerr << "grainshape: " << with_source(path, e.what()) << '\n';
        add_error(std::numeric_limits<std::size_t>::max(), path, with_source(path, e.what()));
        continue;
      }
    }
    for (std::size_t i = 0; i < report.particles.size() && i < kept.size(); ++i) {
      const ExportedParticle& p = report.particles[i];
      const Item& it = *kept[i];
      if (it.line)
        std::fprintf(stderr, "%s%s%s: %s %s, volume %.6g %s^3, mass %.6g, principal moments %.6g %.6g %.6g\n",
                     it.source.c_str(), it.particle.name.empty() ? "" : " ", it.particle.name.c_str(),
                     target->name.c_str(), p.name.c_str(), p.volume, unit_symbol(eo.output_unit).c_str(), p.mass,
                     p.principal_moments(0), p.principal_moments(1), p.principal_moments(2));
      particles.push_back(exported_json(it, p));
    }
    for (const std::string& f : report.files) files.push_back(f);
    for (const std::string& w : report.warnings) {
      std::cerr << "grainshape: warning: " << w << '\n';
      warnings.push_back(w);
    }
  }

  run->finish("exported", items.size() + refused, refused, unread);
  std::stable_sort(ordered_errors.begin(), ordered_errors.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [ordinal, e] : ordered_errors) errors.push_back(std::move(e));
  if (!o.json_path.empty()) {
    Json j;
    j["grainshape_version"] = version();
    j["target"] = target->name;
    j["input_unit"] = unit_symbol(*in_unit);
    j["output_unit"] = unit_symbol(*out_unit);
    j["density"] = o.density;
    j["pose_convention"] = "x_original = rotation * x_written + translation (output units)";
    j["files"] = files;
    j["particles"] = particles;
    j["warnings"] = warnings;
    j["errors"] = errors;
    if (!write_text_atomic(o.json_path, j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n")) {
      std::cerr << "grainshape: " << o.json_path << ": cannot write\n";
      return exit_input;
    }
  }
  return failed ? exit_input : exit_success;
}

int run_convert_export(const ConvertOptions& convert, ExportCommandOptions o) {
  if (convert.encoding != Encoding::Default) {
    std::cerr << "grainshape: --ascii/--binary do not apply with --to\n";
    return exit_usage;
  }
  o.files = {convert.input};
  o.out = convert.output;
  o.input = convert.inputs;
  if (convert.repair) {
    std::cerr << "grainshape: --repair does not apply with --to (repair with `grainshape convert --repair` first)\n";
    return exit_usage;
  }
  return run_export(o);
}

} // namespace grainshape::cli
