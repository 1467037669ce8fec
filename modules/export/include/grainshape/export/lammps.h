#pragma once
/// \file lammps.h
/// LAMMPS molecule files (the `molecule` command) for rigid clumps: `Coords`, `Types`, `Diameters`,
/// `Masses` sections and the `mass`, `com`, `inertia` header lines, which `fix rigid/small ... mol` uses
/// for bodies inserted by `fix deposit` / `fix pour` (checked with LAMMPS 29 Sep 2021). Header lines
/// read value(s) first, keyword last ("3 atoms", "M mass"). The inertia line is written with zero
/// products (principal frame): that LAMMPS version reads it with Ixy and Iyz swapped.
/// Needs an atom style with molecule IDs, diameters and per-atom masses (`atom_style hybrid sphere
/// molecular`); see lammps_commands().

#include "grainshape/clump/clump.h"
#include "grainshape/export/export_options.h"

#include <string>

namespace grainshape {

struct LammpsOptions {
  int atom_type = 1; ///< the `Types` value of every sphere
};

/// One molecule file per clump: `path` itself for one clump, `<stem>_<k>.<ext>` (k from 1) for several.
/// Per-sphere masses add up to the exact union mass and their mass centre is the union's centroid (the
/// origin): LAMMPS applies gravity per atom, so any other centre would add a couple. They are the volume
/// shares changed as little as possible (relative least squares) to move the centre; if that needs a
/// negative mass the volume shares are kept and a warning is reported. fix rigid/small takes the body's
/// mass, centre and inertia from the header (with `reinit no`, also in later runs: lammps_commands).
/// \throw InvalidInputError (options, clump), IOError.
ExportReport write_lammps_molecules(const ClumpSet& clumps, const std::string& path, const ExportOptions& options,
                                    const LammpsOptions& lammps = {});

/// Input-script lines that define the templates and a matching rigid/small fix (units si when the
/// output unit is metre, otherwise a comment that the user must choose a consistent unit style).
std::string lammps_commands(const ExportReport& report, const ExportOptions& options);

/// A molecule file read back.
struct LammpsMolecule {
  Clump clump;                  ///< centres and radii (diameter / 2)
  Eigen::VectorXd sphere_masses;
  double mass = 0;              ///< header `mass` (0 when absent)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// header `inertia` as written: Ixx Iyy Izz Ixy Ixz Iyz (documented order)
  Eigen::Matrix<double, 6, 1> inertia = Eigen::Matrix<double, 6, 1>::Zero();
};
/// \throw IOError naming the file and line.
LammpsMolecule read_lammps_molecule(const std::string& path);

} // namespace grainshape
