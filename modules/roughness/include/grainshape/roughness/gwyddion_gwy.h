#pragma once
/// \file gwyddion_gwy.h
/// Gwyddion's native `.gwy` files (the "GWYP" serialisation of Gwyddion 2; format described in the Gwyddion
/// user guide, "GWY File Format"): the magic "GWYP", then a serialised GwyContainer — an object is its type name
/// (NUL-terminated), a uint32 byte count and its components; a component is a NUL-terminated name, a type
/// character (b c i q d s o, or C I Q D S O for arrays with a uint32 count) and the value, little-endian. Each
/// image channel is a GwyDataField at "/N/data" (xres, yres, xreal, yreal, xoff, yoff, si_unit_xy, si_unit_z
/// (GwySIUnit, unitstr), data: xres·yres doubles row by row), titled by "/N/data/title".

#include "grainshape/roughness/height_map.h"

#include <string>
#include <vector>

namespace grainshape::roughness {

/// Titles of the file's image channels, ordered by their number N.
[[nodiscard]] std::vector<std::string> gwyddion_gwy_channels(const std::string& path);

/// Reads one image channel (title or index, empty = the first) in metres when its units are lengths (z in
/// metadata.value_unit otherwise). Gwyddion masks ("/N/mask") mark selections, not missing data: not read.
/// \throw IOError naming the file: bad magic (Gwyddion 1's "GWYO" is refused), components running past their
///        object, unknown component types, a data field whose data count is not xres·yres.
[[nodiscard]] HeightMap read_gwyddion_gwy(const std::string& path, const std::string& channel = "");

} // namespace grainshape::roughness
