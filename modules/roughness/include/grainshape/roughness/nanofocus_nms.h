#pragma once
/// \file nanofocus_nms.h
/// NanoFocus µsurf `.nms`: a 3468-byte little-endian header with zmin/zmax (µm, doubles at byte 16), grid
/// size (uint32 at byte 1368) and steps (mm, doubles at 1376), then uint16 counts row by row scaled linearly
/// onto [zmin, zmax] (count / 65534). No magic number. Layout after SurfaceTopography's IO/NMS.py.

#include "grainshape/roughness/height_map.h"

#include <string>

namespace grainshape::roughness {

/// Reads the height image into metres. The format has no missing-point marker that SurfaceTopography or the
/// sample file shows (its one count of 65535 is read as a height, slightly above zmax, as SurfaceTopography does).
/// \throw IOError naming the file: short header, implausible grid or steps, truncated data.
[[nodiscard]] HeightMap read_nanofocus_nms(const std::string& path);

} // namespace grainshape::roughness
