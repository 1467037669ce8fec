#pragma once
/// \file export_options.h
/// What every exporter of the export module shares: units and density (explicit, never assumed), the
/// frame convention, and the report of what was written.
///
/// Convention: each particle or clump is written at its centroid and in its principal frame
/// (products of inertia zero, moments ascending along x, y, z), unless ExportOptions::original_pose.
/// The report gives, per particle, the rigid motion back to where it was:
///   x_original = pose.rotation · x_written + pose.translation      (output length units).
/// Writing principal frames also sidesteps two engine bugs (docs/export.md): LAMMPS reads the molecule
/// file's `inertia` line with Ixy and Iyz swapped, and LIGGGHTS 3.8.0 computes a wrong Iyz for
/// multisphere templates. Volumes, masses and inertia are the exact ones of the solid (mesh by the
/// divergence theorem, clump by the exact union of its spheres), never the sum of the spheres.

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace grainshape {

enum class LengthUnit {
  Metre,
  Millimetre,
};

/// Metres per unit (1 or 1e-3).
double metres_per(LengthUnit unit);
/// "m" or "mm".
std::string unit_symbol(LengthUnit unit);
/// "m" / "metre" / "meter" and "mm" / "millimetre" / "millimeter"; std::nullopt otherwise.
std::optional<LengthUnit> parse_length_unit(const std::string& text);

struct ExportOptions {
  /// Length unit of the input (mesh vertices, sphere centres and radii). Required: there is no default.
  std::optional<LengthUnit> input_unit;
  /// Length unit of the written file. Metre by default: every engine deck written here uses SI units.
  LengthUnit output_unit = LengthUnit::Metre;
  /// Mass per unit volume in the units of the written file (kg/m³ for metre output; for millimetre
  /// output the mass unit is the user's, e.g. t/mm³ for Abaqus' mm–t–s system). Required: NaN = unset.
  double density = std::numeric_limits<double>::quiet_NaN();
  /// Write particles back in their original pose instead of at the origin in their principal frame.
  /// Formats that hold templates only (LAMMPS molecule, LIGGGHTS template, PFC template, EDEM,
  /// MercuryDPM) ignore it.
  bool original_pose = false;
  /// Base name of templates, bodies and element sets ("grain" → grain_1, grain_2, ...). Letters, digits
  /// and '_' only (the engines' identifier rules).
  std::string name = "grain";
};

/// \throw InvalidInputError when input_unit is unset, density is not finite and > 0, or name is empty
/// or holds other characters than letters, digits and '_'.
void validate_export_options(const ExportOptions& options);

/// Output length units per input length unit (e.g. 1e-3 for mm in, m out).
/// \throw InvalidInputError as validate_export_options.
double length_scale(const ExportOptions& options);

/// The rigid motion from the written frame back to the original one (output length units):
/// x_original = rotation · x_written + translation. Identity for ExportOptions::original_pose.
struct ExportPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

/// One particle or clump as written (output units, the options' density).
struct ExportedParticle {
  std::string name;              ///< template/body name in the file
  ExportPose pose;               ///< back to the original pose
  double volume = 0;             ///< length³: exact union (clumps) or enclosed volume (meshes)
  double mass = 0;               ///< density × volume
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(); ///< as written (zero unless original_pose)
  /// Principal moments of inertia, ascending, mass·length²; the written frame's axes unless original_pose.
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();
  Eigen::Index elements = 0;     ///< spheres, vertices or tetrahedra written
};

struct ExportReport {
  std::vector<ExportedParticle> particles;
  std::vector<std::string> files;    ///< every file written, in order
  std::vector<std::string> warnings; ///< e.g. a non-convex particle replaced by its hull
};

} // namespace grainshape
