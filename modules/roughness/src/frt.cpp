#include "grainshape/roughness/frt.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <cmath>
#include <limits>

namespace grainshape::roughness {

using internal::fail;

namespace {
constexpr std::uint16_t tag_grid = 0x66, tag_lengths = 0x67, tag_zscale = 0x6C, tag_heights = 0x0B;
} // namespace

HeightMap read_frt(const std::string& path) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  if (!b.starts_with("FRTM_GLIDERV")) fail(path, "not an FRT MicroProf file (bad magic)");
  const std::string version = b.text(12, 4);
  if (version != "1.00" && version != "1.01") fail(path, "unsupported FRT version '" + version + "' (1.00 or 1.01)");
  const bool wide = version == "1.01";
  const int blocks = b.le<std::uint16_t>(16);
  std::size_t o = 18;
  std::uint32_t nx = 0, ny = 0, bits = 0;
  double lx = 0, ly = 0, zscale = 0;
  std::size_t heights_at = 0, heights_size = 0;
  bool have_grid = false, have_lengths = false, have_scale = false;
  for (int k = 0; k < blocks; ++k) {
    const std::uint16_t tag = b.le<std::uint16_t>(o, "a block header");
    const std::uint64_t size =
        wide ? b.le<std::uint64_t>(o + 2, "a block header") : b.le<std::uint32_t>(o + 2, "a block header");
    o += wide ? 10 : 6;
    b.need(o, size > data.size() ? data.size() + 1 : static_cast<std::size_t>(size), "block 0x" + std::to_string(tag));
    const auto need_size = [&](std::size_t want) {
      if (size < want)
        fail(path,
             "block " + std::to_string(tag) + " has " + std::to_string(size) + " bytes, needs " + std::to_string(want));
    };
    if (tag == tag_grid) {
      need_size(12);
      nx = b.le<std::uint32_t>(o), ny = b.le<std::uint32_t>(o + 4), bits = b.le<std::uint32_t>(o + 8);
      have_grid = true;
    } else if (tag == tag_lengths) {
      need_size(16);
      lx = b.le<double>(o), ly = b.le<double>(o + 8);
      have_lengths = true;
    } else if (tag == tag_zscale) {
      need_size(12);
      zscale = b.le<double>(o + 4);
      have_scale = true;
    } else if (tag == tag_heights) {
      heights_at = o;
      heights_size = static_cast<std::size_t>(size);
    }
    o += static_cast<std::size_t>(size);
  }
  if (!have_grid || !have_lengths || !have_scale || heights_at == 0)
    fail(path, "FRT file without grid, scan length, height scale or topography block");
  if (bits != 16 && bits != 32) fail(path, "unsupported FRT point size of " + std::to_string(bits) + " bits");
  internal::check_grid_size(path, ny, nx);
  internal::check_step(path, lx, "x scan length");
  internal::check_step(path, ly, "y scan length");
  if (!std::isfinite(zscale) || zscale == 0) fail(path, "height scale is zero or not a number");
  const std::size_t n = std::size_t(nx) * ny, bytes = bits / 8;
  if (heights_size != n * bytes)
    fail(path, "topography block has " + std::to_string(heights_size) + " bytes, " + std::to_string(nx) + " x " +
                   std::to_string(ny) + " points need " + std::to_string(n * bytes));
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t c =
        bits == 16 ? std::int64_t(b.le<std::uint16_t>(heights_at + 2 * k)) : b.le<std::int32_t>(heights_at + 4 * k);
    z[k] = c == 1 ? std::numeric_limits<double>::quiet_NaN() : c * zscale;
  }
  HeightMap m = internal::grid_from_values(path, std::move(z), ny, nx, lx / nx, ly / ny);
  m.metadata.format = "FRT MicroProf";
  m.metadata.vendor = "FRT";
  m.metadata.software = "FRT " + version;
  m.metadata.channel = "Topography";
  m.metadata.channels = {"Topography"};
  return m;
}

} // namespace grainshape::roughness
