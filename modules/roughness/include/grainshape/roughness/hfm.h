#pragma once
/// \file hfm.h
/// `.hfm` line scans (semicolon-separated text "X;Y;valid" with a unit line "[mm];[mm];[1/0]", as written by
/// HommelMap / Jenoptik profilometer exports): positions, heights and a validity flag per point. Read after
/// SurfaceTopography's handling of hfm-1.hfm (IO/XYZ.py).

#include "grainshape/roughness/height_map.h"

#include <string>

namespace grainshape::roughness {

/// True if the text starts with the "X;Y;valid" header line.
[[nodiscard]] bool is_hfm(const std::string& head);

/// Reads the profile into metres; points whose valid flag is 0 are missing. x must be uniform (each x within
/// 1 % of a step, or its printed rounding, of x0 + k·dx).
/// \throw IOError naming the file: no header, unknown units, bad numbers, non-uniform x.
[[nodiscard]] Profile read_hfm(const std::string& path);

} // namespace grainshape::roughness
