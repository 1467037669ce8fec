#include "grainshape/export/abaqus.h"

#include "grainshape/core/exceptions.h"
#include "internal/prepare.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <array>
#include <map>
#include <sstream>

namespace grainshape {

using internal::fmt;

namespace {
// CalculiX reads at most 20 characters per field: 14 significant digits fit ("-1.1102230246252e-16").
std::string field(double v) {
  if (v == 0) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.14g", v);
  return buf;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
} // namespace

ExportReport write_abaqus_inp(const TetrahedralMesh& mesh, const std::string& path, const ExportOptions& options,
                              const AbaqusOptions& abaqus) {
  const double s = length_scale(options);
  if (mesh.T.rows() == 0 || mesh.V.rows() < 4) throw InvalidInputError(path + ": empty tetrahedral mesh");
  if (std::isfinite(abaqus.young_modulus) != std::isfinite(abaqus.poisson_ratio))
    throw InvalidInputError("Abaqus: give both Young's modulus and Poisson's ratio, or neither");
  for (Eigen::Index t = 0; t < mesh.T.rows(); ++t) {
    for (int k = 0; k < 4; ++k)
      if (mesh.T(t, k) < 0 || mesh.T(t, k) >= mesh.V.rows())
        throw InvalidInputError(path + ": element " + std::to_string(t) + " has a node index out of range");
    const Eigen::Vector3d a = mesh.V.row(mesh.T(t, 0)), b = mesh.V.row(mesh.T(t, 1)), c = mesh.V.row(mesh.T(t, 2)),
                          d = mesh.V.row(mesh.T(t, 3));
    if (!((b - a).dot((c - a).cross(d - a)) > 0))
      throw InvalidInputError(path + ": element " + std::to_string(t) + " is not positively oriented");
  }
  const std::string name = upper(options.name);
  const bool quadratic = abaqus.element == AbaqusElement::C3D10;
  QuadraticTetrahedralMesh q;
  if (quadratic) q = to_quadratic(mesh);
  const Vertices& V = quadratic ? q.V : mesh.V;
  std::ostringstream o;
  o << "*HEADING\ngrainshape export: " << name << ", " << mesh.T.rows() << (quadratic ? " C3D10" : " C3D4")
    << " elements; length " << unit_symbol(options.output_unit) << ", density " << fmt(options.density) << "\n";
  o << "*NODE, NSET=" << name << "_NODES\n";
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    o << v + 1 << ", " << field(s * V(v, 0)) << ", " << field(s * V(v, 1)) << ", " << field(s * V(v, 2)) << '\n';
  o << "*ELEMENT, TYPE=" << (quadratic ? "C3D10" : "C3D4") << ", ELSET=" << name << '\n';
  for (Eigen::Index t = 0; t < mesh.T.rows(); ++t) {
    o << t + 1;
    const int n = quadratic ? 10 : 4;
    for (int k = 0; k < n; ++k) o << ", " << (quadratic ? q.T(t, k) : mesh.T(t, k)) + 1;
    o << '\n';
  }
  o << "*SOLID SECTION, ELSET=" << name << ", MATERIAL=" << name << "_MATERIAL\n\n";
  o << "*MATERIAL, NAME=" << name << "_MATERIAL\n*DENSITY\n" << field(options.density) << '\n';
  if (std::isfinite(abaqus.young_modulus))
    o << "*ELASTIC\n" << field(abaqus.young_modulus) << ", " << field(abaqus.poisson_ratio) << '\n';
  internal::write_text(path, o.str());
  ExportReport report;
  ExportedParticle info;
  info.name = name;
  const MassProperties mp = tetrahedra_mass_properties(mesh, options.density);
  info.volume = mp.volume * s * s * s;
  info.mass = info.volume * options.density;
  info.centroid = mp.centroid * s;
  info.principal_moments = mp.principal_moments * s * s * s * s * s; // density·length⁵
  info.elements = mesh.T.rows();
  report.particles.push_back(info);
  report.files.push_back(path);
  return report;
}

TetrahedralMesh read_abaqus_inp(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  std::map<long, int> node_index;
  std::vector<Eigen::RowVector3d> nodes;
  std::vector<std::array<long, 4>> elements;
  enum { None, Nodes, Elements } mode = None;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("**", 0) == 0) continue;
    if (!l.empty() && l[0] == '*') {
      const std::string u = upper(l);
      mode = u.rfind("*NODE", 0) == 0 && u.rfind("*NODE ", 0) != 0 && u.find("PRINT") == std::string::npos ? Nodes
           : u.rfind("*ELEMENT", 0) == 0 && (u.find("C3D4") != std::string::npos || u.find("C3D10") != std::string::npos)
               ? Elements
               : None;
      continue;
    }
    const auto t = internal::tokens(l, true);
    if (t.empty() || mode == None) continue;
    if (mode == Nodes) {
      if (t.size() != 4) throw IOError(path + ": line " + std::to_string(i + 1) + ": expected 'n, x, y, z'");
      node_index[std::stol(t[0])] = static_cast<int>(nodes.size());
      nodes.emplace_back(internal::parse_double(t[1], path, i + 1), internal::parse_double(t[2], path, i + 1),
                         internal::parse_double(t[3], path, i + 1));
    } else {
      if (t.size() != 5 && t.size() != 11) throw IOError(path + ": line " + std::to_string(i + 1) + ": expected a C3D4 or C3D10 element");
      elements.push_back({std::stol(t[1]), std::stol(t[2]), std::stol(t[3]), std::stol(t[4])});
    }
  }
  if (elements.empty()) throw IOError(path + ": no C3D4/C3D10 elements");
  TetrahedralMesh m;
  m.V.resize(static_cast<Eigen::Index>(nodes.size()), 3);
  for (std::size_t v = 0; v < nodes.size(); ++v) m.V.row(static_cast<Eigen::Index>(v)) = nodes[v];
  m.T.resize(static_cast<Eigen::Index>(elements.size()), 4);
  for (std::size_t e = 0; e < elements.size(); ++e)
    for (int k = 0; k < 4; ++k) {
      const auto it = node_index.find(elements[e][k]);
      if (it == node_index.end()) throw IOError(path + ": element " + std::to_string(e + 1) + " uses an undefined node");
      m.T(static_cast<Eigen::Index>(e), k) = it->second;
    }
  return m;
}

} // namespace grainshape
