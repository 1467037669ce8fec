#include "grainshape/roughness/nanofocus_nms.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <cmath>

namespace grainshape::roughness {

using internal::fail;

namespace {
constexpr std::size_t header_size = 3468;
constexpr std::size_t z_range_at = 16, grid_at = 1368;
} // namespace

HeightMap read_nanofocus_nms(const std::string& path) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  b.need(0, header_size, "the NanoFocus header");
  const double zmin = b.le<double>(z_range_at), zmax = b.le<double>(z_range_at + 8);
  const std::uint32_t nx = b.le<std::uint32_t>(grid_at), ny = b.le<std::uint32_t>(grid_at + 4);
  const double dx_nm = b.le<double>(grid_at + 8), dy_nm = b.le<double>(grid_at + 16);
  if (nx == 0 || ny == 0 || nx > 100000 || ny > 100000)
    fail(path, "implausible NanoFocus grid " + std::to_string(nx) + " x " + std::to_string(ny));
  internal::check_grid_size(path, ny, nx);
  internal::check_step(path, dx_nm, "x step");
  internal::check_step(path, dy_nm, "y step");
  if (!std::isfinite(zmin) || !std::isfinite(zmax) || !(zmax >= zmin)) fail(path, "invalid z range in the header");
  const std::size_t n = std::size_t(nx) * ny;
  b.need(header_size, 2 * n, "the height data");
  std::vector<double> z(n);
  const double scale = (zmax - zmin) / 65534.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint16_t c = b.le<std::uint16_t>(header_size + 2 * k);
    z[k] = 1e-6 * (c * scale + zmin);
  }
  HeightMap m = internal::grid_from_values(path, std::move(z), ny, nx, 1e-9 * dx_nm, 1e-9 * dy_nm);
  m.metadata.format = "NanoFocus NMS";
  m.metadata.vendor = "NanoFocus";
  m.metadata.software = b.text(32, 20);
  m.metadata.channel = b.text(52, 64);
  m.metadata.channels = {m.metadata.channel};
  return m;
}

} // namespace grainshape::roughness
