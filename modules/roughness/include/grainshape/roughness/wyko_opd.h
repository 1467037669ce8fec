#pragma once
/// \file wyko_opd.h
/// Veeco / Bruker Wyko `.opd` (Vision): a 2-byte signature, a directory block listing every block (16-byte name,
/// int16 type, int32 length, uint16 attributes), then the blocks in that order. Arrays (RAW DATA, RAW_DATA, OPD,
/// Raw, SAMPLE_DATA) start with uint16 nx, ny and bytes per element (1, 2 or 4), stored x-major; Wavelength (nm),
/// Mult, Pixel_size (mm) and Aspect scale them: z = value · wavelength / mult. Layout after Gwyddion's
/// modules/file/wyko.c and SurfaceTopography's IO/OPD.py.

#include "grainshape/roughness/height_map.h"

#include <string>
#include <vector>

namespace grainshape::roughness {

/// Names of the height arrays of the file.
[[nodiscard]] std::vector<std::string> wyko_opd_channels(const std::string& path);

/// Reads one height array (name or index, empty = the first) into metres. Missing points: 32766 for 16-bit
/// data; non-finite or |v| ≥ 1e32 for floats.
/// \throw IOError naming the file: bad directory, no height array, unknown element size, truncated blocks.
[[nodiscard]] HeightMap read_wyko_opd(const std::string& path, const std::string& channel = "");

} // namespace grainshape::roughness
