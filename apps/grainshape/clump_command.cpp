#include "clump_command.h"

#include "commands.h"

#include "grainshape/clump/clump_quality.h"
#include "grainshape/clump/clump_surface.h"
#include "grainshape/clump/generate_clump.h"
#include "grainshape/clump/union_properties.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>

namespace grainshape::cli {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const Eigen::Vector3d& v) { return Json::array({json_number(v(0)), json_number(v(1)), json_number(v(2))}); }

/// Particle k (0-based) of the run: `path` for the first, `<stem>_<k+1><ext>` after (as --curvature-out).
std::string numbered_path(const std::string& path, std::size_t k) {
  if (k == 0) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "_" + std::to_string(k + 1) + p.extension().string())).string();
}

} // namespace

CLI::App* add_clump_command(CLI::App& app, ClumpCommandOptions& o) {
  CLI::App* c =
      app.add_subcommand("clump", "Build a multi-sphere clump of every particle and report its quality as JSON");
  c->add_option("files", o.files,
                "Mesh files, labelled images, tetrahedral meshes or point clouds (every particle is clumped)")
      ->required();
  c->add_option("--method", o.method, "favier, fm (Ferellec-McDowell), edt (Euclidean distance transform), optimised (default)");
  c->add_option("--spheres", o.spheres, "Number of spheres (fm: upper limit, 0 = none; default 10)");
  c->add_option("--distance", o.distance, "favier: sphere radius from the min (default), mean or max vertex distance");
  // Bad values are usage errors here (exit 1), not input errors of the file; the library checks them again.
  const double big = std::numeric_limits<double>::max();
  c->add_option("--dmin", o.dmin, "fm: skip vertices closer than this to a sphere (default 0)")->check(finite_range(0, big));
  c->add_option("--rmin", o.rmin, "fm/edt: smallest radius (default 0)")->check(finite_range(0, big));
  c->add_option("--rstep", o.rstep, "fm: CLUMP's radius growth step (default 0 = exact)")->check(finite_range(0, big));
  c->add_option("--pmax", o.pmax, "fm: stop at pmax x vertex count spheres (default 1)")->check(finite_range(0, 1, true));
  c->add_option("--seed", o.seed, "fm: vertex order seed (default 5)");
  c->add_option("--div", o.div, "edt: voxels along the shortest bounding-box edge (default 50)")->check(CLI::Range(2, 1 << 20));
  c->add_option("--voxel-size", o.voxel_size, "edt: voxel size, overrides --div")->check(finite_positive());
  c->add_option("--overlap", o.overlap, "edt: overlap in [0,1) (default 0.6)")->check(finite_range(0, 1, false, true));
  c->add_option("--rmax-ratio", o.rmax_ratio, "edt: cap radii at this fraction of the first (default 1)")
      ->check(finite_range(0, 1, true));
  c->add_option("--resolution", o.resolution, "optimised: voxels along the longest edge (default 96)")
      ->check(CLI::Range(8, 1 << 20));
  c->add_option("--restarts", o.restarts, "optimised: k-means starts tried besides the greedy one (default 1; 0 = greedy only)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--kmeans-seed", o.kmeans_seed, "optimised: seed of the k-means++ start (default 1)");
  c->add_flag("--mass-first", o.mass_first, "optimised: skip the surface refinement (the generator before it)");
  c->add_option(
       "--surface-weight", o.surface_weight,
       "optimised: weight of the symmetric difference against the mass terms in the surface refinement's last stage (default 30)")
      ->check(finite_range(0, 1e6));
  c->add_option("--min-radius", o.min_radius, "optimised: smallest sphere radius as a fraction of d_eq (default 0)")
      ->check(finite_range(0, 0.5, false, true));
  c->add_option("--max-overlap", o.max_overlap,
                "optimised: largest overlap depth of two spheres as a fraction of d_eq (default 0 = no limit)")
      ->check(finite_range(0, 1e6));
  c->add_option("--out", o.out_path, "Write the clump as x,y,z,r CSV (particle k > 1 of the run: FILE_k.csv)");
  c->add_option("--surface", o.surface_path,
                "Write the clump's watertight surface (format from the extension; particle k > 1: FILE_k.ext)");
  c->add_option("--json", o.json_path, "Write the JSON report to this file instead of stdout");
  c->add_flag("--no-quality", o.no_quality, "Skip the grid and Hausdorff quality metrics");
  c->add_flag("--timing", o.timing, "Report the generator's wall-clock time as \"seconds\" (the one value that differs between runs)");
  add_input_options(c, o.input, "--image-voxel-size", "--image-surface"); // --voxel-size is edt's, --surface the output
  add_run_options(c, o.run);
  return c;
}

int run_clump(const ClumpCommandOptions& o) {
  std::optional<ClumpMethod> method;
  for (ClumpMethod m : clump_methods())
    if (o.method == to_string(m)) method = m;
  if (!method) {
    std::cerr << "grainshape: --method must be favier, fm, edt or optimised, got '" << o.method << "'\n";
    return exit_usage;
  }
  if (o.distance != "min" && o.distance != "mean" && o.distance != "max") {
    std::cerr << "grainshape: --distance must be min, mean or max, got '" << o.distance << "'\n";
    return exit_usage;
  }
  if (o.spheres < (o.method == "fm" ? 0 : 1)) {
    std::cerr << "grainshape: --spheres must be >= " << (o.method == "fm" ? "0 for fm" : "1") << ", got " << o.spheres
              << '\n';
    return exit_usage;
  }
  if (o.run.resume && o.run.jsonl_path.empty()) {
    report_error("--resume needs --jsonl PATH (the log of the run to resume)");
    return exit_usage;
  }
  ClumpGeneratorOptions go;
  go.favier.spheres = o.spheres;
  go.favier.distance = o.distance == "min"    ? FavierDistance::Min
                       : o.distance == "mean" ? FavierDistance::Mean
                                              : FavierDistance::Max;
  go.ferellec_mcdowell.dmin = o.dmin;
  go.ferellec_mcdowell.rmin = o.rmin;
  go.ferellec_mcdowell.rstep = o.rstep;
  go.ferellec_mcdowell.pmax = o.pmax;
  go.ferellec_mcdowell.seed = o.seed;
  go.ferellec_mcdowell.max_spheres = o.spheres;
  go.edt.spheres = o.spheres;
  go.edt.rmin = o.rmin;
  go.edt.div = o.div;
  go.edt.voxel_size = o.voxel_size;
  go.edt.overlap = o.overlap;
  go.edt.rmax_ratio = o.rmax_ratio;
  go.optimised.spheres = o.spheres;
  go.optimised.resolution = o.resolution;
  go.optimised.restarts = o.restarts;
  go.optimised.seed = o.kmeans_seed;
  go.optimised.surface_refinement = !o.mass_first;
  go.optimised.weights.symmetric_difference = o.surface_weight;
  go.optimised.min_radius_fraction = o.min_radius;
  go.optimised.max_overlap_fraction = o.max_overlap;

  // One particle's row: {"file", "particle", [provenance], "clump"} or {"file", "particle", "error"}.
  auto work = [&](RunItem& it) {
    const Mesh& mesh = it.particle.mesh;
    Json j;
    j["file"] = it.source;
    j["particle"] = it.particle.name;
    if (!it.info_key.empty()) j[it.info_key] = it.info;
    try {
      const auto t0 = std::chrono::steady_clock::now();
      const Clump clump = generate_clump(mesh, *method, go);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const UnionProperties u = union_properties(clump);
      Json c;
      c["method"] = clump.method;
      c["parameters"] = clump.parameters;
      c["spheres"] = clump.size();
      if (o.timing) c["seconds"] = seconds; // opt-in: without it the report is the same bytes on every run
      c["volume"] = json_number(u.volume);
      c["surface_area"] = json_number(u.surface_area);
      c["sphere_volume_sum"] = json_number(u.sphere_volume_sum);
      c["centroid"] = vec(u.centroid);
      c["principal_moments"] = vec(u.principal_moments);
      if (!o.no_quality) {
        const ClumpQuality q = clump_quality(clump, mesh);
        c["particle_volume"] = json_number(q.particle_volume);
        c["volume_error"] = json_number(q.volume_error);
        c["sphere_sum_volume_error"] = json_number(q.sphere_sum_volume_error);
        c["inertia_errors"] = vec(q.moment_errors);
        c["centroid_offset"] = json_number(q.centroid_offset);
        c["volume_outside"] = json_number(q.volume_outside);
        c["volume_uncovered"] = json_number(q.volume_uncovered);
        c["symmetric_difference"] = json_number(q.symmetric_difference);
        c["hausdorff"] = json_number(q.hausdorff);
        c["hausdorff_particle_to_clump"] = json_number(q.hausdorff_particle_to_clump);
        c["hausdorff_clump_to_particle"] = json_number(q.hausdorff_clump_to_particle);
        c["equivalent_diameter"] = json_number(q.equivalent_diameter);
        c["particle_dimensions"] = vec(q.particle_dimensions);
        c["clump_dimensions"] = vec(q.clump_dimensions);
        auto form = [](const AngelidakisIndices& f) {
          return Json{{"flatness", json_number(f.flatness)},
                      {"elongation", json_number(f.elongation)},
                      {"compactness", json_number(f.compactness)},
                      {"class", to_string(f.shape_class)}};
        };
        c["particle_form"] = form(q.particle_form);
        c["clump_form"] = form(q.clump_form);
      }
      // The spheres themselves (x, y, z, r in the particle's frame): what `grainshape report` draws.
      Json xyzr = Json::array();
      for (Eigen::Index k = 0; k < clump.size(); ++k)
        xyzr.push_back(Json::array({json_number(clump.centres(k, 0)), json_number(clump.centres(k, 1)),
                                    json_number(clump.centres(k, 2)), json_number(clump.radii(k))}));
      c["xyzr"] = xyzr;
      if (!o.out_path.empty()) {
        const std::string path = numbered_path(o.out_path, it.particle_number);
        write_clump_csv(clump, path);
      }
      if (!o.surface_path.empty()) {
        const std::string path = numbered_path(o.surface_path, it.particle_number);
        write_mesh(path, clump_surface(clump).mesh);
      }
      j["clump"] = c;
    } catch (const std::exception& e) {
      j.erase("clump");
      j["error"] = with_source(it.source, (it.count > 1 ? it.particle.name + ": " : std::string()) + e.what());
    }
    it.rows = {j};
  };

  Json particles = Json::array(), errors = Json::array();
  std::size_t failed = 0, unread = 0;
  try {
    ParticleRun run(o.run, o.files.size());
    run.run(
        o.files, [&](const std::string& path) { return load_run_items(path, o.input); }, work,
        [&](RunItem& it) {
          if (!it.source_error.empty()) {
            errors.push_back(Json{{"source", it.source}, {"message", it.source_error}});
            ++unread;
            return;
          }
          for (Json& row : it.rows) {
            if (row.contains("error")) {
              ++failed;
              if (!it.restored) run.error(row["error"].get<std::string>());
              errors.push_back(Json{{"source", it.source}, {"message", row["error"]}});
            } else if (it.line && !it.restored) {
              const Json& c = row["clump"];
              run.progress().clear();
              std::fprintf(stderr, "%s%s%s: %s clump, %lld spheres, volume %.6g\n", it.source.c_str(),
                           it.count > 1 ? " " : "", it.count > 1 ? it.particle.name.c_str() : "",
                           c.value("method", "").c_str(), c.value("spheres", 0LL),
                           c["volume"].is_number() ? c["volume"].get<double>() : std::nan(""));
            }
            particles.push_back(std::move(row));
          }
        });
    run.finish("clumped", particles.size(), failed, unread);
  } catch (const IOError& e) {
    report_error(e.what());
    return exit_input;
  }
  // One particle: its report as before (no "particles" list); otherwise every row and the errors.
  Json doc;
  doc["grainshape_version"] = version();
  if (o.files.size() == 1 && particles.size() == 1 && errors.empty()) {
    for (auto it = particles[0].begin(); it != particles[0].end(); ++it) doc[it.key()] = it.value();
  } else if (particles.size() <= 1 && o.files.size() == 1 && !errors.empty()) {
    return exit_input; // the one input or particle failed: its error line is all there is to say
  } else {
    doc["particles"] = std::move(particles);
    doc["errors"] = errors;
  }
  const std::string text = doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
  if (o.json_path.empty()) {
    std::cout << text << std::flush;
  } else if (!write_text_atomic(o.json_path, text)) {
    report_error(o.json_path + ": cannot write the JSON report: " + std::strerror(errno));
    return exit_input;
  }
  return errors.empty() ? exit_success : exit_input;
}

} // namespace grainshape::cli
