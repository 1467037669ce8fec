#pragma once
/// \file al3d.h
/// Alicona AL3D (InfiniteFocus, MeasureSuite): the magic "AliconaImaging\\0\\r\\n", then tags of a 20-byte key,
/// a 30-byte value and CR LF (Version, TagCount, then TagCount more: Cols, Rows, PixelSizeXMeter,
/// PixelSizeYMeter, DepthImageOffset, InvalidPixelValue, ...), and the depth image as little-endian float32
/// in metres, rows padded to a multiple of 8 values when the texture offset says so. Layout after Gwyddion's
/// modules/file/alicona.c and SurfaceTopography's IO/AL3D.py.

#include "grainshape/roughness/height_map.h"

#include <string>

namespace grainshape::roughness {

/// Reads the depth image (metres); points equal to InvalidPixelValue, or not finite, are missing.
/// \throw IOError naming the file: bad magic, missing tags, truncated data, implausible sizes.
[[nodiscard]] HeightMap read_al3d(const std::string& path);

} // namespace grainshape::roughness
