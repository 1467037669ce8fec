#include "clump_command.h"

#include "commands.h"

#include "grainshape/clump/clump_quality.h"
#include "grainshape/clump/clump_surface.h"
#include "grainshape/clump/generate_clump.h"
#include "grainshape/clump/union_properties.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>

namespace grainshape::cli {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const Eigen::Vector3d& v) { return Json::array({json_number(v(0)), json_number(v(1)), json_number(v(2))}); }

} // namespace

CLI::App* add_clump_command(CLI::App& app, ClumpCommandOptions& o) {
  CLI::App* c = app.add_subcommand("clump", "Build a multi-sphere clump of a particle and report its quality as JSON");
  c->add_option("file", o.file,
                "Mesh file, labelled image, tetrahedral mesh or point cloud (its first particle is used)")->required();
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
  c->add_option("--out", o.out_path, "Write the clump as x,y,z,r CSV");
  c->add_option("--surface", o.surface_path, "Write the clump's watertight surface (format from the extension)");
  c->add_option("--json", o.json_path, "Write the JSON report to this file instead of stdout");
  c->add_flag("--no-quality", o.no_quality, "Skip the grid and Hausdorff quality metrics");
  c->add_flag("--timing", o.timing, "Report the generator's wall-clock time as \"seconds\" (the one value that differs between runs)");
  add_input_options(c, o.input, "--image-voxel-size", "--image-surface"); // --voxel-size is edt's, --surface the output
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
  try {
    const LoadedInput input = load_input(o.file, o.input);
    const Mesh& mesh = input.particles.front().mesh;
    const auto t0 = std::chrono::steady_clock::now();
    ClumpGeneratorOptions go;
    go.favier.spheres = o.spheres;
    go.favier.distance = o.distance == "min" ? FavierDistance::Min : o.distance == "mean" ? FavierDistance::Mean : FavierDistance::Max;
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
    const Clump clump = generate_clump(mesh, *method, go);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const UnionProperties u = union_properties(clump);
    Json j;
    j["grainshape_version"] = version();
    j["file"] = o.file;
    j["particle"] = input.particles.front().name;
    if (!input.info.empty()) j[input.info_key] = input.info.front();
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
        return Json{{"flatness", json_number(f.flatness)}, {"elongation", json_number(f.elongation)},
                    {"compactness", json_number(f.compactness)}, {"class", to_string(f.shape_class)}};
      };
      c["particle_form"] = form(q.particle_form);
      c["clump_form"] = form(q.clump_form);
    }
    j["clump"] = c;
    if (!o.out_path.empty()) write_clump_csv(clump, o.out_path);
    if (!o.surface_path.empty()) write_mesh(o.surface_path, clump_surface(clump).mesh);
    const std::string text = j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
    if (o.json_path.empty())
      std::cout << text;
    else {
      std::ofstream f(o.json_path);
      if (!(f << text)) throw IOError(o.json_path + ": cannot write");
    }
    std::fprintf(stderr, "%s: %s clump, %lld spheres, volume %.6g\n", o.file.c_str(), clump.method.c_str(),
                 static_cast<long long>(clump.size()), u.volume);
    return exit_success;
  } catch (const std::exception& e) {
    std::cerr << "grainshape: " << with_source(o.file, e.what()) << '\n';
    return exit_input;
  }
}

} // namespace grainshape::cli
