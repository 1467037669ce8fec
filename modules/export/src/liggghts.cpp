#include "grainshape/export/liggghts.h"

#include "grainshape/core/exceptions.h"
#include "internal/paths.h"
#include "internal/prepare.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace grainshape {

using internal::fmt;

namespace {
// LIGGGHTS insists on prime seeds > 10000 (it aborts without a message on the screen otherwise).
std::uint32_t next_prime(std::uint32_t n) {
  auto prime = [](std::uint32_t v) {
    if (v < 2) return false;
    for (std::uint32_t d = 2; static_cast<std::uint64_t>(d) * d <= v; ++d)
      if (v % d == 0) return false;
    return true;
  };
  while (!prime(n)) ++n;
  return n;
}
} // namespace

std::string liggghts_commands(const ExportReport& report, const ExportOptions& options, const LiggghtsOptions& l) {
  std::ostringstream o;
  o << "# grainshape export: LIGGGHTS multisphere templates (length " << unit_symbol(options.output_unit)
    << ", density " << fmt(options.density) << ")\n";
  std::uint32_t seed = next_prime(std::max<std::uint32_t>(l.seed, 10007));
  const std::size_t n = report.particles.size();
  for (std::size_t i = 0; i < n; ++i, seed = next_prime(seed + 1)) {
    const auto& p = report.particles[i];
    o << "fix pts" << i + 1 << " all particletemplate/multisphere " << seed << " atom_type " << l.atom_type
      << " density constant " << fmt(options.density) << " nspheres " << p.elements << " ntry " << l.ntry
      << " spheres file " << std::filesystem::path(report.files[i]).filename().string() << " scale 1 type " << i + 1;
    if (l.exact) {
      const auto& I = p.principal_moments;
      o << " mass " << fmt(p.mass) << " inertia_tensor " << fmt(I(0)) << " 0 0 " << fmt(I(1)) << " 0 " << fmt(I(2))
        << " use_density";
    }
    o << '\n';
  }
  o << "fix pdd1 all particledistribution/discrete " << seed << ' ' << n;
  for (std::size_t i = 0; i < n; ++i) o << " pts" << i + 1 << ' ' << fmt(1.0 / static_cast<double>(n));
  o << "\n# then: fix ms all multisphere, and insert with fix insert/pack or insert/stream distributiontemplate pdd1\n";
  return o.str();
}

ExportReport write_liggghts_multisphere(const ClumpSet& clumps, const std::string& path, const ExportOptions& options,
                                        const LiggghtsOptions& l) {
  validate_export_options(options);
  if (clumps.empty()) throw InvalidInputError(path + ": no clumps to write");
  if (l.ntry < 1000) throw InvalidInputError("LIGGGHTS: ntry must be >= 1000");
  ExportReport report;
  for (std::size_t i = 0; i < clumps.size(); ++i) {
    const auto p = internal::prepare_clump(clumps[i], options, internal::item_name(options, i, clumps.size()), true);
    std::ostringstream o;
    o << "# grainshape export: " << p.info.name << ", x y z r in the principal frame (length "
      << unit_symbol(options.output_unit) << ")\n";
    for (Eigen::Index s = 0; s < p.clump.size(); ++s)
      o << fmt(p.clump.centres(s, 0)) << ' ' << fmt(p.clump.centres(s, 1)) << ' ' << fmt(p.clump.centres(s, 2)) << ' '
        << fmt(p.clump.radii(s)) << '\n';
    const std::string file = internal::numbered_path(path, i, clumps.size());
    internal::write_text(file, o.str());
    report.files.push_back(file);
    report.particles.push_back(p.info);
  }
  std::filesystem::path cmd(path);
  cmd.replace_extension(".liggghts");
  internal::write_text(cmd.string(), liggghts_commands(report, options, l));
  report.files.push_back(cmd.string());
  return report;
}

Clump read_liggghts_spheres(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  Clump c;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto t = internal::tokens(lines[i]);
    if (t.empty() || t[0][0] == '#') continue;
    if (t.size() != 4) throw IOError(path + ": line " + std::to_string(i + 1) + ": expected 'x y z r'");
    internal::add_sphere(c, t, path, i + 1);
  }
  if (c.size() == 0) throw IOError(path + ": no spheres");
  return c;
}

} // namespace grainshape
