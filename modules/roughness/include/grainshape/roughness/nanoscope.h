#pragma once
/// \file nanoscope.h
/// Bruker / Veeco / Digital Instruments NanoScope files (`.spm`, `.001`, `.di`; version 4.3 and later): a text
/// header of "\\*Section" and "\\Key: value" lines up to "\\*File list end", one "Ciao image list" per channel
/// (data offset, bytes per pixel, samples per line, lines, scan size, "@2:Image Data", "@2:Z scale"), then
/// little-endian integer images. z = count · (Z scale's value / 65536) · the scanner's "@Sens." soft scale
/// (and / 65536 more for 4-byte data). The format is described in the NanoScope Software User Guide
/// ("File format"), Gwyddion's modules/file/nanoscope.c and SurfaceTopography's IO/DI.py.

#include "grainshape/roughness/height_map.h"

#include <string>
#include <vector>

namespace grainshape::roughness {

/// Names of the file's image channels ("Height", "Phase", ...), in file order.
/// \throw IOError naming the file when the header does not parse.
[[nodiscard]] std::vector<std::string> nanoscope_channels(const std::string& path);

/// Reads one channel: `channel` is a name (case-insensitive, the first of equal names) or an index; empty =
/// the first. Height channels are in metres; others keep their unit in metadata.value_unit. Rows are ordered
/// with y up (the file's last line is row 0), as Gwyddion and SurfaceTopography show them.
/// \throw IOError naming the file: no such channel, a malformed header, data outside the file.
[[nodiscard]] HeightMap read_nanoscope(const std::string& path, const std::string& channel = "");

} // namespace grainshape::roughness
