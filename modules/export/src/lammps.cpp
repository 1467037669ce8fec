#include "grainshape/export/lammps.h"

#include "grainshape/core/exceptions.h"
#include "internal/paths.h"
#include "internal/prepare.h"

#include <Eigen/Dense>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace grainshape {

using internal::fmt;

namespace {

// Per-sphere masses for LAMMPS: LAMMPS applies gravity (and any body force) to each atom, so the atoms'
// mass centroid must be the body's centre of mass, or gravity exerts a spurious couple M g × (c_atoms − c)
// (LAMMPS itself warns "Gravity may not be correctly applied to rigid bodies if they consist of overlapped
// particles"). Start from the union mass shared by sphere volume (w), then make the smallest relative
// change Σ (m_i − w_i)² / w_i with Σ m_i = M and Σ m_i x_i = M·centroid = 0 (principal frame): the
// Lagrange solution m = w + W Aᵀ λ, (A W Aᵀ) λ = b − A w, A = [1; x; y; z]. Collinear or coplanar
// centres make A W Aᵀ singular; the least-squares solve then leaves the already-zero moments alone.
// Returns false (and w) when a mass would be negative.
bool balanced_masses(const Clump& c, double mass, Eigen::VectorXd& m) {
  const Eigen::Index n = c.size();
  Eigen::VectorXd w(n);
  double vsum = 0;
  for (Eigen::Index s = 0; s < n; ++s) vsum += std::pow(c.radii(s), 3);
  for (Eigen::Index s = 0; s < n; ++s) w(s) = mass * std::pow(c.radii(s), 3) / vsum;
  Eigen::MatrixXd A(4, n);
  A.row(0).setOnes();
  A.bottomRows(3) = c.centres.transpose();
  Eigen::Vector4d b(mass, 0, 0, 0);
  const Eigen::MatrixXd AW = A * w.asDiagonal();
  const Eigen::Matrix4d N = AW * A.transpose();
  const Eigen::Vector4d lambda = N.completeOrthogonalDecomposition().solve(b - A * w);
  m = w + AW.transpose() * lambda;
  if ((m.array() <= 0).any()) {
    m = w;
    return false;
  }
  return true;
}

} // namespace

ExportReport write_lammps_molecules(const ClumpSet& clumps, const std::string& path, const ExportOptions& options,
                                    const LammpsOptions& lammps) {
  validate_export_options(options);
  if (clumps.empty()) throw InvalidInputError(path + ": no clumps to write");
  if (lammps.atom_type < 1) throw InvalidInputError("LAMMPS: atom type must be >= 1");
  ExportReport report;
  for (std::size_t i = 0; i < clumps.size(); ++i) {
    const auto p = internal::prepare_clump(clumps[i], options, internal::item_name(options, i, clumps.size()), true);
    const Clump& c = p.clump;
    Eigen::VectorXd masses;
    if (!balanced_masses(c, p.info.mass, masses))
      report.warnings.push_back(p.info.name +
                                ": no positive sphere masses put the atoms' mass centre at the union's "
                                "centroid; masses shared by sphere volume (LAMMPS' gravity then exerts a couple)");
    const Eigen::Vector3d& I = p.info.principal_moments;
    std::ostringstream o;
    o << "# grainshape export: clump '" << p.info.name << "' for fix rigid/small (length " << unit_symbol(options.output_unit)
      << ", density " << fmt(options.density) << "; exact union mass and inertia in the principal frame)\n\n"
      << c.size() << " atoms\n"
      << fmt(p.info.mass) << " mass\n"
      << "0 0 0 com\n"
      << fmt(I(0)) << ' ' << fmt(I(1)) << ' ' << fmt(I(2)) << " 0 0 0 inertia\n\nCoords\n\n";
    for (Eigen::Index s = 0; s < c.size(); ++s)
      o << s + 1 << ' ' << fmt(c.centres(s, 0)) << ' ' << fmt(c.centres(s, 1)) << ' ' << fmt(c.centres(s, 2)) << '\n';
    o << "\nTypes\n\n";
    for (Eigen::Index s = 0; s < c.size(); ++s) o << s + 1 << ' ' << lammps.atom_type << '\n';
    o << "\nDiameters\n\n";
    for (Eigen::Index s = 0; s < c.size(); ++s) o << s + 1 << ' ' << fmt(2 * c.radii(s)) << '\n';
    o << "\nMasses\n\n";
    for (Eigen::Index s = 0; s < c.size(); ++s) o << s + 1 << ' ' << fmt(masses(s)) << '\n';
    const std::string file = internal::numbered_path(path, i, clumps.size());
    internal::write_text(file, o.str());
    report.files.push_back(file);
    report.particles.push_back(p.info);
  }
  return report;
}

std::string lammps_commands(const ExportReport& report, const ExportOptions& options) {
  std::ostringstream o;
  o << "# grainshape: clump templates (molecule files) for LAMMPS\n";
  if (options.output_unit == LengthUnit::Metre)
    o << "units si\n";
  else
    o << "# length unit mm: choose a LAMMPS unit style consistent with it and with the density\n";
  o << "atom_style hybrid sphere molecular\natom_modify map array\n";
  for (std::size_t i = 0; i < report.files.size(); ++i)
    o << "molecule " << report.particles[i].name << ' ' << std::filesystem::path(report.files[i]).filename().string() << '\n';
  o << "# or all templates as one set (fix deposit/pour ... mol grainshape_set molfrac ... picks among them):\n# "
       "molecule grainshape_set";
  for (const auto& f : report.files) o << ' ' << std::filesystem::path(f).filename().string();
  o << "\n# after create_box: one rigid/small fix for the templates, then insert with fix deposit/pour ... mol <name> "
       "rigid grainshape_rigid.\n"
       "# 'reinit no' keeps the files' exact mass and inertia: by default rigid/small recomputes them from the atoms\n"
       "# (point masses) at the start of every later run command.\n";
  o << "# fix grainshape_rigid all rigid/small molecule mol "
    << (report.particles.empty() ? "grain" : report.particles[0].name) << " reinit no\n";
  return o.str();
}

LammpsMolecule read_lammps_molecule(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  LammpsMolecule m;
  long atoms = -1;
  std::size_t i = 1; // the first line is a title
  auto at = [&](std::size_t k) { return path + ": line " + std::to_string(k + 1) + ": "; };
  // Header
  for (; i < lines.size(); ++i) {
    const auto t = internal::tokens(lines[i]);
    if (t.empty() || t[0][0] == '#') continue;
    const std::string& key = t.back();
    if (key == "atoms") atoms = std::stol(t[0]);
    else if (key == "mass") m.mass = internal::parse_double(t[0], path, i + 1);
    else if (key == "com" && t.size() == 4)
      for (int k = 0; k < 3; ++k) m.com(k) = internal::parse_double(t[k], path, i + 1);
    else if (key == "inertia" && t.size() == 7)
      for (int k = 0; k < 6; ++k) m.inertia(k) = internal::parse_double(t[k], path, i + 1);
    else break; // a section keyword
  }
  if (atoms <= 0) throw IOError(path + ": no 'N atoms' header line");
  m.clump.centres.resize(atoms, 3);
  m.clump.radii.resize(atoms);
  m.sphere_masses.resize(atoms);
  bool have_coords = false, have_diameters = false;
  while (i < lines.size()) {
    const auto t = internal::tokens(lines[i]);
    if (t.empty()) {
      ++i;
      continue;
    }
    const std::string section = t[0];
    ++i;
    long read = 0;
    while (i < lines.size() && read < atoms) {
      const auto v = internal::tokens(lines[i]);
      if (v.empty()) {
        ++i;
        continue;
      }
      const long id = std::stol(v[0]);
      if (id < 1 || id > atoms) throw IOError(at(i) + "atom id out of range");
      if (section == "Coords") {
        if (v.size() != 4) throw IOError(at(i) + "expected 'id x y z'");
        for (int k = 0; k < 3; ++k) m.clump.centres(id - 1, k) = internal::parse_double(v[k + 1], path, i + 1);
      } else if (section == "Diameters") {
        m.clump.radii(id - 1) = internal::parse_double(v.at(1), path, i + 1) / 2;
      } else if (section == "Masses") {
        m.sphere_masses(id - 1) = internal::parse_double(v.at(1), path, i + 1);
      }
      ++read;
      ++i;
    }
    if (read != atoms) throw IOError(path + ": section " + section + " has " + std::to_string(read) + " of " +
                                     std::to_string(atoms) + " lines");
    have_coords |= section == "Coords";
    have_diameters |= section == "Diameters";
  }
  if (!have_coords || !have_diameters) throw IOError(path + ": Coords or Diameters section missing");
  return m;
}

} // namespace grainshape
