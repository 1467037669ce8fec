#pragma once
/// \file nanofocus_nms.h
/// NanoFocus µsurf `.nms`: a 3468-byte little-endian header with zmin/zmax (µm, doubles at byte 16), grid
/// size (uint32 at byte 1368) and steps (doubles at 1376), then uint16 counts row by row scaled linearly onto
/// [zmin, zmax] (count / 65534). No magic number. Layout after SurfaceTopography's IO/NMS.py, except the unit of
/// the steps: SurfaceTopography takes them as mm, which makes the sample a 160 mm field of 512 points with 3 µm of
/// relief; read as nm (312.5 nm, a 160 µm field, a 100x confocal objective's) they fit the instrument.

#include "grainshape/roughness/height_map.h"

#include <string>

namespace grainshape::roughness {

/// Reads the height image into metres. The format has no missing-point marker that SurfaceTopography or the
/// sample file shows (its one count of 65535 is read as a height, slightly above zmax, as SurfaceTopography does).
/// \throw IOError naming the file: short header, implausible grid or steps, truncated data.
[[nodiscard]] HeightMap read_nanofocus_nms(const std::string& path);

} // namespace grainshape::roughness
