#include "grainshape/roughness/truemap_tmd.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <cmath>

namespace grainshape::roughness {

using internal::fail;

HeightMap read_truemap_tmd(const std::string& path) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  if (!b.starts_with("Binary TrueMap Data File v2.0")) fail(path, "not a TrueMap TMD v2.0 file (bad magic)");
  const std::string comment = b.text(32, 24);
  const std::uint32_t nx = b.le<std::uint32_t>(56), ny = b.le<std::uint32_t>(60);
  const double lx = b.le<float>(64), ly = b.le<float>(68), ox = b.le<float>(72), oy = b.le<float>(76);
  internal::check_grid_size(path, ny, nx);
  internal::check_step(path, lx, "x length");
  internal::check_step(path, ly, "y length");
  const std::size_t n = std::size_t(nx) * ny, start = 80;
  b.need(start, 4 * n, "the height data");
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) z[k] = 1e-6 * b.le<float>(start + 4 * k);
  HeightMap m = internal::grid_from_values(path, std::move(z), ny, nx, 1e-6 * lx / nx, 1e-6 * ly / ny);
  if (std::isfinite(ox) && std::isfinite(oy)) {
    m.x0 = 1e-6 * ox;
    m.y0 = 1e-6 * oy;
  }
  m.metadata.format = "TrueMap TMD";
  m.metadata.vendor = "TrueMap";
  m.metadata.software = comment;
  m.metadata.channels = {""};
  return m;
}

} // namespace grainshape::roughness
