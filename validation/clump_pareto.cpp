// Surface fit against mass-property fit of the clump generators (docs/clump.md, "Surface fit"): per
// particle, method and sphere count, clump_quality's symmetric difference, outside and uncovered volumes
// (grid 128) and Hausdorff distance against its volume error and worst principal-moment error. CSV to
// stdout:
//   particle, method, spheres_asked, spheres, seconds, volume_error, worst_moment_error, mass_error,
//   symmetric_difference, outside, uncovered, hausdorff_over_deq
// mass_error = max(|volume_error|, worst_moment_error). Methods: optimised (defaults), optimised_legacy
// (surface_refinement = false: the generator before the surface options), fm
// (Ferellec–McDowell, max_spheres), favier, edt.
// usage: clump_pareto SHARED_DATA_DIR EXAMPLES_DIR [COUNTS (comma list, default 5,10,20,50,100,200)] [PARTICLES] [METHODS]
// (METHODS also takes optimised_<opts>, opts joined by '_': sW symmetric-difference weight, rN resolution,
// pW mass penalty, tX mass tolerance, mN max_sweeps, kN restarts, f0/f1 surface_start, xN relocations, o0/o1 one-sided moves)
#include "grainshape/clump/clump_quality.h"
#include "grainshape/clump/generate_clump.h"
#include "grainshape/core/io.h"
#include "grainshape/core/mass_properties.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace grainshape;

namespace {

std::vector<std::string> split_by(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, sep);)
    if (!t.empty()) out.push_back(t);
  return out;
}
std::vector<std::string> split(const std::string& s) { return split_by(s, ','); }

} // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: clump_pareto SHARED_DATA_DIR EXAMPLES_DIR [COUNTS] [PARTICLES]\n");
    return 1;
  }
  const std::string shared = argv[1], examples = argv[2];
  std::vector<int> counts = {5, 10, 20, 50, 100, 200};
  if (argc > 3) {
    counts.clear();
    for (const auto& c : split(argv[3])) counts.push_back(std::stoi(c));
  }
  const std::vector<std::pair<std::string, std::string>> all = {
      {"rock_000", examples + "/rock_000.ply"},
      {"sh_grain_000", shared + "/synthetic_grains/sh_grain_000.ply"},
      {"Human_femur", shared + "/clump/Human_femur.stl"},
      {"stone_flake_1", shared + "/grains/stone_flake_1.ply"},
  };
  std::vector<std::string> wanted;
  if (argc > 4) wanted = split(argv[4]);
  std::vector<std::string> methods = {"optimised", "optimised_legacy", "fm", "favier", "edt"};
  if (argc > 5) methods = split(argv[5]);
  std::printf("particle,method,spheres_asked,spheres,seconds,volume_error,worst_moment_error,mass_error,"
              "symmetric_difference,outside,uncovered,hausdorff_over_deq\n");
  for (const auto& [name, file] : all) {
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), name) == wanted.end()) continue;
    if (!std::filesystem::exists(file)) {
      std::fprintf(stderr, "skipping %s: %s absent\n", name.c_str(), file.c_str());
      continue;
    }
    const Mesh m = read_mesh(file);
    for (int n : counts)
      for (const std::string& method : methods) {
        ClumpGeneratorOptions go;
        go.set_spheres(n);
        ClumpMethod cm = ClumpMethod::Optimised;
        const std::string& me = method;
        if (me == "optimised_legacy") {
          go.optimised.surface_refinement = false;
        }
        if (me.rfind("optimised_", 0) == 0 && me != "optimised_legacy")
          for (const auto& t : split_by(me.substr(10), '_')) {
            const double v = std::stod(t.substr(1));
            if (t[0] == 's') go.optimised.weights.symmetric_difference = v;
            if (t[0] == 'p') go.optimised.weights.mass_penalty = v;
            if (t[0] == 't') go.optimised.weights.mass_tolerance = v;
            if (t[0] == 'r') go.optimised.resolution = static_cast<int>(v);
            if (t[0] == 'm') go.optimised.max_sweeps = static_cast<int>(v);
            if (t[0] == 'k') go.optimised.restarts = static_cast<int>(v);
            if (t[0] == 'f') go.optimised.surface_start = v != 0;
            if (t[0] == 'x') go.optimised.relocations = static_cast<int>(v);
            if (t[0] == 'o') go.optimised.one_sided_moves = v != 0;
          }
        if (me == "fm") cm = ClumpMethod::FerellecMcDowell;
        if (me == "favier") cm = ClumpMethod::Favier;
        if (me == "edt") cm = ClumpMethod::Edt;
        const auto t0 = std::chrono::steady_clock::now();
        Clump c;
        try {
          c = generate_clump(m, cm, go);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s %s %d: %s\n", name.c_str(), method.c_str(), n, e.what());
          continue;
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const ClumpQuality q = clump_quality(c, m);
        const double worst = q.moment_errors.cwiseAbs().maxCoeff();
        std::printf("%s,%s,%d,%d,%.3f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", name.c_str(), method.c_str(), n,
                    static_cast<int>(c.size()), seconds, q.volume_error, worst,
                    std::max(std::abs(q.volume_error), worst), q.symmetric_difference,
                    q.volume_outside / q.particle_volume, q.volume_uncovered / q.particle_volume,
                    q.hausdorff / q.equivalent_diameter);
        std::fflush(stdout);
      }
  }
  return 0;
}
