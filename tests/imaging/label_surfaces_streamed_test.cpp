#include "grainshape/imaging/label_surfaces_streamed.h"

#include "grainshape/core/exceptions.h"
#include "imaging/test_images.h"

#include <catch2/catch.hpp>
#include <tiffio.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace grainshape;
using namespace grainshape::imaging;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / "grainshape_streamed_tests";
  fs::create_directories(d);
  return d;
}

std::string shared_images() { return std::string(GRAINSHAPE_SHARED_DATA_DIR) + "/images/"; }

// Several labels of 8/16-bit values: spheres and boxes at different z-ranges (overlapping), some cut by the
// image border, one of 3 voxels, two touching only along an edge.
LabelImage multi_label_image() {
  LabelImage im = test::make_image({37, 29, 41}, {1, 1, 1}, [](const Eigen::Vector3d& p) -> std::uint32_t {
    if ((p - Eigen::Vector3d(-8, -4, -10)).norm() <= 6.5) return 7;
    if ((p - Eigen::Vector3d(9, 5, -6)).norm() <= 5.2) return 300;
    if ((p - Eigen::Vector3d(16, 0, 8)).norm() <= 6) return 2; // cut by x = max
    if (p.z() < -17.5 && p.x() < -10) return 5;                 // slab on z = 0 and x = 0
    if (p.x() > 0 && p.x() < 7 && p.y() > 0 && p.y() < 6 && p.z() > 10 && p.z() < 16) return 11;
    if (p.x() > -7 && p.x() <= 0 && p.y() > -6 && p.y() <= 0 && p.z() > 16 && p.z() < 19) return 12; // edge contact with 11
    return 0;
  });
  for (std::int64_t k = 3; k < 6; ++k) im.labels[im.index(30, 20, k)] = 40; // 3 voxels
  return im;
}

void write_text(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

std::string bytes_of(const LabelImage& im, int eb, bool big) {
  std::string out;
  out.reserve(im.labels.size() * static_cast<std::size_t>(eb));
  for (std::uint32_t l : im.labels)
    for (int b = 0; b < eb; ++b) out += static_cast<char>(l >> (8 * (big ? eb - 1 - b : b)));
  return out;
}

std::string nrrd_head(const LabelImage& im, const char* type) {
  return std::string("NRRD0004\ntype: ") + type + "\ndimension: 3\nsizes: " + std::to_string(im.dims[0]) + " " +
         std::to_string(im.dims[1]) + " " + std::to_string(im.dims[2]) +
         "\nspacings: 0.5 0.25 0.75\nspace origin: (1,2,3)\n";
}

void write_nrrd_gzip(const fs::path& p, const LabelImage& im) {
  const std::string data = bytes_of(im, 2, false), gz = (p.string() + ".raw.gz");
  gzFile g = gzopen(gz.c_str(), "wb");
  REQUIRE(g != nullptr);
  gzwrite(g, data.data(), static_cast<unsigned>(data.size()));
  gzclose(g);
  write_text(p, nrrd_head(im, "ushort") + "endian: little\nencoding: gzip\ndata file: " + fs::path(gz).filename().string() + "\n");
}

// 16-bit pages (deflate strips of 3 rows); pages = z, rows = y, columns = x.
void write_tiff16(const std::string& path, const LabelImage& im, std::int64_t z0, std::int64_t z1) {
  TIFFSetWarningHandler(nullptr); // libtiff's note on the legacy deflate tag
  TIFF* t = TIFFOpen(path.c_str(), "w");
  REQUIRE(t != nullptr);
  for (std::int64_t z = z0; z < z1; ++z) {
    TIFFSetField(t, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(im.dims[0]));
    TIFFSetField(t, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(im.dims[1]));
    TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, static_cast<std::uint16_t>(16));
    TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, static_cast<std::uint16_t>(1));
    TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, static_cast<std::uint16_t>(SAMPLEFORMAT_UINT));
    TIFFSetField(t, TIFFTAG_PHOTOMETRIC, static_cast<std::uint16_t>(PHOTOMETRIC_MINISBLACK));
    TIFFSetField(t, TIFFTAG_PLANARCONFIG, static_cast<std::uint16_t>(PLANARCONFIG_CONTIG));
    TIFFSetField(t, TIFFTAG_COMPRESSION, static_cast<std::uint16_t>(COMPRESSION_DEFLATE));
    TIFFSetField(t, TIFFTAG_SUBFILETYPE, static_cast<std::uint32_t>(FILETYPE_PAGE));
    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, static_cast<std::uint32_t>(3));
    std::vector<std::uint16_t> row(static_cast<std::size_t>(im.dims[0]));
    for (std::int64_t y = 0; y < im.dims[1]; ++y) {
      for (std::int64_t x = 0; x < im.dims[0]; ++x) row[static_cast<std::size_t>(x)] = static_cast<std::uint16_t>(im.at(x, y, z));
      REQUIRE(TIFFWriteScanline(t, row.data(), static_cast<std::uint32_t>(y), 0) >= 0);
    }
    REQUIRE(TIFFWriteDirectory(t) == 1);
  }
  TIFFClose(t);
}

// Streamed == read_label_image + label_surfaces, bit for bit.
void require_same(const std::string& path, const ImageReadOptions& read, const LabelSurfaceOptions& o) {
  INFO(path);
  const LabelImage image = read_label_image(path, read);
  const LabelSurfaceResult a = label_surfaces(image, o);
  const StreamedLabelSurfaceResult b = label_surfaces_streamed(path, read, o);
  CHECK(b.dims == image.dims);
  CHECK(b.voxel_size == image.voxel_size);
  CHECK(b.origin == image.origin);
  CHECK(b.bytes_per_label == image.labels.bytes_per_label());
  CHECK(b.image_bytes == image.labels.size() * static_cast<std::size_t>(image.labels.bytes_per_label()));
  CHECK(b.skipped_labels == a.skipped_labels);
  REQUIRE(b.surfaces.size() == a.surfaces.size());
  for (std::size_t i = 0; i < a.surfaces.size(); ++i) {
    const LabelSurface &x = a.surfaces[i], &y = b.surfaces[i];
    INFO("label " << x.statistics.label);
    CHECK(y.statistics.label == x.statistics.label);
    CHECK(y.statistics.voxel_count == x.statistics.voxel_count);
    CHECK(y.statistics.box_min == x.statistics.box_min);
    CHECK(y.statistics.box_max == x.statistics.box_max);
    CHECK(y.statistics.touches_border == x.statistics.touches_border);
    CHECK(y.voxel_volume == x.voxel_volume);
    CHECK(y.mesh_volume == x.mesh_volume);
    REQUIRE(y.mesh.V.rows() == x.mesh.V.rows());
    REQUIRE(y.mesh.F.rows() == x.mesh.F.rows());
    CHECK(y.mesh.V == x.mesh.V);
    CHECK(y.mesh.F == x.mesh.F);
  }
}

std::vector<std::string> written_forms(const LabelImage& im, const std::string& stem) {
  const fs::path d = scratch();
  write_metaimage((d / (stem + "_raw.mhd")).string(), im, false);
  write_metaimage((d / (stem + "_z.mhd")).string(), im, true);
  write_nrrd_gzip(d / (stem + "_gz.nhdr"), im);
  write_text(d / (stem + "_be.nrrd"), nrrd_head(im, "ushort") + "endian: big\nencoding: raw\n\n" + bytes_of(im, 2, true));
  write_text(d / (stem + "_local.mha"),
             "ObjectType = Image\nNDims = 3\nDimSize = " + std::to_string(im.dims[0]) + " " + std::to_string(im.dims[1]) +
                 " " + std::to_string(im.dims[2]) +
                 "\nElementType = MET_USHORT\nBinaryDataByteOrderMSB = True\nElementDataFile = LOCAL\n" +
                 bytes_of(im, 2, true));
  write_tiff16((d / (stem + ".tif")).string(), im, 0, im.dims[2]);
  const fs::path folder = d / (stem + "_slices");
  fs::remove_all(folder);
  fs::create_directories(folder);
  // Uneven files (1 to 4 pages each), so that skipping crosses file boundaries.
  for (std::int64_t z = 0, f = 0; z < im.dims[2]; ++f) {
    const std::int64_t z1 = std::min(im.dims[2], z + 1 + f % 4);
    write_tiff16((folder / ("s_" + std::to_string(f) + ".tif")).string(), im, z, z1);
    z = z1;
  }
  return {(d / (stem + "_raw.mhd")).string(), (d / (stem + "_z.mhd")).string(), (d / (stem + "_gz.nhdr")).string(),
          (d / (stem + "_be.nrrd")).string(),  (d / (stem + "_local.mha")).string(), (d / (stem + ".tif")).string(),
          folder.string()};
}

} // namespace

TEST_CASE("streamed label surfaces equal the in-memory ones in every format", "[imaging][streamed]") {
  const LabelImage im = multi_label_image();
  const LabelSurfaceResult ref = label_surfaces(im);
  // The image exercises what it should: 7 labels, border and interior ones, a 16-bit label.
  REQUIRE(ref.surfaces.size() == 7);
  int border = 0;
  for (const LabelSurface& s : ref.surfaces) border += s.statistics.touches_border ? 1 : 0;
  CHECK(border == 2);
  for (const std::string& path : written_forms(im, "multi")) {
    require_same(path, {}, {});
    LabelSurfaceOptions filter;
    filter.labels = {2, 12, 300, 999}; // 999 is not in the image
    require_same(path, {}, filter);
    LabelSurfaceOptions late; // only labels high in z: pass 2 seeks/skips past the first slices
    late.labels = {11, 12};
    require_same(path, {}, late);
    LabelSurfaceOptions small;
    small.min_voxels = 200; // skips 40 (3 voxels), 11 and 12 (the two small boxes)
    require_same(path, {}, small);
    ImageReadOptions over;
    over.voxel_size = Eigen::Vector3d(0.3, 0.7, 1.1);
    over.origin = Eigen::Vector3d(-5, 0.125, 9);
    require_same(path, over, small);
  }
  LabelSurfaceOptions small;
  small.min_voxels = 200;
  const auto r = label_surfaces_streamed((scratch() / "multi_z.mhd").string(), {}, small);
  CHECK(r.skipped_labels == std::vector<std::uint32_t>{11, 12, 40});
  CHECK(r.surfaces.size() == 4);
}

TEST_CASE("streamed meshing holds a slice and the open boxes, not the image", "[imaging][streamed]") {
  // 64×64×400 uint16 (3.3 MB) with 3,200 cubes of 3³ voxels on an 8-voxel grid: at any slice only one
  // layer of 64 cubes is open.
  LabelImage im;
  im.dims = {64, 64, 400};
  im.labels = LabelArray(static_cast<std::size_t>(im.num_voxels()), 0, 2);
  std::uint32_t next = 1;
  for (std::int64_t cz = 0; cz < 50; ++cz)
    for (std::int64_t cy = 0; cy < 8; ++cy)
      for (std::int64_t cx = 0; cx < 8; ++cx, ++next)
        for (std::int64_t k = 0; k < 3; ++k)
          for (std::int64_t j = 0; j < 3; ++j)
            for (std::int64_t i = 0; i < 3; ++i) im.labels[im.index(8 * cx + 2 + i, 8 * cy + 2 + j, 8 * cz + 2 + k)] = next;
  const std::size_t image_bytes = im.labels.size() * 2;
  const std::size_t slice_bytes = 64 * 64 * 2;
  const fs::path d = scratch();
  for (bool compress : {false, true}) {
    const std::string path = (d / (compress ? "many_z.mhd" : "many.mhd")).string();
    write_metaimage(path, im, compress);
    const auto r = label_surfaces_streamed(path);
    INFO(path << ": peak " << r.peak_buffer_bytes << " bytes of " << image_bytes);
    REQUIRE(r.surfaces.size() == 3200);
    CHECK(r.image_bytes == image_bytes);
    // The decoded slice, the byte slice, one layer of boxes (each the cube plus one voxel around it: 5³).
    CHECK(r.peak_buffer_bytes >= 2 * slice_bytes + 64 * 125);
    CHECK(r.peak_buffer_bytes < image_bytes / 20);
    if (!compress) CHECK(r.peak_buffer_bytes < 2 * slice_bytes + 64 * 125 + 1024);
    for (const LabelSurface& s : r.surfaces) {
      REQUIRE(s.statistics.voxel_count == 27);
      CHECK(s.voxel_volume == 27.0);
    }
  }
  // And the same meshes as in memory (first and last cube).
  const LabelSurfaceResult ref = label_surfaces(im);
  const auto r = label_surfaces_streamed((d / "many_z.mhd").string());
  CHECK(r.surfaces.front().mesh.V == ref.surfaces.front().mesh.V);
  CHECK(r.surfaces.back().mesh.V == ref.surfaces.back().mesh.V);
  CHECK(r.surfaces.back().mesh.F == ref.surfaces.back().mesh.F);
}

TEST_CASE("streamed path: bad data are IOErrors naming the file, checked before meshing", "[imaging][streamed]") {
  const LabelImage im = multi_label_image();
  const fs::path d = scratch();
  const std::string raw = (d / "bad_raw.mhd").string(), z = (d / "bad_z.mhd").string();
  write_metaimage(raw, im, false);
  write_metaimage(z, im, true);
  fs::resize_file(d / "bad_raw.raw", fs::file_size(d / "bad_raw.raw") - 1);
  CHECK_THROWS_AS(label_surfaces_streamed(raw), IOError);
  CHECK_THROWS_WITH(label_surfaces_streamed(raw), StartsWith(raw + ": data hold"));
  fs::resize_file(d / "bad_z.zraw", fs::file_size(d / "bad_z.zraw") - 20);
  CHECK_THROWS_AS(label_surfaces_streamed(z), IOError);
  CHECK_THROWS_WITH(label_surfaces_streamed(z), StartsWith(z + ": "));
  // Data that inflate to more than the header says.
  const std::string big = (d / "bad_big.mhd").string();
  LabelImage taller = im;
  taller.dims[2] -= 1;
  taller.labels.resize(static_cast<std::size_t>(taller.num_voxels()));
  write_metaimage(big, taller, true);
  {
    LabelImage full = im;
    write_metaimage((d / "bad_big_full.mhd").string(), full, true);
    fs::copy_file(d / "bad_big_full.zraw", d / "bad_big.zraw", fs::copy_options::overwrite_existing);
  }
  std::string header;
  {
    std::ifstream in(big);
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("CompressedDataSize", 0) != 0) header += line + "\n";
  }
  write_text(big, header);
  CHECK_THROWS_WITH(label_surfaces_streamed(big), StartsWith(big + ": compressed data inflate to more than"));
  CHECK_THROWS_AS(read_label_image(big), IOError);
  CHECK_THROWS_AS(label_surfaces_streamed((d / "missing.mhd").string()), IOError);
  LabelSurfaceOptions o;
  o.min_voxels = 0;
  CHECK_THROWS_AS(label_surfaces_streamed(raw, {}, o), InvalidInputError);
}

TEST_CASE("shared images: streamed equals in memory", "[imaging][streamed][shared]") {
  if (!fs::exists(shared_images() + "Binary_3D_Cube.mhd")) {
    WARN("shared data absent: " << shared_images());
    return;
  }
  // zlib MetaImage and deflate TIFF forms; one file of each image keeps the test short.
  require_same(shared_images() + "Binary_3D_Cube.mhd", {}, {});
  require_same(shared_images() + "Binary_3D_Cuboid.tif", {}, {});
  require_same(shared_images() + "SegmentedImage.mhd", {}, {});
  require_same(shared_images() + "SegmentedImage.tif", {}, {});
}

TEST_CASE("labels that end on one slice, meshed in parallel, equal the serial in-memory meshes",
          "[imaging][streamed]") {
  // A 5 x 5 x 2 lattice of balls of different radii: the 25 labels of each layer end on the same slice,
  // so they are meshed together (label_surfaces_streamed.cpp); the order and bits must be the serial ones.
  LabelImage im = test::make_image({60, 60, 26}, {1, 1, 1}, [](const Eigen::Vector3d& p) -> std::uint32_t {
    const Eigen::Vector3d q = p + Eigen::Vector3d(30, 30, 13); // voxel coordinates of the corner origin
    const int i = static_cast<int>(q.x() / 12), j = static_cast<int>(q.y() / 12), k = static_cast<int>(q.z() / 13);
    if (i > 4 || j > 4 || k > 1) return 0;
    const Eigen::Vector3d c(12 * i + 6, 12 * j + 6, 13 * k + 6);
    return (q - c).norm() <= 3.5 + 0.4 * ((i + 2 * j) % 5) ? static_cast<std::uint32_t>(1 + i + 5 * j + 25 * k) : 0;
  });
  const fs::path path = scratch() / "lattice.mhd";
  write_metaimage(path.string(), im);
  REQUIRE(label_surfaces(im).surfaces.size() == 50);
  require_same(path.string(), {}, {});
}
