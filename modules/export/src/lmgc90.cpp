#include "grainshape/export/lmgc90.h"

#include "grainshape/core/exceptions.h"
#include "internal/prepare.h"

#include <sstream>

namespace grainshape {

using internal::fmt;

ExportReport write_lmgc90_script(const ParticleSet& particles, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (particles.empty()) throw InvalidInputError(path + ": no particles to write");
  ExportReport report;
  std::ostringstream o;
  o << "# grainshape export: " << particles.size() << " rigidPolyhedron bodies for pylmgc90.pre; length "
    << unit_symbol(options.output_unit) << ", density " << fmt(options.density) << "\n"
    << "# Vertices in each particle's principal frame (unless exported in the original pose); faces are 1-based.\n"
       "import numpy as np\nfrom pylmgc90 import pre\n\n"
       "bodies = pre.avatars()\nmats = pre.materials()\nmods = pre.models()\n"
    << "grain_material = pre.material(name='GRAIN', materialType='RIGID', density=" << fmt(options.density) << ")\n"
       "mats.addMaterial(grain_material)\n"
       "rigid_model = pre.model(name='rigid', physics='MECAx', element='Rxx3D', dimension=3)\n"
       "mods.addModel(rigid_model)\n\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto p = internal::prepare_convex(particles[i].mesh, options, internal::item_name(options, i, particles.size()),
                                          false, report.warnings);
    o << "# " << p.info.name << ": volume " << fmt(p.info.volume) << ", mass " << fmt(p.info.mass)
      << ", principal inertia " << fmt(p.info.principal_moments(0)) << ' ' << fmt(p.info.principal_moments(1)) << ' '
      << fmt(p.info.principal_moments(2)) << "\nvertices = np.array([\n";
    for (Eigen::Index v = 0; v < p.mesh.num_vertices(); ++v)
      o << "    [" << fmt(p.mesh.V(v, 0)) << ", " << fmt(p.mesh.V(v, 1)) << ", " << fmt(p.mesh.V(v, 2)) << "],\n";
    o << "])\nfaces = np.array([\n";
    for (Eigen::Index f = 0; f < p.mesh.num_faces(); ++f)
      o << "    [" << p.mesh.F(f, 0) + 1 << ", " << p.mesh.F(f, 1) + 1 << ", " << p.mesh.F(f, 2) + 1 << "],\n";
    o << "])\nbodies += pre.rigidPolyhedron(model=rigid_model, material=grain_material, center=np.zeros(3),\n"
         "                              color='BLUEx', generation_type='full', vertices=vertices, faces=faces)\n\n";
    report.particles.push_back(p.info);
  }
  o << "if __name__ == '__main__':\n"
       "    import os\n"
       "    os.makedirs('DATBOX', exist_ok=True)\n"
       "    pre.writeDatbox(3, mats, mods, bodies, pre.tact_behavs(), pre.see_tables(), datbox_path='DATBOX')\n";
  internal::write_text(path, o.str());
  report.files.push_back(path);
  return report;
}

ParticleSet read_lmgc90_script(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  ParticleSet out;
  auto rows = [&](std::size_t& i) {
    std::vector<std::vector<double>> r;
    for (++i; i < lines.size() && lines[i] != "])"; ++i) {
      std::string s = lines[i];
      for (char& c : s)
        if (c == '[' || c == ']') c = ' ';
      std::vector<double> row;
      for (const auto& t : internal::tokens(s, true)) row.push_back(internal::parse_double(t, path, i + 1));
      if (row.size() != 3) throw IOError(path + ": line " + std::to_string(i + 1) + ": expected three values");
      r.push_back(row);
    }
    return r;
  };
  std::vector<std::vector<double>> V;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i] == "vertices = np.array([") {
      V = rows(i);
    } else if (lines[i] == "faces = np.array([") {
      const auto F = rows(i);
      Particle p;
      p.source = path;
      p.name = "body " + std::to_string(out.size() + 1);
      p.mesh.V.resize(static_cast<Eigen::Index>(V.size()), 3);
      for (std::size_t v = 0; v < V.size(); ++v) p.mesh.V.row(static_cast<Eigen::Index>(v)) << V[v][0], V[v][1], V[v][2];
      p.mesh.F.resize(static_cast<Eigen::Index>(F.size()), 3);
      for (std::size_t f = 0; f < F.size(); ++f)
        for (int k = 0; k < 3; ++k) {
          const int id = static_cast<int>(F[f][k]) - 1;
          if (id < 0 || id >= static_cast<int>(V.size())) throw IOError(path + ": face vertex out of range (faces are 1-based)");
          p.mesh.F(static_cast<Eigen::Index>(f), k) = id;
        }
      out.push_back(std::move(p));
    }
  }
  if (out.empty()) throw IOError(path + ": no rigidPolyhedron vertices/faces");
  return out;
}

} // namespace grainshape
