#pragma once
/// \file digital_surf_sur.h
/// Digital Surf `.sur` (MountainsMap, and many profilometers exporting through it): a 512-byte little-endian
/// header ("DIGITAL SURF", object and operator names, point size 16 or 32 bits, zmin/zmax, grid size, steps, z
/// scale, axis units, inversion, date, comment and private zone sizes), then integer heights row by row.
/// Layout after Gwyddion's modules/file/surffile.c and SurfaceTopography's IO/SUR.py.

#include "grainshape/roughness/height_map.h"

#include <string>

namespace grainshape::roughness {

/// Reads the first object into metres: z = count · scale in the data unit, steps in the x/y units. With the
/// header's special-points flag, counts below zmin are non-measured points. Inversion 1 negates z, 2 also
/// mirrors x, 3 mirrors y. Compressed ("DSCOMPRESSED") files are refused as unsupported.
/// \throw IOError naming the file: bad magic, point size, grid size, units, truncated data.
[[nodiscard]] HeightMap read_digital_surf_sur(const std::string& path);

} // namespace grainshape::roughness
