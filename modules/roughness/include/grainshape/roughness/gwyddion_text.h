#pragma once
/// \file gwyddion_text.h
/// Gwyddion's plain-text export ("Export Text", `.txt`): '#' header lines `Channel:`/`Kanal:`, `Width:`/`Breite:`,
/// `Height:`/`Höhe:` and `Value units:` (the German export keeps this key in English), then one text row per y.
/// Sizes carry SI-prefixed units ("12.34 µm", "5678.9 nm"). Layout as Gwyddion 2.62's export writes it
/// (modules/file/asciiexport.c, "Export Text" in the Gwyddion user guide).

#include "grainshape/roughness/height_map.h"

#include <string>

namespace grainshape::roughness {

/// True if the file starts with a Gwyddion text-export header (a '#' line with one of the keys above).
[[nodiscard]] bool is_gwyddion_text(const std::string& head);

/// Reads a Gwyddion text export into metres: dx = Width / columns, dy = Height / rows, z times the value unit.
/// NaN fields are missing points. Values in a unit that is not a length (V, deg) keep that unit in
/// metadata.value_unit.
/// \throw IOError whose message starts with the path: no Width/Height, unknown unit, bad numbers, ragged rows.
[[nodiscard]] HeightMap read_gwyddion_text(const std::string& path);

} // namespace grainshape::roughness
