// Largest inscribed sphere of non-convex grains: the voxel distance field with Nelder–Mead refinement
// (InscribedMethod::DistanceField, the method before the Delaunay bound) against the certified Delaunay
// refinement (InscribedMethod::DelaunayBound), per grain: CPU time, radius, certified upper bound, and
// the rotation spread (each grain is also solved turned by three seeded random rotations).
//
// Both methods return a sphere that lies inside the grain (radius = its centre's distance to the
// surface), so the larger radius is the more accurate one; the Delaunay bound also certifies how far
// from the global maximum it can be.
//
// Usage: inscribed_sphere_speed OUT.csv INPUT... [--limit N] [--rotations R]
//   INPUT: any particle input (meshes, labelled images); --limit N: the first N particles of each input.
// Times are the process CPU seconds of the call (one thread), steadier than wall time on a shared machine.
// CSV: source,name,faces,method,radius,upper_bound,seconds,rotation
#include <grainshape/core/transforms.h>
#include <grainshape/form/inscribed_sphere.h>
#include <grainshape/imaging/load_particles.h>

#include <Eigen/Geometry>

#include <ctime>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace grainshape;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: inscribed_sphere_speed OUT.csv INPUT... [--limit N] [--rotations R]\n");
    return 2;
  }
  std::vector<std::string> inputs;
  long limit = -1;
  int rotations = 0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--limit" && i + 1 < argc) limit = std::stol(argv[++i]);
    else if (a == "--rotations" && i + 1 < argc) rotations = std::stoi(argv[++i]);
    else inputs.push_back(a);
  }
  std::ofstream out(argv[1]);
  out << "source,name,faces,method,radius,upper_bound,seconds,rotation\n";
  out.precision(17);
  std::mt19937_64 rng(20261221);
  double total[2] = {0, 0};
  int grains = 0, better = 0, worse = 0;
  double worst_rel_loss = 0, max_gap = 0;
  for (const std::string& path : inputs) {
    imaging::ParticleInput in;
    try {
      in = imaging::load_particles(path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      continue;
    }
    long count = 0;
    for (const Particle& p : in.particles) {
      if (limit >= 0 && count++ >= limit) break;
      double radius[2] = {0, 0};
      for (int rot = 0; rot <= rotations; ++rot) {
        Mesh mesh = p.mesh;
        if (rot > 0) {
          std::normal_distribution<double> n01;
          const Eigen::Quaterniond q(n01(rng), n01(rng), n01(rng), n01(rng));
          const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
          mesh.V = (mesh.V * R.transpose()).eval();
        }
        const InscribedMethod methods[2] = {InscribedMethod::DistanceField, InscribedMethod::DelaunayBound};
        for (int m = 0; m < 2; ++m) {
          InscribedOptions o;
          o.method = methods[m];
          const std::clock_t t0 = std::clock();
          InscribedSphere s;
          try {
            s = maximal_inscribed_sphere(mesh, o);
          } catch (const std::exception& e) {
            std::fprintf(stderr, "%s %s: %s\n", path.c_str(), p.name.c_str(), e.what());
            continue;
          }
          const double sec = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
          out << '"' << path << "\",\"" << p.name << "\"," << mesh.F.rows() << ',' << to_string(s.method) << ','
              << s.sphere.radius << ',' << s.upper_bound << ',' << sec << ',' << rot << '\n';
          if (rot == 0) {
            total[m] += sec;
            radius[m] = s.sphere.radius;
            if (m == 1) max_gap = std::max(max_gap, (s.upper_bound - s.sphere.radius) / s.sphere.radius);
          }
        }
      }
      ++grains;
      if (radius[1] > radius[0] * (1 + 1e-9)) ++better;
      if (radius[1] < radius[0] * (1 - 1e-9)) {
        ++worse;
        worst_rel_loss = std::max(worst_rel_loss, 1 - radius[1] / radius[0]);
      }
    }
  }
  std::printf("%d grains: distance field %.3f s, Delaunay bound %.3f s (%.1fx faster); Delaunay radius larger on %d, "
              "smaller on %d (worst %.2e relative); largest certified gap %.2e\n",
              grains, total[0], total[1], total[0] / total[1], better, worse, worst_rel_loss, max_gap);
}
