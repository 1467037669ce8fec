#include "grainshape/roughness/sensofar_plu.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <cmath>
#include <limits>

namespace grainshape::roughness {

using internal::fail;

namespace {
constexpr std::size_t header_size = 500;
constexpr float undefined = 1000001.0f;
constexpr std::uint32_t type_topography = 3;
} // namespace

HeightMap read_sensofar_plu(const std::string& path) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  b.need(0, header_size + 8, "the Sensofar header");
  const std::string date = b.text(0, 128), comment = b.text(132, 256);
  const float um_x = b.le<float>(404), um_y = b.le<float>(408);
  const std::uint32_t type = b.le<std::uint32_t>(428);
  const std::uint32_t objective = b.le<std::uint32_t>(440);
  const int layers = static_cast<unsigned char>(data[489]);
  if (type != type_topography)
    fail(path, "Sensofar measurement type " + std::to_string(type) + " is not supported (only 3, topography)");
  if (layers < 1) fail(path, "Sensofar file without layers");
  const std::uint32_t ny = b.le<std::uint32_t>(header_size), nx = b.le<std::uint32_t>(header_size + 4);
  internal::check_grid_size(path, ny, nx);
  internal::check_step(path, um_x, "micrometres per pixel in x");
  internal::check_step(path, um_y, "micrometres per pixel in y");
  const std::size_t start = header_size + 8, n = std::size_t(nx) * ny;
  b.need(start, 4 * n, "the height data");
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) {
    const float v = b.le<float>(start + 4 * k);
    z[k] = (v == undefined || !std::isfinite(v)) ? std::numeric_limits<double>::quiet_NaN() : 1e-6 * v;
  }
  HeightMap m = internal::grid_from_values(path, std::move(z), ny, nx, 1e-6 * um_x, 1e-6 * um_y);
  m.metadata.format = "Sensofar PLU";
  m.metadata.vendor = "Sensofar";
  m.metadata.date = date;
  m.metadata.comment = comment;
  if (!comment.empty()) m.metadata.comment += "; ";
  m.metadata.comment += "objective index " + std::to_string(objective);
  m.metadata.channel = "Topography";
  m.metadata.channels = {"Topography"};
  return m;
}

} // namespace grainshape::roughness
