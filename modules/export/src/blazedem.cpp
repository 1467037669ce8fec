#include "grainshape/export/blazedem.h"

#include "grainshape/core/exceptions.h"
#include "internal/paths.h"
#include "internal/prepare.h"

#include <array>
#include <sstream>

namespace grainshape {

using internal::fmt;

ExportReport write_blazedem_pobj(const ParticleSet& particles, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (particles.empty()) throw InvalidInputError(path + ": no particles to write");
  ExportReport report;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto p = internal::prepare_convex(particles[i].mesh, options, internal::item_name(options, i, particles.size()),
                                          true, report.warnings);
    const internal::ConvexPolytope P = internal::convex_polytope(p.mesh);
    std::ostringstream o;
    o << P.V.rows() << '\n';
    for (Eigen::Index v = 0; v < P.V.rows(); ++v) o << fmt(P.V(v, 0)) << ' ' << fmt(P.V(v, 1)) << ' ' << fmt(P.V(v, 2)) << '\n';
    o << P.faces.size() << '\n';
    for (const auto& f : P.faces) {
      o << f.size();
      for (int id : f) o << ' ' << id;
      o << '\n';
    }
    const std::string file = internal::numbered_path(path, i, particles.size());
    internal::write_text(file, o.str());
    report.files.push_back(file);
    auto info = p.info;
    info.elements = P.V.rows();
    report.particles.push_back(info);
  }
  return report;
}

Mesh read_blazedem_pobj(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  std::size_t i = 0;
  auto next = [&]() {
    while (i < lines.size() && internal::tokens(lines[i]).empty()) ++i;
    if (i >= lines.size()) throw IOError(path + ": truncated");
    return internal::tokens(lines[i++]);
  };
  Mesh m;
  const long nv = std::stol(next().at(0));
  if (nv < 4) throw IOError(path + ": fewer than 4 vertices");
  m.V.resize(nv, 3);
  for (long v = 0; v < nv; ++v) {
    const auto t = next();
    if (t.size() != 3) throw IOError(path + ": line " + std::to_string(i) + ": expected 'x y z'");
    for (int k = 0; k < 3; ++k) m.V(v, k) = internal::parse_double(t[k], path, i);
  }
  const long nf = std::stol(next().at(0));
  std::vector<std::array<int, 3>> tris;
  for (long f = 0; f < nf; ++f) {
    const auto t = next();
    const std::size_t n = std::stoul(t.at(0));
    if (n < 3 || t.size() != n + 1) throw IOError(path + ": line " + std::to_string(i) + ": malformed face");
    std::vector<int> ids;
    for (std::size_t k = 1; k <= n; ++k) {
      const long id = std::stol(t[k]);
      if (id < 0 || id >= nv) throw IOError(path + ": line " + std::to_string(i) + ": vertex id out of range");
      ids.push_back(static_cast<int>(id));
    }
    for (std::size_t k = 1; k + 1 < ids.size(); ++k) tris.push_back({ids[0], ids[k], ids[k + 1]});
  }
  m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t t = 0; t < tris.size(); ++t) m.F.row(static_cast<Eigen::Index>(t)) << tris[t][0], tris[t][1], tris[t][2];
  return m;
}

} // namespace grainshape
