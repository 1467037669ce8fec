#include "grainshape/export/pfc.h"

#include "grainshape/core/exceptions.h"
#include "internal/prepare.h"

#include <sstream>

namespace grainshape {

using internal::fmt;

namespace {
// Appending (not "(" + string) avoids GCC 12's false -Wrestrict warning (PR 105651).
std::string vec(double x, double y, double z) {
  std::string s(1, '(');
  s += fmt(x);
  s += ',';
  s += fmt(y);
  s += ',';
  s += fmt(z);
  s += ')';
  return s;
}
} // namespace

ExportReport write_pfc_clump_templates(const ClumpSet& clumps, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (clumps.empty()) throw InvalidInputError(path + ": no clumps to write");
  ExportReport report;
  std::ostringstream o;
  o << "; grainshape export: " << clumps.size() << " PFC3D clump template(s); length " << unit_symbol(options.output_unit)
    << "; unit-density inertia (PFC templates); density of the material " << fmt(options.density) << "\n";
  for (std::size_t i = 0; i < clumps.size(); ++i) {
    const auto p = internal::prepare_clump(clumps[i], options, internal::item_name(options, i, clumps.size()), true);
    const Eigen::Vector3d I = p.info.principal_moments / options.density;
    o << "clump template create name '" << p.info.name << "' ...\n    pebbles " << p.clump.size() << " ...\n";
    for (Eigen::Index s = 0; s < p.clump.size(); ++s)
      o << "        " << fmt(p.clump.radii(s)) << ' ' << vec(p.clump.centres(s, 0), p.clump.centres(s, 1), p.clump.centres(s, 2))
        << " ...\n";
    o << "    volume " << fmt(p.info.volume) << " ...\n    inertia " << fmt(I(0)) << ' ' << fmt(I(1)) << ' ' << fmt(I(2))
      << " 0 0 0 ...\n    position (0,0,0)\n";
    report.particles.push_back(p.info);
  }
  internal::write_text(path, o.str());
  report.files.push_back(path);
  return report;
}

std::vector<PfcClumpTemplate> read_pfc_clump_templates(const std::string& path) {
  // Parse each command's keywords.
  const std::vector<std::string> commands = internal::itasca_commands(path);
  std::vector<PfcClumpTemplate> out;
  for (std::string c : commands) {
    for (char& ch : c)
      if (ch == '(' || ch == ')' || ch == ',') ch = ' ';
    const auto t = internal::tokens(c);
    if (t.size() < 3 || t[0] != "clump" || t[1] != "template" || t[2] != "create")
      throw IOError(path + ": not a 'clump template create' command: " + c.substr(0, 60));
    PfcClumpTemplate tpl;
    for (std::size_t k = 3; k < t.size(); ++k) {
      auto num = [&](std::size_t j) {
        if (j >= t.size()) throw IOError(path + ": template '" + tpl.name + "': missing value after '" + t[k] + "'");
        return internal::parse_double(t[j], path, 0);
      };
      if (t[k] == "name") {
        tpl.name = t.at(++k);
        if (tpl.name.size() >= 2 && tpl.name.front() == '\'') tpl.name = tpl.name.substr(1, tpl.name.size() - 2);
      } else if (t[k] == "pebbles") {
        const long n = static_cast<long>(num(k + 1));
        k += 1;
        for (long s = 0; s < n; ++s, k += 4) tpl.clump.add(Eigen::Vector3d(num(k + 2), num(k + 3), num(k + 4)), num(k + 1));
      } else if (t[k] == "volume") {
        tpl.volume = num(++k);
      } else if (t[k] == "inertia") {
        for (int j = 0; j < 6; ++j) tpl.inertia(j) = num(k + 1 + j);
        k += 6;
      } else if (t[k] == "position") {
        tpl.position = Eigen::Vector3d(num(k + 1), num(k + 2), num(k + 3));
        k += 3;
      } else {
        throw IOError(path + ": unknown keyword '" + t[k] + "'");
      }
    }
    out.push_back(std::move(tpl));
  }
  if (out.empty()) throw IOError(path + ": no clump templates");
  return out;
}

} // namespace grainshape
