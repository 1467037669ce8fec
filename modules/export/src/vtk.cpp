#include "grainshape/export/vtk.h"

#include "grainshape/core/exceptions.h"
#include "internal/prepare.h"

#include <sstream>

namespace grainshape {

using internal::fmt;

namespace {
void header(std::ostringstream& o, const std::string& title, const char* dataset) {
  o << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET " << dataset << "\n";
}
} // namespace

ExportReport write_vtk_polydata(const ParticleSet& particles, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (particles.empty()) throw InvalidInputError(path + ": no particles to write");
  ExportReport report;
  std::vector<Mesh> meshes;
  Eigen::Index nv = 0, nf = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    internal::PreparedMesh p =
        internal::prepare_mesh(particles[i].mesh, options, internal::item_name(options, i, particles.size()), false);
    nv += p.mesh.num_vertices();
    nf += p.mesh.num_faces();
    meshes.push_back(std::move(p.mesh));
    report.particles.push_back(p.info);
  }
  std::ostringstream o;
  header(o, "grainshape export: " + std::to_string(particles.size()) + " particle(s), length unit " +
                unit_symbol(options.output_unit),
         "POLYDATA");
  o << "POINTS " << nv << " double\n";
  for (const Mesh& m : meshes)
    for (Eigen::Index v = 0; v < m.num_vertices(); ++v)
      o << fmt(m.V(v, 0)) << ' ' << fmt(m.V(v, 1)) << ' ' << fmt(m.V(v, 2)) << '\n';
  o << "POLYGONS " << nf << ' ' << 4 * nf << '\n';
  Eigen::Index base = 0;
  for (const Mesh& m : meshes) {
    for (Eigen::Index f = 0; f < m.num_faces(); ++f)
      o << "3 " << base + m.F(f, 0) << ' ' << base + m.F(f, 1) << ' ' << base + m.F(f, 2) << '\n';
    base += m.num_vertices();
  }
  o << "CELL_DATA " << nf << "\nSCALARS particle_id int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < meshes.size(); ++i)
    for (Eigen::Index f = 0; f < meshes[i].num_faces(); ++f) o << i << '\n';
  internal::write_text(path, o.str());
  report.files.push_back(path);
  return report;
}

ExportReport write_vtk_clumps(const ClumpSet& clumps, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (clumps.empty()) throw InvalidInputError(path + ": no clumps to write");
  ExportReport report;
  std::vector<Clump> written;
  Eigen::Index n = 0;
  for (std::size_t i = 0; i < clumps.size(); ++i) {
    internal::PreparedClump p = internal::prepare_clump(clumps[i], options, internal::item_name(options, i, clumps.size()), false);
    n += p.clump.size();
    written.push_back(p.clump);
    report.particles.push_back(p.info);
  }
  std::ostringstream o;
  header(o, "grainshape export: " + std::to_string(clumps.size()) + " clump(s), length unit " +
                unit_symbol(options.output_unit),
         "POLYDATA");
  o << "POINTS " << n << " double\n";
  for (const Clump& c : written)
    for (Eigen::Index s = 0; s < c.size(); ++s)
      o << fmt(c.centres(s, 0)) << ' ' << fmt(c.centres(s, 1)) << ' ' << fmt(c.centres(s, 2)) << '\n';
  o << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (Eigen::Index s = 0; s < n; ++s) o << "1 " << s << '\n';
  o << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (const Clump& c : written)
    for (Eigen::Index s = 0; s < c.size(); ++s) o << fmt(c.radii(s)) << '\n';
  o << "SCALARS clump_id int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < written.size(); ++i)
    for (Eigen::Index s = 0; s < written[i].size(); ++s) o << i << '\n';
  internal::write_text(path, o.str());
  report.files.push_back(path);
  return report;
}

ExportReport write_vtk_tetrahedra(const TetrahedralMesh& mesh, const std::string& path, const ExportOptions& options) {
  const double s = length_scale(options);
  if (mesh.T.rows() == 0) throw InvalidInputError(path + ": no tetrahedra to write");
  std::ostringstream o;
  header(o, "grainshape export: tetrahedral mesh, length unit " + unit_symbol(options.output_unit),
         "UNSTRUCTURED_GRID");
  o << "POINTS " << mesh.V.rows() << " double\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    o << fmt(s * mesh.V(v, 0)) << ' ' << fmt(s * mesh.V(v, 1)) << ' ' << fmt(s * mesh.V(v, 2)) << '\n';
  o << "CELLS " << mesh.T.rows() << ' ' << 5 * mesh.T.rows() << '\n';
  for (Eigen::Index t = 0; t < mesh.T.rows(); ++t)
    o << "4 " << mesh.T(t, 0) << ' ' << mesh.T(t, 1) << ' ' << mesh.T(t, 2) << ' ' << mesh.T(t, 3) << '\n';
  o << "CELL_TYPES " << mesh.T.rows() << '\n';
  for (Eigen::Index t = 0; t < mesh.T.rows(); ++t) o << "10\n";
  internal::write_text(path, o.str());
  ExportReport report;
  ExportedParticle info;
  info.name = options.name;
  info.volume = tetrahedra_volume(mesh) * s * s * s;
  info.mass = info.volume * options.density;
  info.elements = mesh.T.rows();
  report.particles.push_back(info);
  report.files.push_back(path);
  return report;
}

Mesh read_vtk_polydata(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  Mesh m;
  std::size_t i = 0;
  auto fail = [&](const std::string& what) -> IOError {
    return IOError(path + ": line " + std::to_string(i + 1) + ": " + what);
  };
  if (lines.size() < 4 || lines[0].rfind("# vtk DataFile", 0) != 0) throw IOError(path + ": not a VTK legacy file");
  if (lines[2] != "ASCII") throw IOError(path + ": only ASCII VTK files are read");
  for (i = 3; i < lines.size(); ++i) {
    const auto t = internal::tokens(lines[i]);
    if (t.empty()) continue;
    if (t[0] == "DATASET" && (t.size() < 2 || t[1] != "POLYDATA")) throw fail("not POLYDATA");
    if (t[0] == "POINTS") {
      if (t.size() < 2) throw fail("POINTS without a count");
      const long n = std::stol(t[1]);
      std::vector<double> xs;
      while (static_cast<long>(xs.size()) < 3 * n && ++i < lines.size())
        for (const auto& tok : internal::tokens(lines[i])) xs.push_back(internal::parse_double(tok, path, i + 1));
      if (static_cast<long>(xs.size()) != 3 * n) throw fail("too few point coordinates");
      m.V.resize(n, 3);
      for (long v = 0; v < n; ++v) m.V.row(v) << xs[3 * v], xs[3 * v + 1], xs[3 * v + 2];
    } else if (t[0] == "POLYGONS") {
      if (t.size() < 2) throw fail("POLYGONS without a count");
      const long n = std::stol(t[1]);
      m.F.resize(n, 3);
      for (long f = 0; f < n; ++f) {
        if (++i >= lines.size()) throw fail("too few polygons");
        const auto p = internal::tokens(lines[i]);
        if (p.size() != 4 || p[0] != "3") throw fail("only triangles are read");
        for (int k = 0; k < 3; ++k) {
          const long idx = std::stol(p[k + 1]);
          if (idx < 0 || idx >= m.V.rows()) throw fail("vertex index out of range");
          m.F(f, k) = static_cast<int>(idx);
        }
      }
    }
  }
  if (m.V.rows() == 0 || m.F.rows() == 0) throw IOError(path + ": no POINTS or POLYGONS");
  return m;
}

} // namespace grainshape
