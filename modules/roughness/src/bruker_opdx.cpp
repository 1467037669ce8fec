#include "grainshape/roughness/bruker_opdx.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace grainshape::roughness {

using internal::fail;

namespace {

constexpr std::string_view magic("VCA DATA\x01\x00\x00\x55", 12);

// Item type ids.
enum : int {
  t_matrix = 0x00,
  t_bool = 0x01,
  t_i16 = 0x04,
  t_u16 = 0x05,
  t_i32 = 0x06,
  t_u32 = 0x07,
  t_i64 = 0x0A,
  t_u64 = 0x0B,
  t_f32 = 0x0C,
  t_f64 = 0x0D,
  t_type_id = 0x0E,
  t_string = 0x12,
  t_quantity = 0x13,
  t_time = 0x15,
  t_unit = 0x18,
  t_double_array = 0x40,
  t_string_list = 0x42,
  t_anon_matrix = 0x45,
  t_raw = 0x46,
  t_raw_2d = 0x47,
  t_pos_raw = 0x7C,
  t_container = 0x7D,
  t_end = 0x7F
};

struct Item {
  int type = -1;
  double number = std::numeric_limits<double>::quiet_NaN(); ///< scalars, quantity and unit values
  std::string text, symbol;                                 ///< strings; quantity/unit symbols
  std::vector<std::string> list;                            ///< string lists
  std::size_t pos = 0, len = 0;                             ///< array/matrix data
  std::uint32_t xres = 0, yres = 0;                         ///< matrices
};

class Parser {
public:
  explicit Parser(const internal::Bytes& b) : b_(b) {}
  std::map<std::string, Item> items;

  void run() {
    std::size_t at = magic.size();
    while (at < b_.size() && item(at, b_.size(), "", 0)) {}
  }

private:
  std::string name(std::size_t& at, std::size_t end) {
    const std::uint32_t n = b_.le<std::uint32_t>(at, "an item name");
    at += 4;
    limit(at, n, end, "an item name");
    std::string s(b_.data() + at, n);
    at += n;
    return s;
  }
  std::size_t varlen(std::size_t& at, std::size_t end) {
    const unsigned ll = static_cast<unsigned char>(b_.le<std::uint8_t>(at, "a length"));
    ++at;
    std::size_t v = 0;
    if (ll == 1) v = b_.le<std::uint8_t>(at, "a length");
    else if (ll == 2) v = b_.le<std::uint16_t>(at, "a length");
    else if (ll == 4) v = b_.le<std::uint32_t>(at, "a length");
    else fail(b_.path(), "corrupt item at byte " + std::to_string(at) + ": length of " + std::to_string(ll) + " bytes");
    at += ll;
    limit(at, v, end, "an item");
    return v;
  }
  void limit(std::size_t at, std::size_t n, std::size_t end, const char* what) const {
    if (at > end || n > end - at)
      fail(b_.path(), std::string("truncated or corrupt: ") + what + " at byte " + std::to_string(at) +
                          " runs past its container");
  }

  /// Reads one item at `at` (inside [.., end)); false at the terminator.
  bool item(std::size_t& at, std::size_t end, const std::string& prefix, int depth) {
    if (depth > 32) fail(b_.path(), "items nested more than 32 deep (corrupt file)");
    const std::string path = prefix + "/" + name(at, end);
    limit(at, 1, end, "an item type");
    const int type = static_cast<unsigned char>(b_.data()[at++]);
    Item it;
    it.type = type;
    const auto scalar = [&](auto v) {
      limit(at, sizeof(v), end, "a number");
      it.number = static_cast<double>(b_.le<decltype(v)>(at));
      at += sizeof(v);
    };
    switch (type) {
    case t_end: return false;
    case t_container:
    case t_raw:
    case t_raw_2d: {
      const std::size_t n = varlen(at, end), stop = at + n;
      std::size_t p = at;
      while (p < stop && item(p, stop, path, depth + 1)) {}
      at = stop;
      return true;
    }
    case t_pos_raw: {
      (void)name(at, end);
      at += varlen(at, end);
      return true;
    }
    case t_bool: scalar(std::uint8_t{}); break;
    case t_i16: scalar(std::int16_t{}); break;
    case t_u16: scalar(std::uint16_t{}); break;
    case t_i32: scalar(std::int32_t{}); break;
    case t_u32: scalar(std::uint32_t{}); break;
    case t_i64: scalar(std::int64_t{}); break;
    case t_u64: scalar(std::uint64_t{}); break;
    case t_f32: scalar(float{}); break;
    case t_f64: scalar(double{}); break;
    case t_type_id: {
      (void)name(at, end);
      at += varlen(at, end);
      break;
    }
    case t_string: {
      const std::size_t n = varlen(at, end);
      it.text.assign(b_.data() + at, n);
      at += n;
      break;
    }
    case t_quantity: {
      const std::size_t n = varlen(at, end), stop = at + n;
      std::size_t p = at;
      it.number = b_.le<double>(p);
      p += 8;
      (void)name(p, stop);
      it.symbol = name(p, stop);
      at = stop;
      break;
    }
    case t_time:
      limit(at, 9, end, "a time stamp");
      at += 9;
      break;
    case t_unit: {
      const std::size_t n = varlen(at, end), stop = at + n;
      std::size_t p = at;
      (void)name(p, stop);
      it.symbol = name(p, stop);
      limit(p, 8, stop, "a unit value");
      it.number = b_.le<double>(p);
      at = stop;
      break;
    }
    case t_double_array: {
      (void)name(at, end);
      it.len = varlen(at, end);
      it.pos = at;
      at += it.len;
      break;
    }
    case t_string_list: {
      (void)name(at, end);
      const std::size_t n = varlen(at, end), stop = at + n;
      while (at < stop) it.list.push_back(name(at, stop));
      break;
    }
    case t_matrix:
    case t_anon_matrix: {
      (void)name(at, end);
      if (type == t_matrix) {
        limit(at, 4, end, "a matrix header");
        at += 4;
        (void)name(at, end);
      }
      const std::size_t n = varlen(at, end);
      if (n < 8) fail(b_.path(), "corrupt matrix " + path + ": shorter than its size fields");
      it.yres = b_.le<std::uint32_t>(at);
      it.xres = b_.le<std::uint32_t>(at + 4);
      it.pos = at + 8;
      it.len = n - 8;
      at += n;
      break;
    }
    default:
    {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", type);
      fail(b_.path(), std::string("unknown OPDx item type ") + hex + " at " + path.substr(0, 120) + " (unsupported variant)");
    }
    }
    items[path] = std::move(it);
    return true;
  }

  const internal::Bytes& b_;
};

struct Channel {
  std::string name, prefix;
  bool map = false;
};

std::vector<Channel> channels_of(const std::map<std::string, Item>& m) {
  std::vector<Channel> out;
  const auto list = [&](const char* key) {
    const auto it = m.find(key);
    return it == m.end() ? std::vector<std::string>{} : it->second.list;
  };
  std::vector<std::string> names2 = list("/MetaData/2D_Channels/Height");
  if (const auto p = m.find("/MetaData/PrimaryData2D"); p != m.end() && !p->second.text.empty()) {
    std::erase(names2, p->second.text);
    names2.insert(names2.begin(), p->second.text);
  }
  for (const std::string& n : names2)
    if (m.count("/2D_Data/" + n + "/Matrix")) out.push_back({n, "/2D_Data/" + n, true});
  for (const std::string& n : list("/MetaData/1D_Channels/Height"))
    if (m.count("/1D_Data/" + n + "/Array")) out.push_back({n, "/1D_Data/" + n, false});
  return out;
}

std::map<std::string, Item> parse(const internal::Bytes& b) {
  if (!b.starts_with(magic)) fail(b.path(), "not a Bruker OPDx file (bad magic)");
  Parser p(b);
  p.run();
  return std::move(p.items);
}

const Item& need(const std::string& path, const std::map<std::string, Item>& m, const std::string& key) {
  const auto it = m.find(key);
  if (it == m.end()) fail(path, "no " + key + " in the file");
  return it->second;
}

double metres(const std::string& path, const Item& q, const std::string& what) {
  const double f = metres_per_unit(q.symbol);
  if (f == 0) fail(path, what + ": unknown length unit '" + q.symbol + "'");
  if (!std::isfinite(q.number)) fail(path, what + " is not a number");
  return q.number * f;
}

} // namespace

std::vector<std::string> bruker_opdx_channels(const std::string& path) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  std::vector<std::string> names;
  for (const Channel& c : channels_of(parse(b))) names.push_back(c.name);
  return names;
}

OpdxContent read_bruker_opdx(const std::string& path, const std::string& channel) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  const std::map<std::string, Item> m = parse(b);
  const std::vector<Channel> chans = channels_of(m);
  std::vector<std::string> names;
  for (const Channel& c : chans) names.push_back(c.name);
  if (names.empty()) fail(path, "no height data (1D_Data or 2D_Data channel) in the file");
  const std::size_t index = internal::select_channel(path, names, channel);
  const Channel& c = chans[index];
  SurfaceMetadata md;
  md.format = "Bruker OPDx";
  md.vendor = "Bruker";
  md.software = "Vision64";
  const auto text = [&](const char* key) {
    const auto it = m.find(key);
    return it == m.end() ? std::string() : it->second.text;
  };
  md.instrument = text("/MetaData/MeasurementSettings/InstrumentName");
  md.date = text("/MetaData/Date");
  if (!text("/MetaData/Time").empty()) md.date += " " + text("/MetaData/Time");
  md.channel = c.name;
  md.channel_index = static_cast<int>(index);
  md.channels = names;
  const Item& scale_item = need(path, m, c.prefix + "/DataScale");
  const double zscale = metres(path, scale_item, "DataScale");
  if (c.map) {
    const double ny = need(path, m, c.prefix + "/Dimension1Points").number;
    const double nx = need(path, m, c.prefix + "/Dimension2Points").number;
    if (!(nx >= 1 && ny >= 1)) fail(path, "bad matrix size");
    internal::check_grid_size(path, static_cast<long long>(ny), static_cast<long long>(nx));
    const long long cols = static_cast<long long>(nx), rows = static_cast<long long>(ny);
    const double ey = metres(path, need(path, m, c.prefix + "/Dimension1Extent"), "Dimension1Extent");
    const double ex = metres(path, need(path, m, c.prefix + "/Dimension2Extent"), "Dimension2Extent");
    const Item& mat = need(path, m, c.prefix + "/Matrix");
    if (mat.xres != cols || mat.yres != rows || mat.len != 4ull * cols * rows)
      fail(path, "matrix of " + c.name + " is " + std::to_string(mat.xres) + " x " + std::to_string(mat.yres) + " (" +
                     std::to_string(mat.len) + " bytes), the channel says " + std::to_string(cols) + " x " +
                     std::to_string(rows));
    b.need(mat.pos, mat.len, "the matrix");
    std::vector<double> z(static_cast<std::size_t>(cols * rows));
    for (std::size_t k = 0; k < z.size(); ++k) {
      const float v = b.le<float>(mat.pos + 4 * k);
      z[k] = std::isfinite(v) ? v * zscale : std::numeric_limits<double>::quiet_NaN();
    }
    const double dx = cols > 1 ? ex / (cols - 1) : ex, dy = rows > 1 ? ey / (rows - 1) : ey;
    internal::check_step(path, dx, "x extent");
    internal::check_step(path, dy, "y extent");
    HeightMap out = internal::grid_from_values(path, std::move(z), rows, cols, dx, dy);
    out.metadata = md;
    return out;
  }
  const double n_d = need(path, m, c.prefix + "/NumPoints").number;
  if (!(n_d >= 2 && n_d < 1e9)) fail(path, "bad NumPoints of " + c.name);
  const std::size_t n = static_cast<std::size_t>(n_d);
  const double extent = metres(path, need(path, m, c.prefix + "/Extent"), "Extent");
  const Item& arr = need(path, m, c.prefix + "/Array");
  constexpr std::size_t array_extra = 5; // bytes before the doubles of a double array
  if (arr.len != 8 * n + array_extra)
    fail(path, "array of " + c.name + " has " + std::to_string(arr.len) + " bytes, " + std::to_string(n) +
                   " points need " + std::to_string(8 * n + array_extra));
  b.need(arr.pos, arr.len, "the array");
  Profile p;
  p.z.resize(static_cast<Eigen::Index>(n));
  bool any_invalid = false;
  for (std::size_t k = 0; k < n; ++k) {
    const double v = b.le<double>(arr.pos + array_extra + 8 * k);
    any_invalid |= !std::isfinite(v);
    p.z(static_cast<Eigen::Index>(k)) = std::isfinite(v) ? v * zscale : std::numeric_limits<double>::quiet_NaN();
  }
  if (any_invalid) {
    p.valid = p.z.array().isFinite();
    if (p.valid.count() == 0) fail(path, "no valid points");
  }
  p.dx = extent / static_cast<double>(n - 1);
  internal::check_step(path, p.dx, "Extent");
  p.units = "m";
  p.metadata = md;
  return p;
}

} // namespace grainshape::roughness
