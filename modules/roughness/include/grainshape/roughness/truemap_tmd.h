#pragma once
/// \file truemap_tmd.h
/// TrueMap / GelSight `.tmd` ("Binary TrueMap Data File v2.0"): 32-byte magic, 24-byte comment, uint32 columns
/// and rows, float32 lengths and offsets, then float32 heights row by row, little-endian; lengths and heights in
/// µm as SurfaceTopography's IO/TMD.py reads them (the format's own documentation was not available to check).

#include "grainshape/roughness/height_map.h"

#include <string>

namespace grainshape::roughness {

/// Reads the map into metres. \throw IOError naming the file: bad magic, sizes, truncated data.
[[nodiscard]] HeightMap read_truemap_tmd(const std::string& path);

} // namespace grainshape::roughness
