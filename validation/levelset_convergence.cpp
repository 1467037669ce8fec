// Convergence of YADE's level-set mass properties with the grid spacing (docs/export.md, "YADE level
// sets"): each grain is put in its principal frame, sampled by signed_distance_grid at h = d_eq / c,
// and integrated as YADE 2023.02's LevelSet::init does (yade_levelset_grid_properties; the engine test
// engine.yade.levelset_* checks that YADE's own numbers equal these to rounding). Errors are against the
// mesh (divergence theorem). Writes CSV to stdout:
//   grain, cells_per_d_eq, h_over_d_eq, grid_points, winding_queries, seconds, volume_rel_err,
//   centroid_over_h, centroid_minus_half_over_h, moment_max_rel_err
// usage: levelset_convergence EXAMPLES_DIR [SHARED_DATA_DIR]
#include "grainshape/core/io.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/primitives.h"
#include "grainshape/core/signed_distance_grid.h"
#include "grainshape/core/transforms.h"
#include "grainshape/export/yade_levelset.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

using namespace grainshape;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: levelset_convergence EXAMPLES_DIR [SHARED_DATA_DIR]\n");
    return 1;
  }
  std::vector<std::pair<std::string, Mesh>> grains;
  grains.emplace_back("ellipsoid_1_0.6_0.4", ellipsoid(1, 0.6, 0.4, 5));
  for (int k = 0; k < 5; ++k) {
    const std::string f = std::string(argv[1]) + "/rock_00" + std::to_string(k) + ".ply";
    grains.emplace_back("rock_00" + std::to_string(k), read_mesh(f));
  }
  if (argc > 2)
    for (int k = 0; k < 5; ++k) {
      const std::string f = std::string(argv[2]) + "/synthetic_grains/sh_grain_00" + std::to_string(k) + ".ply";
      if (std::filesystem::exists(f)) grains.emplace_back("sh_grain_00" + std::to_string(k), read_mesh(f));
    }
  std::printf("grain,cells_per_d_eq,h_over_d_eq,grid_points,winding_queries,seconds,volume_rel_err,centroid_over_h,"
              "centroid_minus_half_over_h,moment_max_rel_err\n");
  for (const auto& [name, raw] : grains) {
    const Mesh m = to_principal_axes(raw);
    const MassProperties mp = mass_properties(m);
    const double d_eq = std::cbrt(6 * mp.volume / std::numbers::pi);
    for (double c : {5.0, 7.0, 10.0, 14.0, 20.0, 28.0, 40.0, 56.0, 80.0}) {
      SignedDistanceGridOptions o;
      o.cells_per_d_eq = c;
      const auto t0 = std::chrono::steady_clock::now();
      const SignedDistanceGrid g = signed_distance_grid(m, o);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const LevelSetGridProperties p = yade_levelset_grid_properties(g, 1.5);
      const double h = g.spacing;
      double moment_err = 0;
      for (int a = 0; a < 3; ++a)
        moment_err =
            std::max(moment_err, std::abs(p.inertia(a, a) - mp.principal_moments(a)) / mp.principal_moments(a));
      std::printf("%s,%g,%.6g,%zu,%lld,%.4f,%.6e,%.6e,%.6e,%.6e\n", name.c_str(), c, h / d_eq, g.values.size(),
                  static_cast<long long>(g.winding_queries), seconds, (p.volume - mp.volume) / mp.volume,
                  p.centroid.norm() / h, (p.centroid - Eigen::Vector3d::Constant(h / 2)).norm() / h, moment_err);
      std::fflush(stdout);
    }
  }
  return 0;
}
