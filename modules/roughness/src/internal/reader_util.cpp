#include "internal/reader_util.h"

#include "internal/text_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace grainshape::roughness::internal {

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
} // namespace

std::size_t select_channel(const std::string& path, const std::vector<std::string>& names, const std::string& wanted,
                           std::size_t fallback) {
  if (names.empty()) fail(path, "no data channel in the file");
  if (wanted.empty()) return std::min(fallback, names.size() - 1);
  if (std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c); }) && wanted.size() < 9) {
    const std::size_t k = std::stoul(wanted);
    if (k < names.size()) return k;
  } else {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (lower(names[k]) == lower(wanted)) return k;
  }
  std::string list;
  for (std::size_t k = 0; k < names.size(); ++k) list += (k ? ", " : "") + std::to_string(k) + " " + names[k];
  fail(path, "no channel '" + wanted + "' (channels: " + list + ")");
}

HeightMap grid_from_values(const std::string& path, std::vector<double>&& values, long long rows, long long cols,
                           double dx, double dy) {
  HeightMap m;
  m.z = Eigen::Map<const HeightGrid>(values.data(), rows, cols);
  long long invalid = 0;
  for (double v : values) invalid += std::isfinite(v) ? 0 : 1;
  if (invalid == rows * cols) fail(path, "no valid points");
  if (invalid > 0) {
    m.valid.resize(rows, cols);
    for (long long i = 0; i < rows; ++i)
      for (long long j = 0; j < cols; ++j) m.valid(i, j) = std::isfinite(m.z(i, j));
  }
  m.dx = dx;
  m.dy = dy;
  m.units = "m";
  return m;
}

void check_grid_size(const std::string& path, long long rows, long long cols) {
  if (rows < 1 || cols < 1 || rows > 1000000 || cols > 1000000 || rows * cols > 400000000LL)
    fail(path, "implausible grid size " + std::to_string(cols) + " x " + std::to_string(rows) + " (corrupt header?)");
}

void check_step(const std::string& path, double step, const char* what) {
  if (!std::isfinite(step) || !(step > 0)) fail(path, std::string(what) + " is zero, negative or not a number");
}

std::string latin1_to_utf8(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

} // namespace grainshape::roughness::internal
