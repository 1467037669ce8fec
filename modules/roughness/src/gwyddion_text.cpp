#include "grainshape/roughness/gwyddion_text.h"

#include "grainshape/roughness/grid_text.h"

#include "internal/reader_util.h"
#include "internal/text_io.h"

#include <cmath>
#include <string_view>

namespace grainshape::roughness {

using internal::fail;

namespace {

// Header keys of Gwyddion's text export in its English and German translations.
enum class Key { None, Channel, Width, Height, ValueUnits };

Key key_of(std::string_view k) {
  if (k == "Channel" || k == "Kanal") return Key::Channel;
  if (k == "Width" || k == "Breite") return Key::Width;
  if (k == "Height" || k == "H\xC3\xB6he" || k == "H\xF6he") return Key::Height;
  if (k == "Value units" || k == "Werteinheiten" || k == "Value unit") return Key::ValueUnits;
  return Key::None;
}

/// "12.34 µm" → metres.
double length(const std::string& path, std::string_view value, const char* what) {
  value = internal::trim(value);
  const std::size_t sp = value.find(' ');
  double v = 0;
  if (sp == std::string_view::npos || !internal::parse_double(value.substr(0, sp), v) || !std::isfinite(v) || v <= 0)
    fail(path, std::string(what) + " is not a positive length with a unit: '" + std::string(value) + "'");
  const std::string unit(internal::trim(value.substr(sp + 1)));
  const double f = metres_per_unit(unit);
  if (f == 0) fail(path, std::string(what) + ": unknown length unit '" + unit + "'");
  return v * f;
}

} // namespace

bool is_gwyddion_text(const std::string& head) {
  for (std::string_view line : internal::split_lines(std::string_view(head).substr(0, 4096))) {
    const std::string_view t = internal::trim(line);
    if (t.empty()) continue;
    if (t.front() != '#') return false;
    const std::size_t colon = t.find(':');
    if (colon != std::string_view::npos && key_of(internal::trim(t.substr(1, colon - 1))) != Key::None) return true;
  }
  return false;
}

HeightMap read_gwyddion_text(const std::string& path) {
  const std::string text = internal::read_file(path);
  std::string channel, value_unit = "m";
  double width = 0, height = 0;
  for (std::string_view line : internal::split_lines(text)) {
    const std::string_view t = internal::trim(line);
    if (t.empty()) continue;
    if (t.front() != '#') break;
    const std::size_t colon = t.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string_view value = internal::trim(t.substr(colon + 1));
    switch (key_of(internal::trim(t.substr(1, colon - 1)))) {
    case Key::Channel: channel = value; break;
    case Key::Width: width = length(path, value, "Width"); break;
    case Key::Height: height = length(path, value, "Height"); break;
    case Key::ValueUnits: value_unit = value; break;
    case Key::None: break;
    }
  }
  if (width == 0 || height == 0) fail(path, "Gwyddion text export without Width and Height header lines");
  GridTextOptions o;
  o.dx = 1; // replaced below; read_grid_text needs a step
  o.allow_missing = true;
  HeightMap m = read_grid_text(path, o);
  m.dx = width / static_cast<double>(m.cols());
  m.dy = height / static_cast<double>(m.rows());
  m.units = "m";
  const double f = metres_per_unit(value_unit);
  if (f != 0) {
    m.z *= f;
  } else {
    m.metadata.value_unit = value_unit;
  }
  m.metadata.format = "Gwyddion text export";
  m.metadata.software = "Gwyddion";
  m.metadata.channel = channel;
  m.metadata.channels = {channel};
  return m;
}

} // namespace grainshape::roughness
