#include "grainshape/export/edem.h"

#include "grainshape/core/exceptions.h"
#include "internal/paths.h"
#include "internal/prepare.h"

#include <cctype>
#include <sstream>

namespace grainshape {

using internal::fmt;

ExportReport write_edem_csv(const ClumpSet& clumps, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (clumps.empty()) throw InvalidInputError(path + ": no clumps to write");
  ExportReport report;
  for (std::size_t i = 0; i < clumps.size(); ++i) {
    const auto p = internal::prepare_clump(clumps[i], options, internal::item_name(options, i, clumps.size()), true);
    std::ostringstream o;
    for (Eigen::Index s = 0; s < p.clump.size(); ++s)
      o << fmt(p.clump.centres(s, 0)) << ',' << fmt(p.clump.centres(s, 1)) << ',' << fmt(p.clump.centres(s, 2)) << ','
        << fmt(p.clump.radii(s)) << '\n';
    const std::string file = internal::numbered_path(path, i, clumps.size());
    internal::write_text(file, o.str());
    report.files.push_back(file);
    report.particles.push_back(p.info);
  }
  return report;
}

Clump read_edem_csv(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  Clump c;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto t = internal::tokens(lines[i], true);
    if (t.empty()) continue;
    if (i == 0 && std::isalpha(static_cast<unsigned char>(t[0][0]))) continue; // column names
    if (t.size() != 4) throw IOError(path + ": line " + std::to_string(i + 1) + ": expected 'x,y,z,radius'");
    internal::add_sphere(c, t, path, i + 1);
  }
  if (c.size() == 0) throw IOError(path + ": no spheres");
  return c;
}

} // namespace grainshape
