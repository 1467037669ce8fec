#pragma once
/// \file molecular_imaging_mi.h
/// Molecular Imaging / Agilent PicoView `.mi` images: text lines of a 14-character key and a value (fileType,
/// xPixels, yPixels, xLength, yLength in m, dateAcquired, ...), one "bufferLabel" section per channel
/// (bufferUnit, bufferRange), the "data" line (BINARY = int16, BINARY_32 = int32), then the channels'
/// images back to back, normalised to the type's range. Layout after Gwyddion's modules/file/mifile.c and
/// SurfaceTopography's IO/MI.py.

#include "grainshape/roughness/height_map.h"

#include <string>
#include <vector>

namespace grainshape::roughness {

/// Names of the file's channels (Topography, Deflection, Friction, ...).
[[nodiscard]] std::vector<std::string> molecular_imaging_channels(const std::string& path);

/// Reads one channel (name or index, empty = the first): z = count / 32768 (or 2^31) · bufferRange in
/// bufferUnit; lengths to metres; the file's last line is row 0. Spectroscopy and ASCII data are refused.
/// \throw IOError naming the file.
[[nodiscard]] HeightMap read_molecular_imaging(const std::string& path, const std::string& channel = "");

} // namespace grainshape::roughness
