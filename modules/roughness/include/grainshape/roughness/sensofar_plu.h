#pragma once
/// \file sensofar_plu.h
/// Sensofar PLu / SensoSCAN `.plu` (and `.apx`): a 500-byte little-endian header (date text 128 bytes, time,
/// comment 256 bytes, calibration: rows, columns, µm per pixel in x and y; measurement configuration: type,
/// algorithm, method, objective, area type, scan settings, layer count), then per layer rows, columns and
/// float32 heights in µm, 1000001 marking missing points. No magic number. Layout after Gwyddion's
/// modules/file/sensofar.c and SurfaceTopography's IO/PLU.py.

#include "grainshape/roughness/height_map.h"

#include <string>

namespace grainshape::roughness {

/// Reads the first topography layer into metres. Only measurement type 3 (topography) is read; profiles and
/// image stacks are refused as unsupported.
/// \throw IOError naming the file: short header, other measurement types, size mismatch, truncated data.
[[nodiscard]] HeightMap read_sensofar_plu(const std::string& path);

} // namespace grainshape::roughness
