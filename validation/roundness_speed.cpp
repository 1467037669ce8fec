// Cost of the roundness stage per grain, and the agreement of the signed-cone Harkness–Zervos overlap with
// the exact corefinement it replaces as the default (docs/roundness.md, "Harkness–Zervos by signed cones").
//
//   roundness_speed OUT.csv [SHARED_DATA_DIR [SAMPLE_IMAGE]]
//
// Timing set: a 20,480-face ellipsoid 3×2×1 and sphere (icosphere level 5), a subdivided cube, a torus (not
// star-shaped about its centre), the shared real grains (a sand grain, a synthetic rock, the scanned stone
// flake) and three labels of the bundled synthetic sample image (smooth voxel surfaces). Per grain, best of 3:
//   jet curvature on 1 thread (CPU, wall) and on every thread (wall), Meyer curvature (CPU),
//   roundness + Kong–Fonseca against the inscribed sphere (computed once, not timed) (CPU),
//   Harkness–Zervos by corefinement (CPU) and by signed cones on 1 thread (CPU, wall) and on every thread (wall),
// the ratios, the overlap of both and their difference relative to V(E), and whether 1 and every thread
// gave the same bits (jet and cones). Times are of one process on the shared 2-core machine: compare
// columns of one row, not rows of different runs.
#include <grainshape/core/io.h>
#include <grainshape/core/primitives.h>
#include <grainshape/core/transforms.h>
#include <grainshape/form/ellipsoid_fit.h>
#include <grainshape/form/inscribed_sphere.h>
#include <grainshape/imaging/load_particles.h>
#include <grainshape/roundness/angularity.h>
#include <grainshape/roundness/curvature.h>
#include <grainshape/roundness/roundness.h>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace grainshape;

namespace {

struct Timing {
  double wall = std::numeric_limits<double>::infinity(), cpu = std::numeric_limits<double>::infinity();
};

/// Best of `runs` of f: wall clock and process CPU time (all threads).
Timing best_of(int runs, const std::function<void()>& f) {
  Timing t;
  for (int r = 0; r < runs; ++r) {
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    t.wall = std::min(t.wall, wall);
    t.cpu = std::min(t.cpu, cpu);
  }
  return t;
}

struct Grain {
  std::string name, kind;
  Mesh mesh;
};

bool same_bits(const Curvature& a, const Curvature& b) {
  return a.H == b.H && a.K == b.K && a.k1 == b.k1 && a.k2 == b.k2 && a.normal == b.normal && a.d1 == b.d1 &&
         a.d2 == b.d2;
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: roundness_speed OUT.csv [SHARED_DATA_DIR [SAMPLE_IMAGE]]\n");
    return 1;
  }
  const std::string shared = argc > 2 ? argv[2] : GRAINSHAPE_SHARED_DATA_DIR;
  const std::string sample = argc > 3 ? argv[3] : GRAINSHAPE_SAMPLE_IMAGE;
  const int threads = tbb::info::default_concurrency();

  std::vector<Grain> grains;
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  grains.push_back({"ellipsoid 3x2x1", "synthetic", transformed(ellipsoid(3, 2, 1, 5), R, Eigen::Vector3d(1, 2, 3))});
  grains.push_back({"sphere", "synthetic", icosphere(1, 5)});
  grains.push_back({"cube", "synthetic", transformed(box(2, 2, 2, 32), R, Eigen::Vector3d::Zero())});
  grains.push_back({"torus 3x1", "synthetic", torus(3, 1, 120, 40)});
  for (const char* f :
       {"synthetic_grains/sh_grain_000.ply", "synthetic_grains/rock_000.ply", "grains/stone_flake_1.ply"}) {
    const std::string path = shared + "/" + f;
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "skipping %s (absent)\n", path.c_str());
      continue;
    }
    grains.push_back({std::filesystem::path(f).stem().string(), "shared", read_mesh(path)});
  }
  if (std::filesystem::exists(sample)) {
    imaging::LoadParticlesOptions lo;
    lo.surfaces.labels = {1, 72, 144};
    const imaging::ParticleInput in = imaging::load_particles(sample, lo);
    for (const Particle& p : in.particles) grains.push_back({"sample " + p.name, "image", p.mesh});
  }

  std::ofstream out(argv[1]);
  out << "grain,kind,faces,vertices,threads,jet_cpu_1t,jet_wall_1t,jet_wall_nt,jet_same_bits,meyer_cpu,roundness_kf_"
         "cpu,"
         "hz_corefine_cpu,hz_cones_cpu_1t,hz_cones_wall_1t,hz_cones_wall_nt,cones_same_bits,corefine_over_cones_1t,"
         "corefine_over_cones_nt,overlap_corefine,overlap_cones,overlap_diff_over_ve,corefine_error,"
         "stage_corefine_cpu_1t,stage_cones_wall_nt\n";
  for (const Grain& g : grains) {
    std::fprintf(stderr, "%s (%ld faces)\n", g.name.c_str(), static_cast<long>(g.mesh.num_faces()));
    Curvature jet1, jetn;
    Timing jet_1t, jet_nt, meyer_t, round_t, core_t, cones_1t, cones_nt;
    {
      const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      jet_1t = best_of(3, [&] { jet1 = compute_curvature(g.mesh); });
    }
    jet_nt = best_of(3, [&] { jetn = compute_curvature(g.mesh); });
    CurvatureOptions mo;
    mo.estimator = CurvatureEstimator::Meyer;
    meyer_t = best_of(3, [&] { (void)compute_curvature(g.mesh, mo); });
    // Roundness and Kong–Fonseca against the inscribed sphere, which characterise computes in the form
    // stage: computed once here, outside the timing.
    double r_in = 0;
    try {
      r_in = maximal_inscribed_sphere(g.mesh).sphere.radius;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "  no inscribed sphere: %s\n", e.what());
    }
    if (r_in > 0) {
      RoundnessOptions ro;
      ro.inscribed_radius = r_in;
      round_t = best_of(3, [&] {
        (void)roundness(g.mesh, jetn, ro);
        (void)kong_fonseca_angularity(g.mesh, jetn, r_in, ro.corner_tolerance);
      });
    } else {
      round_t = {0, 0};
    }
    HarknessZervosOptions ho;
    ho.fitted = fit_ellipsoid(g.mesh, ho.ellipsoid);
    HarknessZervosAngularity exact, cones1, conesn;
    std::string corefine_error;
    ho.method = OverlapMethod::Corefinement;
    try {
      core_t = best_of(g.mesh.num_faces() > 50000 ? 1 : 3, [&] { exact = harkness_zervos_angularity(g.mesh, ho); });
    } catch (const std::exception& e) {
      corefine_error = e.what();
      core_t = {std::nan(""), std::nan("")};
    }
    ho.method = OverlapMethod::Cones;
    {
      const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      cones_1t = best_of(3, [&] { cones1 = harkness_zervos_angularity(g.mesh, ho); });
    }
    cones_nt = best_of(3, [&] { conesn = harkness_zervos_angularity(g.mesh, ho); });
    const bool ok = corefine_error.empty();
    const double diff = ok ? (conesn.overlap_volume - exact.overlap_volume) / exact.ellipsoid_volume : std::nan("");
    std::replace(corefine_error.begin(), corefine_error.end(), ',', ';');
    char line[2048];
    std::snprintf(
        line, sizeof line,
        "%s,%s,%ld,%ld,%d,%.5f,%.5f,%.5f,%d,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%d,%.2f,%.2f,%.17g,%.17g,%.3g,%s,%.5f,%.5f\n",
        g.name.c_str(), g.kind.c_str(), static_cast<long>(g.mesh.num_faces()), static_cast<long>(g.mesh.num_vertices()),
        threads, jet_1t.cpu, jet_1t.wall, jet_nt.wall, same_bits(jet1, jetn) ? 1 : 0, meyer_t.cpu, round_t.cpu,
        core_t.cpu, cones_1t.cpu, cones_1t.wall, cones_nt.wall, cones1.overlap_volume == conesn.overlap_volume ? 1 : 0,
        core_t.cpu / cones_1t.cpu, core_t.cpu / cones_nt.wall, ok ? exact.overlap_volume : std::nan(""),
        conesn.overlap_volume, diff, corefine_error.c_str(), jet_1t.cpu + round_t.cpu + core_t.cpu,
        jet_nt.wall + round_t.cpu + cones_nt.wall);
    out << line;
    out.flush();
    std::fputs(line, stderr);
  }
  return 0;
}
