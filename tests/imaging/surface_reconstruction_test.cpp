// Point clouds → closed surfaces: ellipsoid samples (clean and noisy), readers, the shared Block scan.
#include "grainshape/imaging/point_cloud_io.h"
#include "grainshape/imaging/surface_reconstruction.h"

#include "grainshape/core/checks.h"
#include "grainshape/core/exceptions.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

using namespace grainshape;
using namespace grainshape::imaging;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {

const double pi = 3.14159265358979323846;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / "grainshape_point_cloud_tests";
  fs::create_directories(d);
  return d;
}

std::string write_text(const std::string& name, const std::string& s) {
  const std::string p = (scratch() / name).string();
  std::ofstream(p, std::ios::binary) << s;
  return p;
}

// n points on the ellipsoid with semi-axes r (a Fibonacci lattice on the unit sphere, scaled), with
// optional Gaussian noise of standard deviation `sigma` along the true normal (seeded).
PointCloud ellipsoid_points(const Eigen::Vector3d& r, int n, double sigma = 0, std::uint32_t seed = 7) {
  PointCloud c;
  c.points.resize(n, 3);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma > 0 ? sigma : 1);
  const double golden = pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n, rho = std::sqrt(1 - z * z), t = golden * i;
    const Eigen::Vector3d u(rho * std::cos(t), rho * std::sin(t), z);
    Eigen::Vector3d p = u.cwiseProduct(r);
    if (sigma > 0) p += noise(rng) * u.cwiseQuotient(r).normalized();
    c.points.row(i) = p.transpose();
  }
  return c;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

void check_closed(const Mesh& m) {
  const MeshCheck mc = check_mesh(m, CheckOptions{false});
  CHECK(mc.closed);
  CHECK(mc.oriented);
  CHECK(mc.outward);
  CHECK(mc.components == 1);
}

} // namespace

TEST_CASE("ellipsoid 3x2x1 points reconstruct to a closed surface within 1% of 8 pi", "[imaging][pointcloud]") {
  const double volume = 4.0 / 3.0 * pi * 3 * 2 * 1;
  for (const double sigma : {0.0, 0.005}) {
    INFO("noise sigma " << sigma);
    const PointCloud cloud = ellipsoid_points({3, 2, 1}, 4000, sigma);
    const Reconstruction r = reconstruct_surface(cloud);
    check_closed(r.mesh);
    CHECK_THAT(r.volume, WithinRel(volume, 0.01));
    CHECK(r.normals_estimated);
    CHECK(r.unoriented_normals == 0);
    // Estimated normals point outward: positive along the true normal at (nearly) every point.
    int outward = 0;
    for (Eigen::Index i = 0; i < cloud.points.rows(); ++i) {
      const Eigen::Vector3d truth = cloud.points.row(i).transpose().cwiseQuotient(Eigen::Vector3d(9, 4, 1));
      outward += r.normals.row(i).dot(truth.transpose()) > 0;
    }
    CHECK(outward == cloud.points.rows());
    // Interpolating: points are on the surface unless left out.
    CHECK(r.max_distance < 0.05);
    CHECK(r.rms_distance <= r.max_distance);
    WARN("sigma " << sigma << ": volume error " << (r.volume / volume - 1) * 100 << " %, holes " << r.holes_filled
                  << ", unused " << r.unused_points << ", max distance " << r.max_distance << ", rms "
                  << r.rms_distance);
  }
}

TEST_CASE("convex hull reconstruction and given normals", "[imaging][pointcloud]") {
  PointCloud cloud = ellipsoid_points({3, 2, 1}, 2000);
  // Given normals (inward, unnormalised) are normalised and flipped outward.
  cloud.normals.resize(cloud.points.rows(), 3);
  for (Eigen::Index i = 0; i < cloud.points.rows(); ++i)
    cloud.normals.row(i) = -5.0 * cloud.points.row(i).cwiseQuotient(Eigen::RowVector3d(9, 4, 1));
  ReconstructionOptions o;
  o.method = ReconstructionMethod::ConvexHull;
  const Reconstruction r = reconstruct_surface(cloud, o);
  check_closed(r.mesh);
  CHECK_FALSE(r.normals_estimated);
  CHECK_THAT(r.volume, WithinRel(4.0 / 3.0 * pi * 6, 0.01));
  CHECK_THAT(r.max_distance, WithinAbs(0, 1e-9)); // every point of a convex cloud is on its hull
  CHECK_THAT(r.normals.row(0).norm(), WithinRel(1.0, 1e-12));
  CHECK(r.normals.row(0).dot(cloud.points.row(0)) > 0);
  CHECK(reconstruction_method_from_string("hull") == ReconstructionMethod::ConvexHull);
  CHECK_THROWS_AS(reconstruction_method_from_string("poisson"), InvalidInputError);
}

TEST_CASE("degenerate point clouds are refused", "[imaging][pointcloud]") {
  PointCloud few;
  few.points.resize(3, 3);
  few.points << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  CHECK_THROWS_AS(reconstruct_surface(few), InvalidInputError);
  PointCloud flat;
  flat.points.resize(100, 3);
  for (int i = 0; i < 100; ++i) flat.points.row(i) << i % 10, i / 10, 0;
  CHECK_THAT(error_of([&] { reconstruct_surface(flat); }), Contains("flat"));
}

TEST_CASE("XYZ and PLY point clouds read back exactly", "[imaging][pointcloud][io]") {
  PointCloud c = ellipsoid_points({1, 2, 3}, 50);
  c.normals = c.points * 0.5;
  const std::string xyz = (scratch() / "round.xyz").string();
  write_xyz(xyz, c);
  CHECK(is_point_cloud_path(xyz));
  const PointCloud back = read_point_cloud(xyz);
  CHECK(back.points == c.points);
  CHECK(back.normals == c.normals);
  // PLY: ASCII with normals; binary little and big endian (float x y z, an extra property).
  std::string ascii = "ply\nformat ascii 1.0\ncomment scan\nelement vertex 4\nproperty float x\nproperty float y\n"
                      "property float z\nproperty uchar red\nproperty float nx\nproperty float ny\nproperty float nz\n"
                      "element face 0\nproperty list uchar int vertex_indices\nend_header\n";
  ascii += "0 0 0 255 1 0 0\n1 0 0 255 1 0 0\n0 1 0 255 1 0 0\n0 0 1.5 255 1 0 0\n";
  const std::string pa = write_text("cloud_ascii.ply", ascii);
  CHECK(is_point_cloud_path(pa));
  const PointCloud a = read_point_cloud(pa);
  REQUIRE(a.points.rows() == 4);
  CHECK(a.has_normals());
  CHECK(a.points(3, 2) == 1.5);
  for (const bool big : {false, true}) {
    std::string b = std::string("ply\nformat binary_") + (big ? "big" : "little") +
                    "_endian 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
                    "property short s\nend_header\n";
    for (const double v : {0.25, -1.0, 3.5, 7.0, 8.0, -9.5}) {
      char raw[8];
      std::memcpy(raw, &v, 8);
      if (big) std::reverse(raw, raw + 8);
      b.append(raw, 8);
      if (&v == &v && (v == 3.5 || v == -9.5)) b.append("\x01\x02", 2);
    }
    const std::string pb = write_text(big ? "cloud_be.ply" : "cloud_le.ply", b);
    const PointCloud p = read_point_cloud(pb);
    REQUIRE(p.points.rows() == 2);
    CHECK(p.points(0, 0) == 0.25);
    CHECK(p.points(1, 2) == -9.5);
    CHECK_FALSE(p.has_normals());
  }
  // A PLY with faces is a mesh, not a point cloud.
  const std::string mesh = write_text("mesh.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  CHECK_FALSE(is_point_cloud_path(mesh));
}

TEST_CASE("XYZ with extra columns (CloudCompare colours, scalar fields): x y z read, the rest ignored with a warning",
          "[imaging][pointcloud][io]") {
  const std::string dir = std::string(GRAINSHAPE_TEST_DATA_DIR) + "/readers/"; // scripts/make_reader_data.py
  // Point i is (0.25 i, 0.5 (i mod 3), 1 + 0.125 (i mod 5)): exact in binary.
  const auto check_points = [](const PointCloud& c) {
    REQUIRE(c.points.rows() == 12);
    for (Eigen::Index i = 0; i < 12; ++i) {
      CHECK(c.points(i, 0) == 0.25 * static_cast<double>(i));
      CHECK(c.points(i, 1) == 0.5 * static_cast<double>(i % 3));
      CHECK(c.points(i, 2) == 1.0 + 0.125 * static_cast<double>(i % 5));
    }
  };
  const PointCloud rgba = read_point_cloud(dir + "cloudcompare_rgba.xyz");
  check_points(rgba);
  CHECK_FALSE(rgba.has_normals());
  REQUIRE(rgba.warnings.size() == 1);
  CHECK_THAT(rgba.warnings[0], StartsWith(dir + "cloudcompare_rgba.xyz: 12 points with 7 values each: columns 4, 5, 6, 7"));
  // Six columns of integers above 1 are colours, not normals...
  const PointCloud rgb = read_point_cloud(dir + "cloudcompare_rgb.xyz");
  check_points(rgb);
  CHECK_FALSE(rgb.has_normals());
  CHECK_THAT(rgb.warnings.at(0), Contains("columns 4, 5, 6 (colours, scalar fields) ignored"));
  // ... unless the caller says they are normals.
  PointCloudReadOptions columns;
  columns.xyz_normals = XyzNormals::Columns;
  columns.normal_column = 3;
  const PointCloud forced = read_point_cloud(dir + "cloudcompare_rgb.xyz", columns);
  REQUIRE(forced.has_normals());
  CHECK(forced.normals(4, 1) == 40.0);
  CHECK(forced.warnings.empty());
  columns.normal_column = 4;
  CHECK_THAT(error_of([&] { read_point_cloud(dir + "cloudcompare_rgb.xyz", columns); }), Contains("columns 5-7"));
  // A header comment naming the columns places the normals (after the colours) and the scalar field.
  const PointCloud header = read_point_cloud(dir + "cloudcompare_header.xyz");
  check_points(header);
  REQUIRE(header.has_normals());
  CHECK(header.normals.col(2).minCoeff() == 1.0);
  CHECK(header.normals.col(0).cwiseAbs().maxCoeff() == 0.0);
  CHECK_THAT(header.warnings.at(0), Contains("columns 4, 5, 6, 10 (colours, scalar fields) ignored; only x y z and the normals"));
  PointCloudReadOptions none;
  none.xyz_normals = XyzNormals::None;
  CHECK_FALSE(read_point_cloud(dir + "cloudcompare_header.xyz", none).has_normals());
  // A header naming nx and ny but no nz (tests/data/bad, found writing the XYZ fuzz harness): no normals, the two
  // columns ignored (the reader used to read past the last value, AddressSanitizer heap overflow).
  const std::string partial = std::string(GRAINSHAPE_TEST_DATA_DIR) + "/bad/header_without_nz.xyz";
  const PointCloud no_nz = read_point_cloud(partial);
  REQUIRE(no_nz.points.rows() == 1);
  CHECK(no_nz.points(0, 2) == 3.0);
  CHECK_FALSE(no_nz.has_normals());
  CHECK_THAT(no_nz.warnings.at(0), StartsWith(partial + ": 1 points with 5 values each: columns 4, 5"));
}

TEST_CASE("malformed point clouds: IOError naming the file and the line", "[imaging][pointcloud][io]") {
  const std::string p1 = write_text("bad1.xyz", "# scan\n0 0 0\n1 0 0\n1 2\n");
  CHECK_THAT(error_of([&] { read_point_cloud(p1); }), StartsWith(p1 + ": line 4: expected 'x y z' or 'x y z nx ny nz', got 2"));
  const std::string p2 = write_text("bad2.xyz", "0 0 0\n1 0 nan\n");
  CHECK_THAT(error_of([&] { read_point_cloud(p2); }), StartsWith(p2 + ": line 2: expected a finite number, got 'nan'"));
  const std::string p3 = write_text("bad3.xyz", "0 0 0 1 0 0\n1 0 0\n");
  CHECK_THAT(error_of([&] { read_point_cloud(p3); }), StartsWith(p3 + ": line 2: 3 values where the earlier lines have 6"));
  const std::string p4 = write_text("empty.xyz", "# nothing\n\n");
  CHECK_THAT(error_of([&] { read_point_cloud(p4); }), StartsWith(p4 + ": no points"));
  const std::string p5 = write_text("short.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\n"
                                                 "property float y\nproperty float z\nend_header\nabc");
  CHECK_THAT(error_of([&] { read_point_cloud(p5); }), StartsWith(p5 + ": binary PLY header declares 1000 'vertex' elements"));
  const std::string p6 = write_text("nan.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
                                               "property double z\nend_header\n0 0 0\n1 nan 0\n");
  CHECK_THAT(error_of([&] { read_point_cloud(p6); }), StartsWith(p6 + ": vertex 1 has a non-finite coordinate"));
  CHECK_THAT(error_of([&] { read_point_cloud((scratch() / "absent.xyz").string()); }), Contains("cannot open"));
}

TEST_CASE("shared Block point cloud gives a closed surface", "[imaging][pointcloud][shared]") {
  const std::string path = std::string(GRAINSHAPE_SHARED_DATA_DIR) + "/pointclouds/Block_pointcloud.xyz";
  if (!fs::exists(path)) {
    WARN("shared data absent: " << path);
    return;
  }
  const PointCloud cloud = read_point_cloud(path);
  REQUIRE(cloud.points.rows() == 2132);
  const Reconstruction r = reconstruct_surface(cloud);
  check_closed(r.mesh);
  ReconstructionOptions o;
  o.method = ReconstructionMethod::ConvexHull;
  const Reconstruction hull = reconstruct_surface(cloud, o);
  CHECK(r.volume > 0);
  CHECK(r.volume <= hull.volume * (1 + 1e-9)); // an interpolating surface lies inside the hull
  WARN("Block: volume " << r.volume << " (hull " << hull.volume << "), " << r.mesh.num_faces() << " faces, holes "
                        << r.holes_filled << ", unused " << r.unused_points << ", max distance " << r.max_distance
                        << ", rms " << r.rms_distance);
}

TEST_CASE("advancing front: same surface bits whatever the heap holds (grid points, tied criteria)", "[imaging][pointcloud]") {
  // The surface points of a cube on an 8x8x8 grid: many candidate triangles tie on CGAL's criterion, which
  // CGAL breaks by comparing heap addresses, so before the fix the surface (volume 512, 511, 470.5, ...)
  // depended on what earlier particles of a batch had allocated and freed. Same bits after heap churn.
  const int n = 8;
  std::vector<Eigen::RowVector3d> pts;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        if (std::min({i, j, k}) == 0 || std::max({i, j, k}) == n) pts.emplace_back(i, j, k);
  PointCloud cloud;
  cloud.points.resize(Eigen::Index(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) cloud.points.row(Eigen::Index(i)) = pts[i];
  const Reconstruction first = reconstruct_surface(cloud);
  check_closed(first.mesh);
  // Interpolating points of the cube's surface: inside the cube (512), within the corners its hole
  // filling may cut.
  CHECK(first.volume <= 512);
  CHECK(first.volume > 0.99 * 512);
  std::vector<std::unique_ptr<char[]>> kept;
  for (int round = 1; round <= 6; ++round) {
    // Churn: allocate blocks of many sizes and free every other one, leaving holes the next run reuses.
    std::vector<std::unique_ptr<char[]>> churn;
    for (int i = 0; i < 60 * round; ++i) churn.emplace_back(new char[std::size_t(16 + (i * 7919) % 240)]);
    for (std::size_t i = 0; i < churn.size(); i += 2) kept.push_back(std::move(churn[i]));
    churn.clear();
    const Reconstruction again = reconstruct_surface(cloud);
    INFO("round " << round << ": volume " << again.volume);
    REQUIRE(again.mesh.V.rows() == first.mesh.V.rows());
    REQUIRE(again.mesh.F.rows() == first.mesh.F.rows());
    CHECK(again.mesh.F == first.mesh.F);
    CHECK(std::memcmp(again.mesh.V.data(), first.mesh.V.data(), sizeof(double) * std::size_t(first.mesh.V.size())) == 0);
    CHECK(std::memcmp(&again.volume, &first.volume, sizeof(double)) == 0);
  }
}
