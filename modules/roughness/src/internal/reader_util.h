#pragma once
// Helpers shared by the instrument-file readers: channel choice, the NaN-to-mask step, plausibility checks.
#include "grainshape/roughness/height_map.h"

#include <string>
#include <vector>

namespace grainshape::roughness::internal {

/// Index of `wanted` among `names`: a decimal index, or a name (case-insensitive; the first of equal names).
/// Empty `wanted` = `fallback`. \throw IOError "<path>: no channel '<wanted>' (channels: 0 Height, 1 Phase)".
std::size_t select_channel(const std::string& path, const std::vector<std::string>& names, const std::string& wanted,
                           std::size_t fallback = 0);

/// A rows × cols map from row-major values (x fastest) in which NaN marks missing points; the mask is left empty
/// when every point is valid. \throw IOError "<path>: no valid points" when none is.
HeightMap grid_from_values(const std::string& path, std::vector<double>&& values, long long rows, long long cols,
                           double dx, double dy);

/// Fails unless 1 ≤ rows, cols ≤ 1e6 and rows·cols ≤ 4e8 (a corrupt header must not allocate terabytes).
void check_grid_size(const std::string& path, long long rows, long long cols);

/// Fails unless the step is finite and > 0.
void check_step(const std::string& path, double step, const char* what);

/// An instrument's date text as ISO 8601 "YYYY-MM-DDTHH:MM:SS", or "" when it does not parse. Understood: ISO
/// itself, "Tue Jan 12 2016" / "Fri Mar 10 16:35:59 2023" styles (English month names, the time anywhere, AM/PM),
/// and month/day/year with '/' (Wyko, Vision64).
std::string iso8601_date(const std::string& text);

/// Latin-1 text as UTF-8 (headers of old instruments write µ as 0xB5).
std::string latin1_to_utf8(const std::string& s);

} // namespace grainshape::roughness::internal
