#include "grainshape/roughness/wyko_opd.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <cmath>
#include <limits>

namespace grainshape::roughness {

using internal::fail;

namespace {

constexpr std::size_t entry_size = 24; // 16-byte name, int16 type, int32 length, uint16 attributes

struct Block {
  std::string name;
  int type = 0;
  std::size_t offset = 0, length = 0;
};

bool is_height_array(const std::string& n) {
  return n == "RAW DATA" || n == "RAW_DATA" || n == "OPD" || n == "Raw" || n == "SAMPLE_DATA";
}

std::vector<Block> directory(const internal::Bytes& b) {
  const std::string& path = b.path();
  if (!b.starts_with("Directory", 2)) fail(path, "not a Wyko OPD file (no Directory block)");
  const std::int32_t dir_length = b.le<std::int32_t>(20);
  if (dir_length <= 0 || dir_length % entry_size != 0)
    fail(path, "corrupt directory: its length is not a multiple of 24");
  const std::size_t count = static_cast<std::size_t>(dir_length) / entry_size;
  b.need(2, count * entry_size, "the directory");
  std::vector<Block> blocks;
  std::size_t at = 2 + count * entry_size; // the blocks follow the directory in its order
  for (std::size_t k = 1; k < count; ++k) {
    const std::size_t e = 2 + k * entry_size;
    Block blk;
    blk.name = b.text(e, 16);
    blk.type = b.le<std::int16_t>(e + 16);
    const std::int32_t len = b.le<std::int32_t>(e + 18);
    if (len <= 0) continue;
    blk.offset = at;
    blk.length = static_cast<std::size_t>(len);
    b.need(at, blk.length, "block " + blk.name);
    at += blk.length;
    blocks.push_back(blk);
  }
  return blocks;
}

} // namespace

std::vector<std::string> wyko_opd_channels(const std::string& path) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  std::vector<std::string> names;
  for (const Block& blk : directory(b))
    if (is_height_array(blk.name)) names.push_back(blk.name);
  return names;
}

HeightMap read_wyko_opd(const std::string& path, const std::string& channel) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  const std::vector<Block> blocks = directory(b);
  double wavelength = std::numeric_limits<double>::quiet_NaN(), mult = 1, aspect = 1, pixel = 0;
  std::vector<const Block*> arrays;
  std::string date, time, title;
  for (const Block& blk : blocks) {
    if (is_height_array(blk.name)) arrays.push_back(&blk);
    else if (blk.name == "Wavelength" && blk.length >= 4) wavelength = b.le<float>(blk.offset);
    else if (blk.name == "Mult" && blk.length >= 2) mult = b.le<std::int16_t>(blk.offset);
    else if (blk.name == "Aspect" && blk.length >= 4) aspect = b.le<float>(blk.offset);
    else if (blk.name == "Pixel_size" && blk.length >= 4) pixel = b.le<float>(blk.offset);
    else if (blk.name == "Date") date = b.text(blk.offset, blk.length);
    else if (blk.name == "Time") time = b.text(blk.offset, blk.length);
    else if (blk.name == "Title") title = b.text(blk.offset, blk.length);
  }
  std::vector<std::string> names;
  for (const Block* a : arrays) names.push_back(a->name);
  if (names.empty()) fail(path, "no height array (RAW DATA, OPD, Raw, SAMPLE_DATA) in the file");
  const std::size_t index = internal::select_channel(path, names, channel);
  const Block& a = *arrays[index];
  if (!std::isfinite(wavelength) || wavelength <= 0) fail(path, "no valid Wavelength block: heights cannot be scaled");
  if (mult == 0) fail(path, "Mult is zero");
  internal::check_step(path, pixel, "Pixel_size");
  internal::check_step(path, aspect, "Aspect");
  if (a.length < 6) fail(path, "array " + a.name + " is shorter than its 6-byte size header");
  const int nx = b.le<std::uint16_t>(a.offset), ny = b.le<std::uint16_t>(a.offset + 2),
            el = b.le<std::uint16_t>(a.offset + 4);
  if (el != 1 && el != 2 && el != 4) fail(path, "array " + a.name + ": unsupported element size " + std::to_string(el));
  internal::check_grid_size(path, ny, nx);
  const std::size_t n = std::size_t(nx) * ny;
  if (6 + n * el > a.length)
    fail(path, "array " + a.name + ": " + std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(el) +
                   " bytes exceed its block of " + std::to_string(a.length));
  const double scale = wavelength / mult * 1e-9; // wavelength in nm → metres
  const std::size_t start = a.offset + 6;
  std::vector<double> z(n);
  // Stored x-major (all y of column 0 first); y runs downwards, so row 0 = y 0 is the last y stored.
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y) {
      const std::size_t k = std::size_t(x) * ny + y;
      double v = 0;
      bool ok = true;
      if (el == 1) {
        v = static_cast<unsigned char>(data[start + k]);
      } else if (el == 2) {
        const std::int16_t c = b.le<std::int16_t>(start + 2 * k);
        ok = c != 32766;
        v = c;
      } else {
        v = b.le<float>(start + 4 * k);
        ok = std::isfinite(v) && std::abs(v) < 1e32;
      }
      z[std::size_t(ny - 1 - y) * nx + x] = ok ? v * scale : std::numeric_limits<double>::quiet_NaN();
    }
  HeightMap m = internal::grid_from_values(path, std::move(z), ny, nx, 1e-3 * pixel, 1e-3 * pixel * aspect);
  m.metadata.format = "Wyko OPD";
  m.metadata.vendor = "Veeco / Bruker (Wyko)";
  m.metadata.software = "Vision";
  m.metadata.date = date + (time.empty() ? "" : " " + time);
  m.metadata.comment = title;
  m.metadata.channel = a.name;
  m.metadata.channel_index = static_cast<int>(index);
  m.metadata.channels = names;
  return m;
}

} // namespace grainshape::roughness
