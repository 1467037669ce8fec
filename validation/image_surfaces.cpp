// Surfaces of labelled voxels against the grain they sample: voxelised ellipsoids of any orientation.
//
// Each case is a solid ellipsoid with semi-axes (a, b, c) = s·(2.5, 1.5, 1) or s·(2, 1.5, 1) voxels
// (the smallest semi-axis s = 1.5 … 20, so a = 3 … 50), turned by a seeded random rotation and shifted
// by a seeded sub-voxel offset, voxelised centre-in-solid into a binary image (voxel size 1, or the
// anisotropic 1 × 1 × 1.5 of the `aniso` family). Its surface is computed by every
// grainshape::imaging::SurfaceMethod and, when `peers/` meshes are given, read from the peers' files
// (validation/image_surfaces_peers.py: skimage marching cubes raw and Gaussian σ = 1, VTK discrete
// flying edges), and every surface is measured by the same grainshape functions against the analytic
// ellipsoid:
// - area (Gauss–Legendre × trapezoid quadrature of |r_θ × r_φ|), volume 4/3 πabc, Wadell sphericity
//   (36πV²)^(1/3)/A from those two, convexity V/V_hull (truth 1);
// - the integral of the mean curvature ∫H dA (same quadrature, H from the fundamental forms), against
//   grainshape's jet curvature Σ H_i A_i;
// - Wadell roundness against that of a fine analytic mesh (icosphere level 5, 20,480 faces, scaled);
// - CPU seconds of the surface alone (ours; the peers' times are the peers' script's).
//
// Usage: image_surfaces [OUT.csv] [--write-images DIR [--images-only]] [--peers DIR] [--quick] [--sizes S,...]
//                       [--family F] [--sigmas S,...] [--no-thin-plate]
//   --write-images DIR  also writes each case's binary image as DIR/<case>.mhd (for the peers' script);
//                       with --images-only nothing else
//   --peers DIR         measures DIR/<case>.<peer>.ply for peer in skimage_raw, skimage_gauss1, vtk_flying_edges
//   --quick             three sizes only (2, 8, 20), one orientation each
//   --sizes, --family   only these smallest semi-axes / this family (5:3:2, 4:3:2, aniso)
//   --sigmas            also the Smooth method with these blur sigmas (rows "smooth_sigma<S>")
//   --no-thin-plate     skip the (slow) ThinPlate method
// CSV: case,family,a,b,c,voxels,method,faces,area_err,volume_err,sphericity,sphericity_true,
//      sphericity_err,convexity,total_H_err,roundness,roundness_ref,roundness_err,seconds
#include <grainshape/core/convex_hull.h>
#include <grainshape/core/io.h>
#include <grainshape/core/mass_properties.h>
#include <grainshape/core/primitives.h>
#include <grainshape/core/transforms.h>
#include <grainshape/imaging/image_io.h>
#include <grainshape/imaging/label_surfaces.h>
#include <grainshape/roundness/curvature.h>
#include <grainshape/roundness/roundness.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace grainshape;

namespace {

struct Analytic {
  double area = 0, volume = 0, total_H = 0;
};

/// Area and ∫H dA of the ellipsoid (a sinθ cosφ, b sinθ sinφ, c cosθ) by Gauss–Legendre in θ (n nodes)
/// and the trapezoid rule in φ (2n nodes, spectrally accurate for periodic integrands).
Analytic analytic(double a, double b, double c, int n = 160) {
  // Gauss–Legendre nodes on [-1, 1] by Newton on P_n.
  std::vector<double> x(static_cast<std::size_t>(n)), w(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[static_cast<std::size_t>(i)] = z;
    w[static_cast<std::size_t>(i)] = 2 / ((1 - z * z) * dp * dp);
  }
  Analytic r;
  r.volume = 4.0 / 3.0 * M_PI * a * b * c;
  const int m = 2 * n;
  for (int i = 0; i < n; ++i) {
    const double th = 0.5 * M_PI * (x[static_cast<std::size_t>(i)] + 1), wt = 0.5 * M_PI * w[static_cast<std::size_t>(i)];
    for (int j = 0; j < m; ++j) {
      const double ph = 2 * M_PI * j / m, wp = 2 * M_PI / m;
      const double st = std::sin(th), ct = std::cos(th), sp = std::sin(ph), cp = std::cos(ph);
      const Eigen::Vector3d rt(a * ct * cp, b * ct * sp, -c * st), rp(-a * st * sp, b * st * cp, 0);
      const Eigen::Vector3d rtt(-a * st * cp, -b * st * sp, -c * ct), rtp(-a * ct * sp, b * ct * cp, 0),
          rpp(-a * st * cp, -b * st * sp, 0);
      const Eigen::Vector3d nn = rt.cross(rp);
      const double dA = nn.norm();
      if (dA == 0) continue;
      const Eigen::Vector3d nu = nn / dA; // outward for θ ∈ (0, π)
      const double E = rt.dot(rt), F = rt.dot(rp), G = rp.dot(rp);
      const double L = rtt.dot(nu), M = rtp.dot(nu), N = rpp.dot(nu);
      const double H = -(E * N - 2 * F * M + G * L) / (2 * (E * G - F * F)); // > 0 on a convex surface
      r.area += wt * wp * dA;
      r.total_H += wt * wp * dA * H;
    }
  }
  return r;
}

struct Case {
  std::string name, family;
  Eigen::Vector3d semi;
  Eigen::Matrix3d R;
  Eigen::Vector3d offset, voxel{1, 1, 1};
};

imaging::LabelImage voxelise(const Case& k) {
  const Eigen::Matrix3d Q = k.R * k.semi.cwiseInverse().cwiseAbs2().asDiagonal() * k.R.transpose();
  const double rmax = k.semi.maxCoeff();
  imaging::LabelImage im;
  Eigen::Vector3d lo;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t half = static_cast<std::int64_t>(std::ceil(rmax / k.voxel[a])) + 3;
    im.dims[static_cast<std::size_t>(a)] = 2 * half + 1;
    lo[a] = -static_cast<double>(half) * k.voxel[a];
  }
  im.voxel_size = k.voxel;
  im.origin = lo;
  im.labels.assign(static_cast<std::size_t>(im.num_voxels()), 0);
  for (std::int64_t z = 0; z < im.dims[2]; ++z)
    for (std::int64_t y = 0; y < im.dims[1]; ++y)
      for (std::int64_t x = 0; x < im.dims[0]; ++x) {
        const Eigen::Vector3d p = im.position(double(x), double(y), double(z)) - k.offset;
        if (p.dot(Q * p) <= 1.0) im.labels.set(im.index(x, y, z), 1);
      }
  return im;
}

struct Reference {
  Analytic exact;
  double sphericity = 0, roundness = 0;
};

double wadell(const Mesh& m) {
  const Curvature c = compute_curvature(m);
  return roundness(m, c).wadell;
}

void measure(std::FILE* out, const Case& k, std::int64_t voxels, const std::string& method, const Mesh& m,
             const Reference& ref, double seconds) {
  const double V = signed_volume(m), A = surface_area(m);
  const double sph = std::cbrt(36 * M_PI * V * V) / A;
  const double conv = convexity(m);
  const Curvature cu = compute_curvature(m);
  const CurvatureSummary su = summarise(cu);
  double rd = std::nan("");
  try {
    rd = roundness(m, cu).wadell;
  } catch (const std::exception&) {
  }
  std::fprintf(out, "%s,%s,%.4f,%.4f,%.4f,%lld,%s,%lld,%.6g,%.6g,%.6f,%.6f,%.6g,%.6f,%.6g,%.4f,%.4f,%.4f,%.6g\n",
               k.name.c_str(), k.family.c_str(), k.semi[0], k.semi[1], k.semi[2], static_cast<long long>(voxels),
               method.c_str(), static_cast<long long>(m.F.rows()), A / ref.exact.area - 1, V / ref.exact.volume - 1,
               sph, ref.sphericity, sph - ref.sphericity, conv, su.total_H / ref.exact.total_H - 1, rd, ref.roundness,
               rd - ref.roundness, seconds);
  std::fflush(out);
}

} // namespace

int main(int argc, char** argv) {
  std::string out_path, images_dir, peers_dir, family;
  bool quick = false, thin_plate = true, images_only = false;
  std::vector<double> only_sizes, sigmas;
  auto list = [](const std::string& t) {
    std::vector<double> v;
    std::size_t p = 0;
    while (p < t.size()) {
      const std::size_t q = t.find(',', p);
      v.push_back(std::stod(t.substr(p, q == std::string::npos ? std::string::npos : q - p)));
      if (q == std::string::npos) break;
      p = q + 1;
    }
    return v;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--write-images" && i + 1 < argc) images_dir = argv[++i];
    else if (a == "--peers" && i + 1 < argc) peers_dir = argv[++i];
    else if (a == "--quick") quick = true;
    else if (a == "--sizes" && i + 1 < argc) only_sizes = list(argv[++i]);
    else if (a == "--sigmas" && i + 1 < argc) sigmas = list(argv[++i]);
    else if (a == "--family" && i + 1 < argc) family = argv[++i];
    else if (a == "--no-thin-plate") thin_plate = false;
    else if (a == "--images-only") images_only = true;
    else out_path = a;
  }
  std::FILE* out = out_path.empty() ? stdout : std::fopen(out_path.c_str(), "w");
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", out_path.c_str());
    return 2;
  }
  std::fprintf(out, "case,family,a,b,c,voxels,method,faces,area_err,volume_err,sphericity,sphericity_true,"
                    "sphericity_err,convexity,total_H_err,roundness,roundness_ref,roundness_err,seconds\n");
  std::vector<double> sizes = !only_sizes.empty() ? only_sizes
                              : quick             ? std::vector<double>{2, 8, 20}
                                                  : std::vector<double>{1.5, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20};
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Case> cases;
  for (const char* fam : {"5:3:2", "4:3:2", "aniso"})
    if (family.empty() || family == fam)
    for (double s : sizes)
      for (int rep = 0; rep < (quick ? 1 : 2); ++rep) {
        Case k;
        k.family = fam;
        const std::string f = fam;
        k.semi = f == "4:3:2" ? Eigen::Vector3d(2 * s, 1.5 * s, s) : Eigen::Vector3d(2.5 * s, 1.5 * s, s);
        if (f == "aniso") k.voxel = Eigen::Vector3d(1, 1, 1.5);
        k.R = Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized().toRotationMatrix();
        k.offset = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        char name[64];
        std::snprintf(name, sizeof name, "%s_s%g_r%d", f == "5:3:2" ? "e532" : f == "4:3:2" ? "e432" : "aniso", s, rep);
        k.name = name;
        cases.push_back(k);
      }
  for (const Case& k : cases) {
    std::fprintf(stderr, "%s\n", k.name.c_str());
    const imaging::LabelImage im = voxelise(k);
    if (!images_dir.empty()) {
      std::filesystem::create_directories(images_dir);
      imaging::write_metaimage(images_dir + "/" + k.name + ".mhd", im, false);
      if (images_only) continue;
    }
    Reference ref;
    ref.exact = analytic(k.semi[0], k.semi[1], k.semi[2]);
    ref.sphericity = std::cbrt(36 * M_PI * ref.exact.volume * ref.exact.volume) / ref.exact.area;
    ref.roundness = wadell(ellipsoid(k.semi[0], k.semi[1], k.semi[2], 5));
    std::int64_t voxels = 0;
    for (std::size_t i = 0; i < im.labels.size(); ++i) voxels += im.labels.get(i) == 1;
    struct Run {
      std::string name;
      imaging::SmoothSurfaceOptions surface;
    };
    std::vector<Run> runs;
    for (imaging::SurfaceMethod m :
         {imaging::SurfaceMethod::Staircase, imaging::SurfaceMethod::ThinPlate, imaging::SurfaceMethod::Smooth}) {
      if (m == imaging::SurfaceMethod::ThinPlate && !thin_plate) continue;
      Run r{to_string(m), {}};
      r.surface.method = m;
      runs.push_back(r);
    }
    for (double sg : sigmas) {
      char nm[32];
      std::snprintf(nm, sizeof nm, "smooth_sigma%g", sg);
      Run r{nm, {}};
      r.surface.blur_sigma = sg;
      runs.push_back(r);
    }
    for (const Run& run : runs) {
      imaging::LabelSurfaceOptions o;
      o.surface = run.surface;
      const auto t0 = std::chrono::steady_clock::now();
      imaging::LabelSurfaceResult r = imaging::label_surfaces(im, o);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (r.surfaces.size() != 1) continue;
      measure(out, k, voxels, run.name, r.surfaces[0].mesh, ref, sec);
    }
    if (!peers_dir.empty())
      for (const char* peer : {"skimage_raw", "skimage_gauss1", "vtk_flying_edges"}) {
        const std::string p = peers_dir + "/" + k.name + "." + peer + ".ply";
        if (!std::filesystem::exists(p)) continue;
        try {
          measure(out, k, voxels, peer, read_mesh(p), ref, std::nan(""));
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s: %s\n", p.c_str(), e.what());
        }
      }
  }
  if (out != stdout) std::fclose(out);
  return 0;
}
