#include "grainshape/roughness/al3d.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <cmath>
#include <limits>
#include <map>

namespace grainshape::roughness {

using internal::fail;

namespace {
constexpr std::string_view magic("AliconaImaging\0\r\n", 17);
constexpr std::size_t tag_size = 52; // 20-byte key, 30-byte value, CR LF
} // namespace

HeightMap read_al3d(const std::string& path) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  if (!b.starts_with(magic)) fail(path, "not an Alicona AL3D file (bad magic)");
  std::map<std::string, std::string> tags;
  const auto tag = [&](std::size_t k) {
    const std::size_t o = magic.size() + k * tag_size;
    b.need(o, tag_size, "header tag " + std::to_string(k));
    if (data[o + 50] != '\r' || data[o + 51] != '\n')
      fail(path, "corrupt header: tag " + std::to_string(k) + " lacks its CR LF");
    return std::pair{b.text(o, 20), b.text(o + 20, 30)};
  };
  const auto [k0, version] = tag(0);
  const auto [k1, count_text] = tag(1);
  if (k0 != "Version" || k1 != "TagCount") fail(path, "corrupt header: expected the Version and TagCount tags");
  double count = 0;
  if (!internal::parse_double(count_text, count) || count < 0 || count > 10000)
    fail(path, "corrupt header: bad TagCount");
  for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) tags.insert(tag(k + 2));
  const auto number = [&](const char* key, bool required, double fallback = 0) {
    const auto it = tags.find(key);
    if (it == tags.end()) {
      if (required) fail(path, std::string("header has no ") + key + " tag");
      return fallback;
    }
    double v = 0;
    if (!internal::parse_double(it->second, v))
      fail(path, std::string("header tag ") + key + " is not a number: '" + it->second + "'");
    return v;
  };
  const double cols = number("Cols", true), rows = number("Rows", true);
  if (cols != std::floor(cols) || rows != std::floor(rows)) fail(path, "Cols and Rows must be integers");
  internal::check_grid_size(path, static_cast<long long>(rows), static_cast<long long>(cols));
  const long long nx = static_cast<long long>(cols), ny = static_cast<long long>(rows);
  const double dx = number("PixelSizeXMeter", true), dy = number("PixelSizeYMeter", true);
  internal::check_step(path, dx, "PixelSizeXMeter");
  internal::check_step(path, dy, "PixelSizeYMeter");
  const double offset = number("DepthImageOffset", true);
  if (offset < 0 || offset != std::floor(offset) || offset > 1e15) fail(path, "bad DepthImageOffset");
  const float invalid =
      static_cast<float>(number("InvalidPixelValue", false, std::numeric_limits<double>::quiet_NaN()));
  // Rows are padded to a multiple of 8 values when the texture image follows them at that stride.
  long long stride = nx;
  const double texture = number("TextureImageOffset", false, 0);
  const long long padded = (nx + 7) / 8 * 8;
  if (texture > 0 && padded != nx && texture == offset + 4.0 * static_cast<double>(padded * ny)) stride = padded;
  const std::size_t start = static_cast<std::size_t>(offset);
  b.need(start, static_cast<std::size_t>(4 * (stride * (ny - 1) + nx)), "the depth image");
  // The texture planes (one byte per plane and point) follow; a file cut inside them is truncated too.
  const double planes = number("NumberOfPlanes", false, 0);
  if (texture > 0 && planes > 0 && planes < 64)
    b.need(static_cast<std::size_t>(texture), static_cast<std::size_t>(planes) * static_cast<std::size_t>(stride * ny),
           "the texture image");
  std::vector<double> z(static_cast<std::size_t>(nx * ny));
  for (long long i = 0; i < ny; ++i)
    for (long long j = 0; j < nx; ++j) {
      const float v = b.le<float>(start + 4 * static_cast<std::size_t>(i * stride + j), "the depth image");
      z[static_cast<std::size_t>(i * nx + j)] =
          (v == invalid || !std::isfinite(v)) ? std::numeric_limits<double>::quiet_NaN() : v;
    }
  HeightMap m = internal::grid_from_values(path, std::move(z), ny, nx, dx, dy);
  m.metadata.format = "Alicona AL3D";
  m.metadata.vendor = "Alicona";
  if (const auto it = tags.find("CreatingApplication"); it != tags.end()) m.metadata.software = it->second;
  m.metadata.channel = "Depth";
  m.metadata.channels = {"Depth"};
  return m;
}

} // namespace grainshape::roughness
