#include "grainshape/roughness/molecular_imaging_mi.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <cmath>
#include <map>

namespace grainshape::roughness {

using internal::fail;

namespace {

constexpr std::size_t key_width = 14;

struct Buffer {
  std::string label, unit;
  double range = 0;
};

struct Header {
  std::map<std::string, std::string> keys;
  std::vector<Buffer> buffers;
  std::string data; // BINARY, BINARY_32, "" (= BINARY) or ASCII
  std::size_t data_start = 0;
};

Header parse_header(const std::string& path, const std::string& text) {
  if (text.rfind("fileType", 0) != 0) fail(path, "not a Molecular Imaging file (no fileType line at the start)");
  Header h;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) fail(path, "truncated header: no 'data' line");
    std::string_view line = std::string_view(text).substr(start, end - start);
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == ' ') continue; // indented lines continue a value
    const std::string key(internal::trim(line.substr(0, std::min(key_width, line.size()))));
    const std::string value(line.size() > key_width ? internal::trim(line.substr(key_width)) : std::string_view());
    if (key == "data") {
      h.data = value;
      h.data_start = start;
      break;
    }
    if (key == "bufferLabel") h.buffers.push_back({value, "", 0});
    else if (!h.buffers.empty() && key == "bufferUnit") h.buffers.back().unit = value;
    else if (!h.buffers.empty() && key == "bufferRange") internal::parse_double(value, h.buffers.back().range);
    else h.keys.emplace(key, value);
  }
  if (h.keys["fileType"] != "Image")
    fail(path, "Molecular Imaging file of type '" + h.keys["fileType"] + "' is not supported (only Image)");
  if (h.data != "BINARY" && h.data != "BINARY_32" && !h.data.empty())
    fail(path, "Molecular Imaging data '" + h.data + "' is not supported (BINARY or BINARY_32)");
  if (h.buffers.empty()) fail(path, "no data buffer (bufferLabel) in the header");
  return h;
}

double number(const std::string& path, const std::map<std::string, std::string>& keys, const char* key) {
  const auto it = keys.find(key);
  double v = 0;
  if (it == keys.end() || !internal::parse_double(it->second, v) || !std::isfinite(v))
    fail(path, std::string("header key ") + key + " is missing or not a number");
  return v;
}

} // namespace

std::vector<std::string> molecular_imaging_channels(const std::string& path) {
  const Header h = parse_header(path, internal::read_file(path));
  std::vector<std::string> names;
  for (const Buffer& b : h.buffers) names.push_back(b.label);
  return names;
}

HeightMap read_molecular_imaging(const std::string& path, const std::string& channel) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  const Header h = parse_header(path, data);
  std::vector<std::string> names;
  for (const Buffer& buf : h.buffers) names.push_back(buf.label);
  const std::size_t index = internal::select_channel(path, names, channel);
  const double nx_d = number(path, h.keys, "xPixels"), ny_d = number(path, h.keys, "yPixels");
  internal::check_grid_size(path, static_cast<long long>(ny_d), static_cast<long long>(nx_d));
  const long long nx = static_cast<long long>(nx_d), ny = static_cast<long long>(ny_d);
  const double lx = number(path, h.keys, "xLength"), ly = number(path, h.keys, "yLength");
  internal::check_step(path, lx, "xLength");
  internal::check_step(path, ly, "yLength");
  const bool wide = h.data == "BINARY_32";
  const std::size_t el = wide ? 4 : 2, n = std::size_t(nx) * ny;
  b.need(h.data_start, h.buffers.size() * n * el, "the data of all " + std::to_string(h.buffers.size()) + " channels");
  const std::size_t start = h.data_start + index * n * el;
  b.need(start, n * el, "the data of channel " + names[index]);
  const Buffer& buf = h.buffers[index];
  const double fz = metres_per_unit(buf.unit);
  const double scale = buf.range / (wide ? 2147483648.0 : 32768.0) * (fz != 0 ? fz : 1.0);
  std::vector<double> z(n);
  // The last line of a buffer is the top of the image: row 0 = y 0 is the file's last line.
  for (long long i = 0; i < ny; ++i)
    for (long long j = 0; j < nx; ++j) {
      const std::size_t k = std::size_t(i) * nx + j;
      const double c = wide ? b.le<std::int32_t>(start + 4 * k) : b.le<std::int16_t>(start + 2 * k);
      z[std::size_t(ny - 1 - i) * nx + j] = c * scale;
    }
  HeightMap m = internal::grid_from_values(path, std::move(z), ny, nx, lx / nx, ly / ny);
  m.metadata.format = "Molecular Imaging MI";
  m.metadata.vendor = "Molecular Imaging / Agilent";
  if (const auto it = h.keys.find("version"); it != h.keys.end()) m.metadata.software = it->second;
  if (const auto it = h.keys.find("dateAcquired"); it != h.keys.end()) m.metadata.date = it->second;
  m.metadata.channel = names[index];
  m.metadata.channel_index = static_cast<int>(index);
  m.metadata.channels = names;
  if (fz == 0) m.metadata.value_unit = buf.unit;
  return m;
}

} // namespace grainshape::roughness
