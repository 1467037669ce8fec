#pragma once
/// \file frt.h
/// FRT MicroProf `.frt` ("FRTM_GLIDERV1.00" / "1.01"): a list of tagged blocks (uint16 tag, uint32 (1.00) or
/// uint64 (1.01) size): 0x66 grid size and bits per point, 0x67 scan lengths (m), 0x6C height scale (m per
/// count), 0x0B the height counts (uint16 or int32, 1 = missing point). Layout after Gwyddion's
/// modules/file/microprof.c and SurfaceTopography's IO/FRT.py.

#include "grainshape/roughness/height_map.h"

#include <string>

namespace grainshape::roughness {

/// Reads the topography block into metres. \throw IOError naming the file: bad magic or version, missing
/// blocks, block sizes that do not match the grid, truncated blocks.
[[nodiscard]] HeightMap read_frt(const std::string& path);

} // namespace grainshape::roughness
