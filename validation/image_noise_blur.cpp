// Thesis example 3 (Angelidakis 2021, SHAPE): how image blur and noise bias the form of a particle read
// from a segmented micro-CT image.
//
// A solid ellipsoid with semi-axes 150 × 75 × 105 voxels (voxel size 1; full axes 300 × 150 × 210), turned
// by a fixed rotation of 35° about the axis (1, 2, 3)/√14 so that neither the voxel grid nor a bounding box
// of the image axes is aligned with it, is voxelised (voxel centre inside → 1, else 0), blurred with a
// Gaussian point-spread function of σ_blur = 0 (none), 1, 3, 5 voxels (separable, float, kernel truncated at
// 4σ and normalised), overlaid with seeded white Gaussian noise of σ_noise = 0 … 0.4 of the intensity range
// (0 → 1), and thresholded at 0.5. The binary image is then segmented as a user would: the largest
// 6-connected foreground component is kept (noise speckle elsewhere is dropped) and the background pockets
// it encloses (not 6-connected to the image border) are filled. grainshape::imaging::label_surfaces meshes
// it (marching tetrahedra; vertex placement --surface, default smooth) and grainshape::characterise computes convexity and the dimension-based indices
// from the minimum-volume box and the least-squares and minimum-volume enclosing ellipsoids.
//
// Errors are against the analytic ellipsoid: convexity 1, S, I, L = 150, 210, 300, Krumbein sphericity
// (IS/L²)^(1/3) = 0.35^(1/3), Kong–Fonseca flatness 1 − S/I = 2/7 and elongation 1 − I/L = 0.3.
//
// The image is cropped to the ellipsoid's bounding box plus 4σ_blur + 3 voxels (≤ 352 × 242 × 260 voxels,
// one float array and one byte array, about 110 MB, plus the uint32 LabelImage while meshing); the peak,
// 0.85 GB, is the 6.5-million-triangle mesh of σ_blur 5, σ_noise 0.4 under characterise. Deterministic: one
// fixed seed per (σ_blur, σ_noise), single-threaded; a single case re-run gives the sweep's rows.
//
// Usage: image_noise_blur [OUT.csv [BLUR NOISE]] [--noise-before-blur] [--surface M]  (default: stdout, every case; BLUR
// NOISE runs one case; --noise-before-blur adds the noise to the binary image before the blur).
// Progress goes to stderr.
// CSV: blur_sigma,noise_sigma,voxels,components,kept_voxels,filled_voxels,faces,hull_vertices,source,
//      quantity,value,reference,abs_error,rel_error,seconds
#include <grainshape/form/characterise.h>
#include <grainshape/imaging/label_image.h>
#include <grainshape/imaging/label_surfaces.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace grainshape;

namespace {

using Index = std::int64_t;

struct Grid {
  std::array<Index, 3> n{0, 0, 0};
  [[nodiscard]] Index size() const { return n[0] * n[1] * n[2]; }
  [[nodiscard]] Index at(Index i, Index j, Index k) const { return i + n[0] * (j + n[1] * k); }
};

/// Voxel centres (integer coordinates relative to the ellipsoid's centre at `centre`) inside the rotated
/// ellipsoid x'ᵀ diag(1/a²) x' ≤ 1 with x' = Rᵀ x.
std::vector<float> voxelise(const Grid& g, const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector3d& semi) {
  const Eigen::Matrix3d Q = R * semi.cwiseInverse().cwiseAbs2().asDiagonal() * R.transpose();
  std::vector<float> v(static_cast<std::size_t>(g.size()), 0.0f);
  for (Index k = 0; k < g.n[2]; ++k)
    for (Index j = 0; j < g.n[1]; ++j)
      for (Index i = 0; i < g.n[0]; ++i) {
        const Eigen::Vector3d x = Eigen::Vector3d(double(i), double(j), double(k)) - centre;
        if (x.dot(Q * x) <= 1.0) v[static_cast<std::size_t>(g.at(i, j, k))] = 1.0f;
      }
  return v;
}

/// Normalised sampled Gaussian, taps −r … r with r = ceil(4σ).
std::vector<float> gaussian_kernel(double sigma) {
  const Index r = static_cast<Index>(std::ceil(4 * sigma));
  std::vector<double> w(static_cast<std::size_t>(2 * r + 1));
  double s = 0;
  for (Index t = -r; t <= r; ++t) s += w[static_cast<std::size_t>(t + r)] = std::exp(-0.5 * double(t * t) / (sigma * sigma));
  std::vector<float> f(w.size());
  for (std::size_t t = 0; t < w.size(); ++t) f[t] = static_cast<float>(w[t] / s);
  return f;
}

/// Separable Gaussian blur in place, zero outside the image (the cropped margin is wide enough for the
/// blurred ellipsoid to have decayed there). Each pass convolves whole x-rows at once: along x within a
/// row, along y and z as weighted sums of rows.
void blur(std::vector<float>& v, const Grid& g, double sigma) {
  const std::vector<float> w = gaussian_kernel(sigma);
  const Index r = (Index(w.size()) - 1) / 2, nx = g.n[0], ny = g.n[1], nz = g.n[2];
  std::vector<float> buf;
  // x
  buf.assign(static_cast<std::size_t>(nx + 2 * r), 0.0f);
  for (Index row = 0; row < ny * nz; ++row) {
    float* p = v.data() + row * nx;
    std::copy(p, p + nx, buf.begin() + r);
    for (Index i = 0; i < nx; ++i) {
      float s = 0;
      for (Index t = 0; t <= 2 * r; ++t) s += w[std::size_t(t)] * buf[std::size_t(i + t)];
      p[i] = s;
    }
  }
  // y then z: `lines` rows of length nx, `stride` floats apart, for each of `count` slabs `slab` floats apart.
  const auto pass = [&](Index lines, Index stride, Index count, Index slab) {
    buf.assign(static_cast<std::size_t>((lines + 2 * r) * nx), 0.0f);
    for (Index c = 0; c < count; ++c) {
      float* base = v.data() + c * slab;
      for (Index l = 0; l < lines; ++l) std::copy(base + l * stride, base + l * stride + nx, buf.begin() + (l + r) * nx);
      for (Index l = 0; l < lines; ++l) {
        float* out = base + l * stride;
        std::fill(out, out + nx, 0.0f);
        for (Index t = 0; t <= 2 * r; ++t) {
          const float wt = w[std::size_t(t)];
          const float* in = buf.data() + (l + t) * nx;
          for (Index i = 0; i < nx; ++i) out[i] += wt * in[i];
        }
      }
    }
  };
  pass(ny, nx, nz, nx * ny); // y: for each z-slab, ny rows nx apart
  pass(nz, nx * ny, ny, nx); // z: for each y, nz rows nx·ny apart
}

/// 6-connected flood fill from `seeds` over voxels with mask[v] == from, setting them to `to`.
Index flood(std::vector<std::uint8_t>& mask, const Grid& g, std::vector<Index> stack, std::uint8_t from, std::uint8_t to) {
  Index count = 0;
  for (Index s : stack) mask[std::size_t(s)] = to;
  count += Index(stack.size());
  const Index nx = g.n[0], ny = g.n[1], nz = g.n[2];
  while (!stack.empty()) {
    const Index v = stack.back();
    stack.pop_back();
    const Index i = v % nx, j = (v / nx) % ny, k = v / (nx * ny);
    const auto visit = [&](bool ok, Index u) {
      if (ok && mask[std::size_t(u)] == from) {
        mask[std::size_t(u)] = to;
        ++count;
        stack.push_back(u);
      }
    };
    visit(i > 0, v - 1);
    visit(i + 1 < nx, v + 1);
    visit(j > 0, v - nx);
    visit(j + 1 < ny, v + nx);
    visit(k > 0, v - nx * ny);
    visit(k + 1 < nz, v + nx * ny);
  }
  return count;
}

struct Segmentation {
  Index foreground = 0; ///< voxels above the threshold
  Index components = 0; ///< 6-connected foreground components
  Index kept = 0;       ///< voxels of the largest component
  Index filled = 0;     ///< enclosed background voxels filled
};

/// mask: 1 = foreground after thresholding, 0 = background. On return 1 = particle, 0 = void.
Segmentation segment(std::vector<std::uint8_t>& mask, const Grid& g) {
  Segmentation s;
  // Label components with 2 (visited); remember the largest's seed.
  Index best_seed = -1, best = 0;
  for (Index v = 0; v < g.size(); ++v) {
    if (mask[std::size_t(v)] != 1) continue;
    ++s.components;
    const Index c = flood(mask, g, {v}, 1, 2);
    s.foreground += c;
    if (c > best) best = c, best_seed = v;
  }
  if (best_seed < 0) return s;
  s.kept = flood(mask, g, {best_seed}, 2, 3); // the particle: 3; other speckle stays 2
  // Background (0 or 2) reachable from the border: mark 4.
  for (std::uint8_t& m : mask) m = m == 2 ? 0 : m;
  std::vector<Index> border;
  const Index nx = g.n[0], ny = g.n[1], nz = g.n[2];
  for (Index k = 0; k < nz; ++k)
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i < nx; ++i)
        if ((i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1) && mask[std::size_t(g.at(i, j, k))] == 0) {
          mask[std::size_t(g.at(i, j, k))] = 4;
          border.push_back(g.at(i, j, k));
        }
  flood(mask, g, std::move(border), 0, 4);
  for (std::uint8_t& m : mask) {
    if (m == 0) ++s.filled;
    m = m == 4 ? 0 : 1;
  }
  return s;
}

struct Quantity {
  const char* name;
  double reference;
};

} // namespace

int main(int argc, char** argv) {
  // --noise-before-blur: the other reading of the thesis's protocol — noise added to the binary image,
  // then blurred, then thresholded (the default adds the noise to the blurred image).
  bool noise_first = false;
  imaging::SmoothSurfaceOptions surface; // --surface smooth|thin_plate|staircase (default smooth)
  {
    int k = 1;
    for (int i = 1; i < argc; ++i) {
      if (std::string(argv[i]) == "--noise-before-blur") noise_first = true;
      else if (std::string(argv[i]) == "--surface" && i + 1 < argc) surface.method = imaging::surface_method_from_string(argv[++i]);
      else argv[k++] = argv[i];
    }
    argc = k;
  }
  std::FILE* out = argc > 1 && std::string(argv[1]) != "-" ? std::fopen(argv[1], "w") : stdout;
  const bool one_case = argc > 3;
  const double only_blur = one_case ? std::atof(argv[2]) : 0, only_noise = one_case ? std::atof(argv[3]) : 0;
  if (!out) {
    std::fprintf(stderr, "image_noise_blur: cannot write %s\n", argv[1]);
    return 2;
  }
  const Eigen::Vector3d semi(150, 75, 105);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(35.0 * M_PI / 180.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  // Half-extents of the rotated ellipsoid's axis-aligned box: sqrt(Σ_m (R_im a_m)²).
  const Eigen::Vector3d half = (R.array().square().matrix() * semi.array().square().matrix()).cwiseSqrt();
  const double S = 2 * 75.0, I = 2 * 105.0, L = 2 * 150.0;
  const FormDimensions exact{S, I, L};
  const std::vector<Quantity> dim_quantities = {
      {"krumbein_sphericity", krumbein_sphericity(exact)},
      {"kf_flatness", kong_fonseca(exact).flatness},
      {"kf_elongation", kong_fonseca(exact).elongation},
      {"S", S},
      {"I", I},
      {"L", L},
  };
  CharacteriseOptions co;
  co.obb_methods = {ObbMethod::MinVolume};
  co.dimension_sources = {DimensionSource{DimensionSource::Kind::Box, ObbMethod::MinVolume, EllipsoidMethod::Lsq},
                          DimensionSource{DimensionSource::Kind::Ellipsoid, ObbMethod::MinVolume, EllipsoidMethod::Lsq},
                          DimensionSource{DimensionSource::Kind::Ellipsoid, ObbMethod::MinVolume, EllipsoidMethod::Mvee}};
  co.bounding_sphere = false;
  co.inscribed_sphere = false;
  co.orientation_tensor = false;
  // The hull of a voxel surface has thousands of nearly co-elliptic vertices: MVEE stalls near 1e-5
  // (2e-5 after 100,000 iterations on the clean image); 1e-4 bounds the semi-axes within ~5e-5.
  co.ellipsoid.mvee_tolerance = 1e-4;

  std::fprintf(out, "blur_sigma,noise_sigma,voxels,components,kept_voxels,filled_voxels,faces,hull_vertices,source,quantity,value,"
                    "reference,abs_error,rel_error,seconds\n");
  const double analytic_volume = 4.0 / 3.0 * M_PI * semi.prod();
  for (double sb : {0.0, 1.0, 3.0, 5.0}) {
    if (one_case && sb != only_blur) continue;
    const Index margin = static_cast<Index>(std::ceil(4 * sb)) + 3;
    Grid g;
    Eigen::Vector3d centre;
    for (int a = 0; a < 3; ++a) {
      const Index h = static_cast<Index>(std::ceil(half(a))) + margin;
      g.n[std::size_t(a)] = 2 * h + 1;
      centre(a) = double(h) + 0.25 * (a + 1) / 3.0; // off the lattice: no symmetric voxelisation
    }
    std::vector<float> clean = voxelise(g, centre, R, semi);
    if (sb > 0 && !noise_first) blur(clean, g, sb);
    for (double sn : {0.0, 0.1, 0.2, 0.3, 0.4}) {
      if (sb == 0 && sn > 0) continue; // noise without blur: not in the study
      if (one_case && sn != only_noise) continue;
      const auto t0 = std::chrono::steady_clock::now();
      std::mt19937_64 rng(1000003ull * std::uint64_t(sb * 10) + std::uint64_t(sn * 100));
      std::normal_distribution<float> noise(0.0f, static_cast<float>(sn));
      std::vector<std::uint8_t> mask(clean.size());
      if (noise_first) {
        std::vector<float> noisy = clean;
        if (sn > 0)
          for (float& x : noisy) x += noise(rng);
        if (sb > 0) blur(noisy, g, sb);
        for (std::size_t v = 0; v < noisy.size(); ++v) mask[v] = noisy[v] > 0.5f ? 1 : 0;
      } else {
        for (std::size_t v = 0; v < clean.size(); ++v) mask[v] = (sn > 0 ? clean[v] + noise(rng) : clean[v]) > 0.5f ? 1 : 0;
      }
      const Segmentation seg = segment(mask, g);
      const auto t1 = std::chrono::steady_clock::now();
      imaging::LabelImage image;
      image.dims = g.n;
      image.labels.assign(mask.begin(), mask.end());
      std::vector<std::uint8_t>().swap(mask);
      imaging::LabelSurfaceOptions lo;
      lo.surface = surface;
      imaging::LabelSurfaceResult surf = imaging::label_surfaces(image, lo);
      image.labels = {};
      if (surf.surfaces.size() != 1) {
        std::fprintf(stderr, "image_noise_blur: expected one particle, got %zu\n", surf.surfaces.size());
        return 1;
      }
      const Mesh& mesh = surf.surfaces[0].mesh;
      const auto t2 = std::chrono::steady_clock::now();
      const FormReport rep = characterise(mesh, co);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const auto row = [&](const std::string& source, const char* q, double value, double ref) {
        std::fprintf(out, "%g,%g,%lld,%lld,%lld,%lld,%lld,%lld,%s,%s,%.9g,%.9g,%.6g,%.6g,%.3f\n", sb, sn, (long long)seg.foreground,
                     (long long)seg.components, (long long)seg.kept, (long long)seg.filled, (long long)mesh.num_faces(),
                     (long long)rep.hull.mesh.num_vertices(), source.c_str(), q, value, ref, std::abs(value - ref),
                     std::abs(value - ref) / std::abs(ref), secs);
      };
      row("-", "convexity", rep.convexity, 1.0);
      row("-", "volume", rep.mass.volume, analytic_volume);
      for (const FormSourceResult& f : rep.forms) {
        if (!f.ok()) {
          std::fprintf(stderr, "image_noise_blur: %s failed: %s\n", f.name.c_str(), f.error.c_str());
          continue;
        }
        const FormIndices& fi = *f.value;
        const double values[] = {fi.krumbein_sphericity, fi.kong_fonseca.flatness, fi.kong_fonseca.elongation,
                                 fi.dimensions.S, fi.dimensions.I, fi.dimensions.L};
        for (std::size_t q = 0; q < dim_quantities.size(); ++q) row(f.name, dim_quantities[q].name, values[q], dim_quantities[q].reference);
      }
      std::fflush(out);
      std::fprintf(stderr, "blur %g noise %g: %lld components, %lld faces, %.1f s (segment %.1f s, mesh %.1f s)\n", sb, sn,
                   (long long)seg.components, (long long)mesh.num_faces(), secs, std::chrono::duration<double>(t1 - t0).count(),
                   std::chrono::duration<double>(t2 - t1).count());
    }
  }
  if (out != stdout) std::fclose(out);
  return 0;
}
