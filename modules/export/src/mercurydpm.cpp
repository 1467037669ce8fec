#include "grainshape/export/mercurydpm.h"

#include "grainshape/core/exceptions.h"
#include "internal/paths.h"
#include "internal/prepare.h"

#include <filesystem>
#include <sstream>

namespace grainshape {

using internal::fmt;

namespace {
std::string rows(const Eigen::Matrix3d& m) {
  std::ostringstream o;
  for (int r = 0; r < 3; ++r) o << fmt(m(r, 0)) << ',' << fmt(m(r, 1)) << ',' << fmt(m(r, 2)) << '\n';
  return o.str();
}
Eigen::Matrix3d read_rows(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  Eigen::Matrix3d m;
  if (lines.size() < 3) throw IOError(path + ": expected three rows");
  for (int r = 0; r < 3; ++r) {
    const auto t = internal::tokens(lines[r], true);
    if (t.size() != 3) throw IOError(path + ": line " + std::to_string(r + 1) + ": expected three values");
    for (int c = 0; c < 3; ++c) m(r, c) = internal::parse_double(t[c], path, r + 1);
  }
  return m;
}
} // namespace

ExportReport write_mercurydpm_clumps(const ClumpSet& clumps, const std::string& directory, const ExportOptions& options) {
  validate_export_options(options);
  if (clumps.empty()) throw InvalidInputError(directory + ": no clumps to write");
  namespace fs = std::filesystem;
  ExportReport report;
  for (std::size_t i = 0; i < clumps.size(); ++i) {
    const auto p = internal::prepare_clump(clumps[i], options, internal::item_name(options, i, clumps.size()), true);
    const fs::path base = fs::path(directory) / p.info.name;
    internal::make_directories((base / "clump").string());
    internal::make_directories((base / "inertia").string());
    std::ostringstream c;
    for (Eigen::Index s = 0; s < p.clump.size(); ++s)
      c << fmt(p.clump.centres(s, 0)) << ',' << fmt(p.clump.centres(s, 1)) << ',' << fmt(p.clump.centres(s, 2)) << ','
        << fmt(p.clump.radii(s)) << '\n';
    const std::string files[4] = {(base / "clump" / "clump.txt").string(), (base / "inertia" / "mass.txt").string(),
                                  (base / "inertia" / "toi.txt").string(), (base / "inertia" / "pd.txt").string()};
    internal::write_text(files[0], c.str());
    internal::write_text(files[1], fmt(p.info.mass) + "\n");
    internal::write_text(files[2], rows(p.info.principal_moments.asDiagonal().toDenseMatrix()));
    internal::write_text(files[3], rows(Eigen::Matrix3d::Identity()));
    for (const auto& f : files) report.files.push_back(f);
    report.particles.push_back(p.info);
  }
  return report;
}

MercuryClump read_mercurydpm_clump(const std::string& clump_directory) {
  namespace fs = std::filesystem;
  const fs::path base(clump_directory);
  MercuryClump m;
  m.name = base.filename().string();
  const std::string cpath = (base / "clump" / "clump.txt").string();
  const auto lines = internal::split_lines(internal::read_text(cpath));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto t = internal::tokens(lines[i], true);
    if (t.empty()) continue;
    if (t.size() != 4) throw IOError(cpath + ": line " + std::to_string(i + 1) + ": expected 'x,y,z,r'");
    m.clump.add(Eigen::Vector3d(internal::parse_double(t[0], cpath, i + 1), internal::parse_double(t[1], cpath, i + 1),
                                internal::parse_double(t[2], cpath, i + 1)),
                internal::parse_double(t[3], cpath, i + 1));
  }
  if (m.clump.size() == 0) throw IOError(cpath + ": no pebbles");
  const std::string mpath = (base / "inertia" / "mass.txt").string();
  const auto ml = internal::split_lines(internal::read_text(mpath));
  if (ml.empty()) throw IOError(mpath + ": empty");
  m.mass = internal::parse_double(internal::tokens(ml[0]).at(0), mpath, 1);
  m.toi = read_rows((base / "inertia" / "toi.txt").string());
  m.pd = read_rows((base / "inertia" / "pd.txt").string());
  return m;
}

} // namespace grainshape
