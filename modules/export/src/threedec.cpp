#include "grainshape/export/threedec.h"

#include "grainshape/core/exceptions.h"
#include "internal/prepare.h"

#include <array>
#include <algorithm>
#include <map>
#include <sstream>

namespace grainshape {

using internal::fmt;

ExportReport write_3dec_blocks(const ParticleSet& particles, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (particles.empty()) throw InvalidInputError(path + ": no particles to write");
  ExportReport report;
  std::ostringstream o;
  o << "; grainshape export: " << particles.size() << " 3DEC polyhedral block(s); length " << unit_symbol(options.output_unit)
    << "; faces clockwise seen from outside\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto p = internal::prepare_convex(particles[i].mesh, options, internal::item_name(options, i, particles.size()),
                                          false, report.warnings);
    const internal::ConvexPolytope P = internal::convex_polytope(p.mesh);
    o << "; " << p.info.name << ": volume " << fmt(p.info.volume) << ", mass " << fmt(p.info.mass) << "\nblock create polyhedron";
    for (const auto& f : P.faces) {
      o << " ...\n    face";
      for (auto it = f.rbegin(); it != f.rend(); ++it) // clockwise from outside
        o << " (" << fmt(P.V(*it, 0)) << ',' << fmt(P.V(*it, 1)) << ',' << fmt(P.V(*it, 2)) << ')';
    }
    o << "\n";
    auto info = p.info;
    info.elements = P.V.rows();
    report.particles.push_back(info);
  }
  o << "; set the material density of the blocks, e.g. block property density " << fmt(options.density) << "\n";
  internal::write_text(path, o.str());
  report.files.push_back(path);
  return report;
}

ParticleSet read_3dec_blocks(const std::string& path) {
  const std::vector<std::string> commands = internal::itasca_commands(path);
  ParticleSet out;
  for (std::string c : commands) {
    const auto head = internal::tokens(c);
    if (head.size() < 3 || head[0] != "block" || head[1] != "create" || head[2] != "polyhedron") continue;
    Particle part;
    part.source = path;
    part.name = "block " + std::to_string(out.size() + 1);
    std::map<std::array<double, 3>, int> index;
    std::vector<std::array<double, 3>> V;
    std::vector<std::array<int, 3>> tris;
    std::size_t pos = 0;
    while ((pos = c.find("face", pos)) != std::string::npos) {
      pos += 4;
      const auto end = c.find("face", pos);
      std::string body = c.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      for (char& ch : body)
        if (ch == '(' || ch == ')' || ch == ',') ch = ' ';
      const auto t = internal::tokens(body);
      if (t.size() < 9 || t.size() % 3) throw IOError(path + ": malformed face in " + part.name);
      std::vector<int> ids;
      for (std::size_t k = 0; k < t.size(); k += 3) {
        const std::array<double, 3> p{internal::parse_double(t[k], path, 0), internal::parse_double(t[k + 1], path, 0),
                                      internal::parse_double(t[k + 2], path, 0)};
        auto [it, fresh] = index.emplace(p, static_cast<int>(V.size()));
        if (fresh) V.push_back(p);
        ids.push_back(it->second);
      }
      // Clockwise in the file: reverse to counter-clockwise (outward).
      std::reverse(ids.begin(), ids.end());
      for (std::size_t k = 1; k + 1 < ids.size(); ++k) tris.push_back({ids[0], ids[k], ids[k + 1]});
    }
    part.mesh.V.resize(static_cast<Eigen::Index>(V.size()), 3);
    for (std::size_t v = 0; v < V.size(); ++v) part.mesh.V.row(static_cast<Eigen::Index>(v)) << V[v][0], V[v][1], V[v][2];
    part.mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
    for (std::size_t k = 0; k < tris.size(); ++k) part.mesh.F.row(static_cast<Eigen::Index>(k)) << tris[k][0], tris[k][1], tris[k][2];
    out.push_back(std::move(part));
  }
  if (out.empty()) throw IOError(path + ": no 'block create polyhedron' commands");
  return out;
}

} // namespace grainshape
