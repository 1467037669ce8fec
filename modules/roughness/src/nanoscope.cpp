#include "grainshape/roughness/nanoscope.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <regex>

namespace grainshape::roughness {

using internal::fail;

namespace {

using Section = std::map<std::string, std::string>; // lower-case key → value

struct Header {
  Section file, equipment, scanner; // "File list", "Equipment list", "Scanner list" + "Ciao scan list"
  std::vector<Section> images;      // one per "Ciao image list"
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

Header parse_header(const std::string& path, const std::string& data) {
  if (data.rfind("\\*File list", 0) != 0) fail(path, "not a NanoScope file (no \\*File list at the start)");
  Header h;
  Section* current = nullptr;
  std::size_t start = 0;
  bool ended = false;
  while (start < data.size() && start < (64u << 20)) {
    std::size_t end = data.find('\n', start);
    if (end == std::string::npos) end = data.size();
    const std::string line(internal::trim(std::string_view(data).substr(start, end - start)));
    start = end + 1;
    if (line.empty()) continue;
    if (lower(line) == "\\*file list end") {
      ended = true;
      break;
    }
    if (line.rfind("\\*", 0) == 0) {
      const std::string name = lower(line.substr(2));
      if (name == "file list") current = &h.file;
      else if (name == "equipment list") current = &h.equipment;
      else if (name == "scanner list" || name == "ciao scan list") current = &h.scanner;
      else if (name == "ciao image list") current = &h.images.emplace_back();
      else current = nullptr;
    } else if (line.front() == '\\') {
      if (!current) continue;
      const std::size_t colon = line.find(": ");
      const std::string key = lower(line.substr(1, colon == std::string::npos ? std::string::npos : colon - 1));
      std::string value = colon == std::string::npos ? "" : std::string(internal::trim(line.substr(colon + 2)));
      current->emplace(key, internal::latin1_to_utf8(value));
    } else {
      fail(path, "corrupt header: a line does not start with a backslash");
    }
  }
  if (!ended) fail(path, "truncated or corrupt header: no \\*File list end");
  if (h.images.empty()) fail(path, "no image (Ciao image list) in the file");
  return h;
}

std::string get(const Section& s, const std::string& key) {
  const auto it = s.find(key);
  return it == s.end() ? std::string() : it->second;
}

double number(const std::string& path, const std::string& text, const std::string& what) {
  double v = 0;
  if (!internal::parse_double(text, v) || !std::isfinite(v)) fail(path, what + " is not a number: '" + text + "'");
  return v;
}

/// NanoScope writes µm as "~m".
double length_factor(const std::string& unit) {
  std::string u = unit;
  if (!u.empty() && u[0] == '~') u = "um";
  return metres_per_unit(u);
}

std::string channel_name(const std::string& path, const Section& image) {
  static const std::regex re(R"(^S \[(.*?)\] )");
  std::smatch m;
  const std::string s = get(image, "@2:image data");
  if (!std::regex_search(s, m, re)) fail(path, "image section without a parsable '@2:Image Data' entry");
  return m[1];
}

} // namespace

std::vector<std::string> nanoscope_channels(const std::string& path) {
  const std::string data = internal::read_file(path);
  const Header h = parse_header(path, data);
  std::vector<std::string> names;
  for (const Section& s : h.images) names.push_back(channel_name(path, s));
  return names;
}

HeightMap read_nanoscope(const std::string& path, const std::string& channel) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  const Header h = parse_header(path, data);
  std::vector<std::string> names;
  for (const Section& s : h.images) names.push_back(channel_name(path, s));
  const std::size_t index = internal::select_channel(path, names, channel);
  // Every channel's data must lie in the file, not only the one read: a cut file is truncated.
  for (std::size_t k = 0; k < h.images.size(); ++k) {
    const Section& s = h.images[k];
    double off = 0, len = 0;
    if (internal::parse_double(get(s, "data offset"), off) && internal::parse_double(get(s, "data length"), len) &&
        off >= 0 && len >= 0 && off + len > static_cast<double>(data.size()))
      fail(path, "truncated: channel " + std::to_string(k) + " (" + names[k] + ") needs bytes up to " +
                     std::to_string(static_cast<long long>(off + len)) + ", the file has " +
                     std::to_string(data.size()));
  }
  const Section& img = h.images[index];
  const std::string name = names[index];

  const double nx_d = number(path, get(img, "samps/line"), "Samps/line");
  const double ny_d = number(path, get(img, "number of lines"), "Number of lines");
  internal::check_grid_size(path, static_cast<long long>(ny_d), static_cast<long long>(nx_d));
  const long long nx = static_cast<long long>(nx_d), ny = static_cast<long long>(ny_d);
  const double offset = number(path, get(img, "data offset"), "Data offset");
  const int elsize = static_cast<int>(number(path, get(img, "bytes/pixel"), "Bytes/pixel"));
  if (elsize != 2 && elsize != 4)
    fail(path, "channel " + name + ": unsupported " + std::to_string(elsize) + " bytes per pixel");
  if (offset < 0 || offset > 1e15) fail(path, "bad Data offset");

  // "Scan Size: 500 500 nm" (older files: "500 nm" for square scans).
  std::vector<std::string> scan;
  {
    std::string s = get(img, "scan size");
    for (std::size_t p = 0; p < s.size();) {
      const std::size_t q = s.find(' ', p);
      scan.push_back(s.substr(p, q == std::string::npos ? std::string::npos : q - p));
      p = q == std::string::npos ? s.size() : q + 1;
    }
  }
  if (scan.size() == 2) scan.insert(scan.begin() + 1, scan[0]);
  if (scan.size() < 3) fail(path, "channel " + name + ": Scan Size is not 'x y unit'");
  const double fxy = length_factor(scan[2]);
  if (fxy == 0) fail(path, "channel " + name + ": unknown scan size unit '" + scan[2] + "'");
  const double sx = number(path, scan[0], "Scan Size") * fxy, sy = number(path, scan[1], "Scan Size") * fxy;

  // "@2:Z scale: V [Sens. Zsens] (0.005035400 V/LSB) 2.910461 V"
  static const std::regex zre(R"(^V (?:\[(.*?)\]|)\s*\(([-0-9.eE+]+) (.*)/LSB\) ([-0-9.eE+]+) (.*)$)");
  std::smatch zm;
  const std::string zs = get(img, "@2:z scale");
  if (!std::regex_search(zs, zm, zre)) fail(path, "channel " + name + ": unparsable '@2:Z scale': '" + zs + "'");
  const std::string quantity = zm[1];
  const double hard = number(path, zm[4], "Z scale") / 65536.0;
  std::string unit = zm[5];
  double soft = 1.0;
  if (!quantity.empty()) {
    // "@Sens. Zsens: V 20.82646 nm/V"
    const std::string s = get(h.scanner, "@" + lower(quantity));
    static const std::regex sre(R"(^V\s+([-0-9.eE+]+)\s*(\S*))");
    std::smatch sm;
    if (!std::regex_search(s, sm, sre))
      fail(path, "channel " + name + ": no soft scale '@" + quantity + "' in the scanner list");
    soft = number(path, sm[1], quantity);
    const std::string su = sm[2];
    if (const std::size_t slash = su.find('/'); slash != std::string::npos) unit = su.substr(0, slash);
  }
  double scale = hard * soft * (elsize == 4 ? 1.0 / 65536 : 1.0);
  const double fz = length_factor(unit);
  const std::size_t start = static_cast<std::size_t>(offset), n = std::size_t(nx) * ny;
  b.need(start, n * elsize, "the data of channel " + name);
  if (fz != 0) scale *= fz;
  std::vector<double> z(n);
  // The file's first line is the bottom of the image: row 0 = y 0 is the last line written.
  for (long long i = 0; i < ny; ++i)
    for (long long j = 0; j < nx; ++j) {
      const std::size_t k = std::size_t(i) * nx + j;
      const double c = elsize == 2 ? b.le<std::int16_t>(start + 2 * k) : b.le<std::int32_t>(start + 4 * k);
      z[std::size_t(ny - 1 - i) * nx + j] = c * scale;
    }
  HeightMap m = internal::grid_from_values(path, std::move(z), ny, nx, sx / nx, sy / ny);
  m.metadata.format = "Bruker NanoScope";
  m.metadata.vendor = "Bruker";
  m.metadata.instrument = get(h.equipment, "microscope");
  if (m.metadata.instrument.empty()) m.metadata.instrument = get(h.equipment, "description");
  m.metadata.software = get(h.file, "version");
  m.metadata.date = get(h.file, "date");
  m.metadata.channel = name;
  m.metadata.channel_index = static_cast<int>(index);
  m.metadata.channels = names;
  if (fz == 0) m.metadata.value_unit = unit;
  return m;
}

} // namespace grainshape::roughness
