// Writes the large inputs of the throughput benchmark (validation/throughput.cpp) into a folder; they are
// generated, never committed:
//   icosphere_<s>.stl  the unit icosphere subdivided s times (20·4^s faces; s = 8: 1,310,720 faces, 65 MB
//                      binary STL), for `grainshape info` on a million faces;
//   grains_<n>.mhd/.raw  an n³ labelled image (uint16, voxel 0.05 mm) of voxelised, randomly oriented
//                      ellipsoids, one per cell of a lattice of 20-voxel cells, filled in a shuffled order
//                      until `grains` labels are placed (the make_synthetic_sample.py recipe, larger).
// Deterministic: a fixed seed and our own normal deviates (std::normal_distribution's sequence is not
// specified across standard libraries).
// Usage: throughput_inputs OUT_DIR [--subdivisions 8] [--image-size 300] [--grains 3000]
#include "grainshape/core/io.h"
#include "grainshape/core/primitives.h"
#include "grainshape/imaging/image_io.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <random>
#include <string>

namespace {

class Rng {
public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform(double a, double b) { return a + (b - a) * (static_cast<double>(g_() >> 11) * 0x1.0p-53); }
  double gauss(double mu, double sigma) { // Box-Muller
    const double u1 = 1.0 - uniform(0, 1), u2 = uniform(0, 1);
    return mu + sigma * std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }
  std::mt19937_64& engine() { return g_; }

private:
  std::mt19937_64 g_;
};

void write_image(const std::string& path, int n, int grains) {
  using grainshape::imaging::LabelImage;
  const int cell = 20, cells = n / cell;
  if (cells < 1 || grains > cells * cells * cells) {
    std::fprintf(stderr, "throughput_inputs: %d grains do not fit %d^3 cells of %d voxels\n", grains, cells, cell);
    std::exit(1);
  }
  LabelImage image;
  image.dims = {n, n, n};
  image.voxel_size = Eigen::Vector3d::Constant(0.05);
  image.origin = Eigen::Vector3d::Zero();
  image.labels = grainshape::imaging::LabelArray(static_cast<std::size_t>(n) * n * n, 0, 2);
  std::vector<int> order(static_cast<std::size_t>(cells) * cells * cells);
  std::iota(order.begin(), order.end(), 0);
  Rng rng(20261221);
  for (std::size_t i = order.size(); i > 1; --i) // Fisher-Yates with our own uniform deviates
    std::swap(order[i - 1], order[static_cast<std::size_t>(rng.uniform(0, 1) * static_cast<double>(i))]);
  std::sort(order.begin(), order.begin() + grains); // labels in lattice order
  for (int g = 0; g < grains; ++g) {
    const int c = order[static_cast<std::size_t>(g)];
    const int ci = c % cells, cj = (c / cells) % cells, ck = c / (cells * cells);
    const double d_eq = std::clamp(std::exp(rng.gauss(std::log(13.0), 0.15)), 10.0, 16.5);
    const double flat = rng.uniform(0.45, 1.0), elong = rng.uniform(0.45, 1.0);
    double a = d_eq / 2 / std::cbrt(flat * elong * elong);
    const double b = a * elong, cc = a * elong * flat;
    a = std::min(a, cell / 2 - 0.8);
    Eigen::Quaterniond q(rng.gauss(0, 1), rng.gauss(0, 1), rng.gauss(0, 1), rng.gauss(0, 1));
    q.normalize();
    const Eigen::Matrix3d R = q.toRotationMatrix();
    Eigen::Vector3d centre;
    for (int k = 0; k < 3; ++k) centre[k] = (cell - 1) / 2.0 + rng.uniform(-0.5, 0.5);
    for (int z = 0; z < cell; ++z)
      for (int y = 0; y < cell; ++y)
        for (int x = 0; x < cell; ++x) {
          const Eigen::Vector3d p = R.transpose() * (Eigen::Vector3d(x, y, z) - centre); // body frame
          if ((p[0] / a) * (p[0] / a) + (p[1] / b) * (p[1] / b) + (p[2] / cc) * (p[2] / cc) > 1) continue;
          const std::size_t idx =
              static_cast<std::size_t>(ci * cell + x) +
              static_cast<std::size_t>(n) * (static_cast<std::size_t>(cj * cell + y) +
                                             static_cast<std::size_t>(n) * static_cast<std::size_t>(ck * cell + z));
          image.labels[idx] = static_cast<std::uint32_t>(g + 1);
        }
  }
  grainshape::imaging::write_metaimage(path, image, false);
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: throughput_inputs OUT_DIR [--subdivisions 8] [--image-size 300] [--grains 3000]\n");
    return 1;
  }
  const std::string out = argv[1];
  int subdivisions = 8, size = 300, grains = 3000;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (flag == "--subdivisions") subdivisions = v;
    else if (flag == "--image-size") size = v;
    else if (flag == "--grains") grains = v;
    else {
      std::fprintf(stderr, "throughput_inputs: unknown option %s\n", flag.c_str());
      return 1;
    }
  }
  std::filesystem::create_directories(out);
  if (subdivisions >= 0) {
    const std::string stl = out + "/icosphere_" + std::to_string(subdivisions) + ".stl";
    grainshape::write_mesh(stl, grainshape::icosphere(1.0, subdivisions));
    std::printf("%s\n", stl.c_str());
  }
  if (grains > 0) {
    const std::string mhd = out + "/grains_" + std::to_string(size) + ".mhd";
    write_image(mhd, size, grains);
    std::printf("%s\n", mhd.c_str());
  }
  return 0;
}
