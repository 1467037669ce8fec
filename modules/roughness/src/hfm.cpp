#include "grainshape/roughness/hfm.h"

#include "internal/reader_util.h"
#include "internal/text_io.h"

#include <cmath>
#include <limits>

namespace grainshape::roughness {

using internal::fail;

bool is_hfm(const std::string& head) { return head.rfind("X;Y;valid", 0) == 0; }

Profile read_hfm(const std::string& path) {
  const std::string text = internal::read_file(path);
  if (!is_hfm(text)) fail(path, "not an HFM line scan (no 'X;Y;valid' header)");
  const std::vector<std::string_view> lines = internal::split_lines(text);
  if (lines.size() < 3) fail(path, "no data lines");
  const std::vector<std::string_view> units = internal::split_fields(lines[1]);
  if (units.size() < 2) fail(path, "line 2: expected the units '[mm];[mm];[1/0]'");
  const auto unit = [&](std::string_view u, const char* axis) {
    u = internal::trim(u);
    if (u.size() >= 2 && u.front() == '[' && u.back() == ']') u = u.substr(1, u.size() - 2);
    const double f = metres_per_unit(std::string(u));
    if (f == 0) fail(path, std::string("unknown ") + axis + " unit '" + std::string(u) + "'");
    return f;
  };
  const double fx = unit(units[0], "X"), fz = unit(units[1], "Y (height)");
  std::vector<double> x, z;
  std::vector<char> ok;
  for (std::size_t l = 2; l < lines.size(); ++l) {
    const std::string_view t = internal::trim(lines[l]);
    if (t.empty()) continue;
    const auto f = internal::split_fields(t);
    double xv = 0, zv = 0, v = 1;
    if (f.size() < 2 || !internal::parse_double(f[0], xv) || !internal::parse_double(f[1], zv) ||
        (f.size() > 2 && !internal::parse_double(f[2], v)) || !std::isfinite(xv))
      fail(path, "line " + std::to_string(l + 1) + ": expected 'x;y;valid' numbers");
    x.push_back(xv);
    z.push_back(zv);
    ok.push_back(v != 0 && std::isfinite(zv));
  }
  const std::size_t n = x.size();
  if (n < 2) fail(path, "fewer than two points");
  const double dx = (x.back() - x.front()) / static_cast<double>(n - 1);
  if (!(dx > 0)) fail(path, "x does not increase");
  for (std::size_t k = 0; k < n; ++k)
    if (std::abs(x[k] - (x.front() + k * dx)) > 0.01 * dx + 1e-6 * std::abs(x[k]))
      fail(path, "non-uniform x at point " + std::to_string(k) + " (line " + std::to_string(k + 3) + ")");
  Profile p;
  p.z.resize(static_cast<Eigen::Index>(n));
  bool any_invalid = false;
  for (std::size_t k = 0; k < n; ++k) {
    p.z(static_cast<Eigen::Index>(k)) = ok[k] ? z[k] * fz : std::numeric_limits<double>::quiet_NaN();
    any_invalid |= !ok[k];
  }
  if (any_invalid) {
    p.valid.resize(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) p.valid(static_cast<Eigen::Index>(k)) = ok[k] != 0;
    if (p.valid.count() == 0) fail(path, "no valid points");
  }
  p.dx = dx * fx;
  p.x0 = x.front() * fx;
  p.units = "m";
  p.metadata.format = "HFM line scan";
  p.metadata.channels = {"Y"};
  p.metadata.channel = "Y";
  return p;
}

} // namespace grainshape::roughness
