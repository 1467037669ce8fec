#include "grainshape/imaging/image_io.h"
#include "grainshape/imaging/label_surfaces.h"

#include "grainshape/core/checks.h"
#include "grainshape/core/exceptions.h"
#include "imaging/test_images.h"

#include <catch2/catch.hpp>
#include <zlib.h>

#include <filesystem>
#include <fstream>

using namespace grainshape;
using namespace grainshape::imaging;
using Catch::Matchers::StartsWith;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / "grainshape_imaging_tests";
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

std::string shared_images() { return std::string(GRAINSHAPE_SHARED_DATA_DIR) + "/images/"; }
bool have_shared() { return fs::exists(shared_images() + "Binary_3D_Cube.mhd"); }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const IOError& e) {
    return e.what();
  }
  return "(no IOError)";
}

LabelImage small_image() {
  LabelImage im = test::ellipsoid_image({1, 0.8, 0.6}, {0.2, 0.25, 0.3}, 300);
  im.origin = {1.5, -2.0, 0.25};
  return im;
}

} // namespace

TEST_CASE("MetaImage round trip, raw and zlib", "[imaging][io]") {
  const LabelImage im = small_image();
  for (bool z : {false, true}) {
    const std::string p = (scratch() / (z ? "rt_z.mhd" : "rt.mhd")).string();
    write_metaimage(p, im, z);
    const LabelImage back = read_label_image(p);
    CHECK(back.dims == im.dims);
    CHECK(back.labels == im.labels);
    CHECK(back.voxel_size == im.voxel_size);
    CHECK(back.origin == im.origin);
  }
  ImageReadOptions o;
  o.voxel_size = Eigen::Vector3d(1, 2, 3);
  CHECK(read_label_image((scratch() / "rt.mhd").string(), o).voxel_size == Eigen::Vector3d(1, 2, 3));
  o.voxel_size = Eigen::Vector3d(1, 0, 3);
  CHECK_THROWS_AS(read_label_image((scratch() / "rt.mhd").string(), o), InvalidInputError);
}

TEST_CASE("NRRD raw and gzip, big endian, detached header", "[imaging][io]") {
  const LabelImage im = small_image();
  std::string be, le;
  for (std::uint32_t l : im.labels) {
    be += static_cast<char>(l >> 8);
    be += static_cast<char>(l & 0xFF);
    le += static_cast<char>(l & 0xFF);
    le += static_cast<char>(l >> 8);
  }
  const std::string sizes = std::to_string(im.dims[0]) + " " + std::to_string(im.dims[1]) + " " +
                            std::to_string(im.dims[2]);
  const std::string head = "NRRD0004\n# test\ntype: ushort\ndimension: 3\nsizes: " + sizes +
                           "\nspace dimension: 3\nspace directions: (0.2,0,0) (0,0.25,0) (0,0,0.3)\n"
                           "space origin: (1.5,-2,0.25)\n";
  write_text(scratch() / "a.nrrd", head + "endian: big\nencoding: raw\n\n" + be);
  // gzip via zlib's gz* API
  const std::string gz = (scratch() / "a.raw.gz").string();
  gzFile g = gzopen(gz.c_str(), "wb");
  gzwrite(g, le.data(), static_cast<unsigned>(le.size()));
  gzclose(g);
  write_text(scratch() / "b.nhdr", head + "endian: little\nencoding: gzip\ndata file: a.raw.gz\n");
  for (const char* name : {"a.nrrd", "b.nhdr"}) {
    const LabelImage back = read_label_image((scratch() / name).string());
    CHECK(back.dims == im.dims);
    CHECK(back.labels == im.labels);
    CHECK(back.voxel_size.isApprox(im.voxel_size, 1e-15));
    CHECK(back.origin.isApprox(im.origin, 1e-15));
  }
}

TEST_CASE("bad image headers are IOErrors naming the file", "[imaging][io]") {
  const fs::path d = scratch();
  const std::string raw(2 * 3 * 4, '\1');
  write_text(d / "bad.raw", raw);
  const std::string good = "ObjectType = Image\nNDims = 3\nDimSize = 2 3 4\nElementType = MET_UCHAR\n";
  struct Case {
    std::string name, header, expect;
  };
  const std::vector<Case> cases = {
      {"size.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 2 3 5\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n",
       "data hold 24 bytes"},
      {"type.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 2 3 4\nElementType = MET_FLOAT\nElementDataFile = bad.raw\n",
       "unknown or unsupported ElementType"},
      {"missing.mhd", good + "ElementDataFile = nowhere.raw\n", "missing data file"},
      {"zsize.mhd", good + "CompressedData = True\nElementDataFile = bad.raw\n", "corrupt compressed data"},
      {"nodims.mhd", "NDims = 3\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", "no DimSize"},
      {"dims.mhd", "NDims = 3\nDimSize = 2 3\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", "DimSize must be 3"},
      {"rot.mhd", good + "TransformMatrix = 0 1 0 1 0 0 0 0 1\nElementDataFile = bad.raw\n", "non-identity"},
      {"t.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n\n" + raw, "unknown or unsupported NRRD type"},
      {"s.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 5\nencoding: raw\n\n" + raw, "data hold 24 bytes"},
      {"m.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\ndata file: none.raw\n",
       "missing data file"},
      {"e.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: bzip2\n\n" + raw, "unsupported NRRD encoding"},
      {"not.tif", "this is not a TIFF", "not a readable TIFF"},
      {"huge.mhd", "NDims = 3\nDimSize = 1e30 1 1\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n",
       "DimSize must be positive integers"},
      {"many.mhd", "NDims = 3\nDimSize = 100000 100000 1000\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n",
       "more than this reader accepts"},
      {"bomb.mhd", "NDims = 3\nDimSize = 10000 10000 100\nElementType = MET_UINT\nCompressedData = True\n"
                   "ElementDataFile = bad.raw\n", "bytes of compressed data can hold"},
      {"ndims.nrrd", "NRRD0004\ntype: uchar\ndimension: 1e99\nsizes: 2 3 4\nencoding: raw\n\n" + raw, "dimension 1e99"},
  };
  for (const Case& c : cases) {
    const std::string p = (d / c.name).string();
    write_text(p, c.header);
    INFO(c.name);
    const std::string m = message_of([&] { read_label_image(p); });
    CHECK_THAT(m, StartsWith(p + ": "));
    CHECK(m.find(c.expect) != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
  }
  CHECK_THAT(message_of([&] { read_label_image((d / "absent.mhd").string()); }), StartsWith((d / "absent.mhd").string()));
  CHECK_THAT(message_of([&] { read_label_image((d / "absent.tif").string()); }), StartsWith((d / "absent.tif").string()));
  // A zraw whose data inflate to fewer bytes than the sizes give.
  LabelImage im = small_image();
  write_metaimage((d / "short.mhd").string(), im, true);
  std::string h;
  {
    std::ifstream in(d / "short.mhd");
    h.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = h.find("DimSize = ");
  h.replace(at, h.find('\n', at) - at, "DimSize = 13 9 7");
  write_text(d / "short.mhd", h);
  CHECK_THAT(message_of([&] { read_label_image((d / "short.mhd").string()); }),
             Catch::Matchers::Contains("inflate to more than"));
  // A truncated zraw stream.
  write_metaimage((d / "cut.mhd").string(), im, true);
  fs::resize_file(d / "cut.zraw", fs::file_size(d / "cut.zraw") / 2);
  {
    std::ifstream in(d / "cut.mhd");
    h.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto cs = h.find("CompressedDataSize");
  h.erase(cs, h.find('\n', cs) - cs + 1);
  write_text(d / "cut.mhd", h);
  const std::string cut = message_of([&] { read_label_image((d / "cut.mhd").string()); });
  CHECK_THAT(cut, StartsWith((d / "cut.mhd").string() + ": compressed data end after "));
}

TEST_CASE("MetaImage with LOCAL data (.mha), streamed in chunks larger than one buffer", "[imaging][io]") {
  // 2^20 + a few voxels of 16-bit labels: more than one 1 MiB read and inflate chunk, odd split.
  LabelImage im;
  im.dims = {1025, 513, 3};
  im.labels.resize(static_cast<std::size_t>(im.num_voxels()));
  for (std::size_t i = 0; i < im.labels.size(); ++i) im.labels[i] = static_cast<std::uint32_t>((i * 2654435761u) % 65521u);
  std::string data;
  for (std::uint32_t l : im.labels) {
    data += static_cast<char>(l & 0xFF);
    data += static_cast<char>(l >> 8);
  }
  const std::string p = (scratch() / "local.mha").string();
  write_text(p, "ObjectType = Image\nNDims = 3\nDimSize = 1025 513 3\nElementSpacing = 1 2 3\n"
                "ElementType = MET_USHORT\nElementDataFile = LOCAL\n" + data);
  const LabelImage back = read_label_image(p);
  CHECK(back.labels == im.labels);
  CHECK(back.voxel_size == Eigen::Vector3d(1, 2, 3));
  write_metaimage((scratch() / "big_z.mhd").string(), im, true);
  CHECK(read_label_image((scratch() / "big_z.mhd").string()).labels == im.labels);
}

TEST_CASE("shared images: TIFF and MetaImage give identical meshes", "[imaging][io][shared]") {
  if (!have_shared()) {
    WARN("shared data absent: " << shared_images());
    return;
  }
  struct Case {
    const char* stem;
    double h;
    std::size_t labels;
  };
  for (const Case& c : {Case{"Binary_3D_Cube", 0.2, 1}, Case{"Binary_3D_Cuboid", 0.01, 1}, Case{"SegmentedImage", 0.001, 2}}) {
    INFO(c.stem);
    const LabelImage mhd = read_label_image(shared_images() + c.stem + ".mhd");
    ImageReadOptions o;
    o.voxel_size = Eigen::Vector3d::Constant(c.h);
    const LabelImage tif = read_label_image(shared_images() + c.stem + ".tif", o);
    CHECK(mhd.dims == tif.dims);
    CHECK(mhd.labels == tif.labels);
    CHECK(mhd.voxel_size == Eigen::Vector3d::Constant(c.h));
    const LabelSurfaceResult a = label_surfaces(mhd), b = label_surfaces(tif);
    REQUIRE(a.surfaces.size() == c.labels);
    REQUIRE(b.surfaces.size() == c.labels);
    for (std::size_t i = 0; i < c.labels; ++i) {
      CHECK(a.surfaces[i].mesh.V == b.surfaces[i].mesh.V);
      CHECK(a.surfaces[i].mesh.F == b.surfaces[i].mesh.F);
      CheckOptions co;
      co.self_intersections = false;
      CHECK(check_mesh(a.surfaces[i].mesh, co).is_valid_solid());
      CHECK_FALSE(a.surfaces[i].statistics.touches_border);
    }
    LabelSurfaceOptions stair;
    stair.surface.method = SurfaceMethod::Staircase;
    const LabelSurfaceResult st = label_surfaces(mhd, stair);
    for (std::size_t i = 0; i < c.labels; ++i) {
      // Smooth (default): the volume-preserving level gives the voxels' volume; the surface stays within
      // half a voxel of the staircase's faces along every axis.
      CHECK_THAT(a.surfaces[i].mesh_volume, WithinRel(a.surfaces[i].voxel_volume, 1e-6));
      const Eigen::Vector3d e1 = a.surfaces[i].mesh.V.colwise().maxCoeff() - a.surfaces[i].mesh.V.colwise().minCoeff();
      const Eigen::Vector3d e0 = st.surfaces[i].mesh.V.colwise().maxCoeff() - st.surfaces[i].mesh.V.colwise().minCoeff();
      for (int a3 = 0; a3 < 3; ++a3) CHECK_THAT(e1[a3], WithinAbs(e0[a3], c.h));
    }
    if (std::string(c.stem) == "Binary_3D_Cube") {
      const LabelSurface& s = st.surfaces[0];
      CHECK(s.statistics.voxel_count == 101 * 101 * 101);
      CHECK_THAT(s.voxel_volume, WithinRel(20.2 * 20.2 * 20.2, 1e-12));
      const Eigen::Vector3d ext = s.mesh.V.colwise().maxCoeff() - s.mesh.V.colwise().minCoeff();
      for (int a3 = 0; a3 < 3; ++a3) CHECK_THAT(ext[a3], WithinAbs(20.2, 1e-9));
      // Documented bias: edges and corners chamfered by half a voxel.
      CHECK_THAT(s.mesh_volume, WithinRel(20.2 * 20.2 * 20.2, 1e-4));
      CHECK_THAT(s.voxel_volume - s.mesh_volume, WithinRel(3 * 20.2 * 0.2 * 0.2 / 4, 0.01));
      CHECK(s.mesh_volume < s.voxel_volume);
    }
    if (std::string(c.stem) == "Binary_3D_Cuboid") {
      const LabelSurface& s = st.surfaces[0];
      CHECK(s.statistics.voxel_count == 81 * 41 * 21);
      const Eigen::Vector3d ext = s.mesh.V.colwise().maxCoeff() - s.mesh.V.colwise().minCoeff();
      std::vector<double> e{ext[0], ext[1], ext[2]};
      std::sort(e.begin(), e.end());
      CHECK_THAT(e[0], WithinAbs(0.21, 1e-9));
      CHECK_THAT(e[1], WithinAbs(0.41, 1e-9));
      CHECK_THAT(e[2], WithinAbs(0.81, 1e-9));
    }
  }
}
