#pragma once
/// \file mercurydpm.h
/// MercuryDPM multi-particle (clump) data in the layout its clump loader (Drivers/MultiParticle,
/// ClumpIO.h) reads from a directory per clump:
///   \<dir\>/\<name\>/clump/clump.txt    one pebble per line, `x,y,z,r`
///   \<dir\>/\<name\>/inertia/mass.txt   the mass
///   \<dir\>/\<name\>/inertia/toi.txt    the 3×3 tensor of inertia, three rows `I11,I12,I13`
///   \<dir\>/\<name\>/inertia/pd.txt     the principal directions v1, v2, v3, one per row
/// Written in the principal frame, so toi is diagonal and pd the identity. MercuryDPM parses these
/// with std::stof (single precision). Not run here: tests check the layout and read it back.

#include "grainshape/clump/clump.h"
#include "grainshape/export/export_options.h"

#include <string>

namespace grainshape {

/// One sub-directory per clump under `directory` (created). \throw InvalidInputError, IOError.
ExportReport write_mercurydpm_clumps(const ClumpSet& clumps, const std::string& directory, const ExportOptions& options);

struct MercuryClump {
  std::string name;
  Clump clump;
  double mass = 0;
  Eigen::Matrix3d toi = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d pd = Eigen::Matrix3d::Zero(); ///< rows are the principal directions
};
/// Read one clump directory (`<dir>/<name>`). \throw IOError.
MercuryClump read_mercurydpm_clump(const std::string& clump_directory);

} // namespace grainshape
