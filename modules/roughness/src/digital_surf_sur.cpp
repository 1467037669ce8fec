#include "grainshape/roughness/digital_surf_sur.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace grainshape::roughness {

using internal::fail;

namespace {
constexpr std::size_t header_size = 512;

double unit_factor(const std::string& path, const std::string& unit, const char* axis) {
  // Raw bytes first: MS-DOS files write µ as code page 437's 0xE6 (Latin-1 'æ'), which metres_per_unit knows.
  double f = metres_per_unit(unit);
  if (f == 0) f = metres_per_unit(internal::latin1_to_utf8(unit));
  if (f == 0) fail(path, std::string("unknown ") + axis + " unit '" + internal::latin1_to_utf8(unit) + "'");
  return f;
}
} // namespace

HeightMap read_digital_surf_sur(const std::string& path) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  if (b.starts_with("DSCOMPRESSED")) fail(path, "compressed Digital Surf files (DSCOMPRESSED) are not supported");
  if (!b.starts_with("DIGITAL SURF")) fail(path, "not a Digital Surf file (bad magic)");
  b.need(0, header_size, "the Digital Surf header");
  const std::string object = b.text(20, 30), operator_name = b.text(50, 30);
  const int special_points = b.le<std::uint16_t>(86);
  const int bits = b.le<std::uint16_t>(98);
  const std::int32_t zmin = b.le<std::int32_t>(100);
  const std::int32_t nx = b.le<std::int32_t>(108), ny = b.le<std::int32_t>(112);
  const std::uint32_t points = b.le<std::uint32_t>(116);
  const double dx = b.le<float>(120), dy = b.le<float>(124), zscale = b.le<float>(128);
  const std::string dx_unit = b.text(180, 16), dy_unit = b.text(196, 16), z_unit = b.text(212, 16);
  const int inversion = b.le<std::uint16_t>(290);
  const int second = b.le<std::uint16_t>(306), minute = b.le<std::uint16_t>(308), hour = b.le<std::uint16_t>(310);
  const int day = b.le<std::uint16_t>(312), month = b.le<std::uint16_t>(314), year = b.le<std::uint16_t>(316);
  const std::size_t comment_size = b.le<std::uint16_t>(334), private_size = b.le<std::uint16_t>(336);
  if (bits != 16 && bits != 32) fail(path, "unsupported point size of " + std::to_string(bits) + " bits (16 or 32)");
  internal::check_grid_size(path, ny, nx);
  if (points != std::uint32_t(nx) * std::uint32_t(ny))
    fail(path,
         "point count " + std::to_string(points) + " differs from " + std::to_string(nx) + " x " + std::to_string(ny));
  internal::check_step(path, dx, "x step");
  internal::check_step(path, dy, "y step");
  if (!std::isfinite(zscale) || zscale == 0) fail(path, "z scale is zero or not a number");
  const double fx = unit_factor(path, dx_unit, "x"), fy = unit_factor(path, dy_unit, "y");
  const double fz = unit_factor(path, z_unit, "z");
  const std::size_t start = header_size + comment_size + private_size, bytes = bits / 8, n = points;
  b.need(start, bytes * n, "the height data");
  std::vector<double> z(n);
  const double sign = inversion == 0 ? 1.0 : -1.0;
  for (std::int32_t i = 0; i < ny; ++i)
    for (std::int32_t j = 0; j < nx; ++j) {
      const std::size_t k = std::size_t(i) * nx + j;
      const std::int32_t c = bits == 16 ? b.le<std::int16_t>(start + 2 * k) : b.le<std::int32_t>(start + 4 * k);
      const std::int32_t ti = inversion == 3 ? ny - 1 - i : i, tj = inversion == 2 ? nx - 1 - j : j;
      z[std::size_t(ti) * nx + tj] =
          (special_points != 0 && c < zmin) ? std::numeric_limits<double>::quiet_NaN() : sign * c * zscale * fz;
    }
  HeightMap m = internal::grid_from_values(path, std::move(z), ny, nx, dx * fx, dy * fy);
  m.metadata.format = "Digital Surf SUR";
  m.metadata.vendor = "Digital Surf";
  m.metadata.instrument = internal::latin1_to_utf8(operator_name);
  m.metadata.channel = internal::latin1_to_utf8(object);
  m.metadata.channels = {m.metadata.channel};
  if (year > 0 && month >= 1 && month <= 12 && day >= 1 && day <= 31) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d", year, month, day, hour, minute, second);
    m.metadata.date = buf;
  }
  if (comment_size > 0) m.metadata.comment = internal::latin1_to_utf8(b.text(header_size, comment_size));
  return m;
}

} // namespace grainshape::roughness
