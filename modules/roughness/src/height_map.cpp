#include "grainshape/roughness/height_map.h"

#include "grainshape/core/exceptions.h"

#include <cmath>

namespace grainshape::roughness {

Eigen::Index valid_count(const HeightMap& map) {
  return map.has_mask() ? static_cast<Eigen::Index>(map.valid.count()) : map.z.size();
}

Eigen::Index valid_count(const Profile& profile) {
  return profile.has_mask() ? static_cast<Eigen::Index>(profile.valid.count()) : profile.z.size();
}

namespace {
bool good_step(double d) { return std::isfinite(d) && d > 0; }
} // namespace

void validate(const HeightMap& map, const std::string& what) {
  if (map.z.size() == 0) throw InvalidInputError(what + ": no points");
  if (!good_step(map.dx) || !good_step(map.dy))
    throw InvalidInputError(what + ": sampling steps must be finite and > 0 (dx " + std::to_string(map.dx) +
                            ", dy " + std::to_string(map.dy) + ")");
  if (map.has_mask() && (map.valid.rows() != map.z.rows() || map.valid.cols() != map.z.cols()))
    throw InvalidInputError(what + ": validity mask is " + std::to_string(map.valid.rows()) + "x" +
                            std::to_string(map.valid.cols()) + ", heights are " + std::to_string(map.z.rows()) +
                            "x" + std::to_string(map.z.cols()));
  for (Eigen::Index i = 0; i < map.rows(); ++i)
    for (Eigen::Index j = 0; j < map.cols(); ++j)
      if (map.is_valid(i, j) && !std::isfinite(map.z(i, j)))
        throw InvalidInputError(what + ": non-finite height at row " + std::to_string(i) + ", column " +
                                std::to_string(j) + " (mark missing points in the validity mask)");
  if (valid_count(map) == 0) throw InvalidInputError(what + ": no valid points");
}

void validate(const Profile& profile, const std::string& what) {
  if (profile.z.size() == 0) throw InvalidInputError(what + ": no points");
  if (!good_step(profile.dx)) throw InvalidInputError(what + ": sampling step must be finite and > 0");
  if (profile.has_mask() && profile.valid.size() != profile.z.size())
    throw InvalidInputError(what + ": validity mask size differs from the number of heights");
  if (profile.x.size() != 0 && profile.x.size() != profile.z.size())
    throw InvalidInputError(what + ": recorded positions x differ in number from the heights");
  for (Eigen::Index k = 0; k < profile.size(); ++k)
    if (profile.is_valid(k) && !std::isfinite(profile.z(k)))
      throw InvalidInputError(what + ": non-finite height at point " + std::to_string(k));
  if (valid_count(profile) == 0) throw InvalidInputError(what + ": no valid points");
}

HeightMap rotated_90(const HeightMap& map) {
  // New column j' runs along old −y, new row i' along old x: z'(i', j') = z(rows−1−j', i').
  HeightMap r;
  const Eigen::Index m = map.rows(), n = map.cols();
  r.z.resize(n, m);
  if (map.has_mask()) r.valid.resize(n, m);
  for (Eigen::Index ip = 0; ip < n; ++ip)
    for (Eigen::Index jp = 0; jp < m; ++jp) {
      r.z(ip, jp) = map.z(m - 1 - jp, ip);
      if (map.has_mask()) r.valid(ip, jp) = map.valid(m - 1 - jp, ip);
    }
  r.dx = map.dy;
  r.dy = map.dx;
  r.units = map.units;
  return r;
}

Profile row_profile(const HeightMap& map, Eigen::Index i) {
  Profile p;
  p.z = map.z.row(i).transpose();
  if (map.has_mask()) p.valid = map.valid.row(i).transpose();
  p.dx = map.dx;
  p.x0 = map.x0;
  p.units = map.units;
  return p;
}

namespace {
/// The unit with every spelling of the micro sign replaced by "u", trimmed.
std::string fold_micro(std::string u) {
  const auto t = u.find_first_not_of(" \t");
  if (t == std::string::npos) return "";
  u = u.substr(t, u.find_last_not_of(" \t") - t + 1);
  for (const char* mu : {"\xC2\xB5", "\xCE\xBC", "\xB5", "\xE6"}) {
    const std::string m(mu);
    for (std::size_t p = u.find(m); p != std::string::npos; p = u.find(m)) u.replace(p, m.size(), "u");
  }
  return u;
}
} // namespace

double metres_per_unit(const std::string& unit) {
  const std::string u = fold_micro(unit);
  if (u == "m") return 1.0;
  if (u == "micron" || u == "microns") return 1e-6;
  if (u == "A" || u == "\xC3\x85" || u == "\xC5" || u == "Angstrom") return 1e-10;
  if (u == "in" || u == "inch") return 0.0254;
  if (u == "mil") return 25.4e-6;
  if (u.size() == 2 && u[1] == 'm') {
    switch (u[0]) {
    case 'f': return 1e-15;
    case 'p': return 1e-12;
    case 'n': return 1e-9;
    case 'u': return 1e-6;
    case 'm': return 1e-3;
    case 'c': return 1e-2;
    case 'd': return 1e-1;
    case 'k': return 1e3;
    default: break;
    }
  }
  return 0.0;
}

std::string canonical_length_unit(const std::string& unit) {
  const std::string u = fold_micro(unit);
  if (metres_per_unit(u) == 0) return unit;
  if (u == "um" || u == "micron" || u == "microns") return "\xC2\xB5m";
  if (u == "\xC3\x85" || u == "\xC5" || u == "Angstrom") return "A";
  return u;
}

} // namespace grainshape::roughness
