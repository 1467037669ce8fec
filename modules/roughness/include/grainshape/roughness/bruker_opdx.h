#pragma once
/// \file bruker_opdx.h
/// Bruker OPDx (Vision64; Dektak XT stylus profilometers, ContourX interferometers): the magic
/// "VCA DATA\x01\x00\x00\x55", then a tree of named, typed items (containers with a variable-length size,
/// scalars, strings, quantities with units, string lists, double arrays and float32 matrices). Line scans
/// live under /1D_Data/<channel> (NumPoints, Extent, DataScale, Array), maps under /2D_Data/<channel>
/// (Dimension1/2Points, Dimension1/2Extent, DataScale, Matrix); /MetaData holds the channel lists, date,
/// time and instrument. Layout after Gwyddion's modules/file/dektakvca.c and SurfaceTopography's IO/OPDx.py.

#include "grainshape/roughness/height_map.h"

#include <string>
#include <variant>
#include <vector>

namespace grainshape::roughness {

using OpdxContent = std::variant<HeightMap, Profile>;

/// Names of the file's height channels (the primary 2-D channel first).
[[nodiscard]] std::vector<std::string> bruker_opdx_channels(const std::string& path);

/// Reads one height channel (name or index, empty = the first) into metres: z = value · DataScale, steps =
/// Extent / (points − 1) (the extent spans first to last point). A map or a line scan, as the file holds.
/// \throw IOError naming the file: bad magic, unknown item types, items running past their container or the
///        file, missing sizes or scales, matrix sizes that do not match.
[[nodiscard]] OpdxContent read_bruker_opdx(const std::string& path, const std::string& channel = "");

} // namespace grainshape::roughness
