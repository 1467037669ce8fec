#include "grainshape/roughness/gwyddion_gwy.h"

#include "internal/binary.h"
#include "internal/reader_util.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <memory>

namespace grainshape::roughness {

using internal::fail;

namespace {

struct Object;

struct Value {
  char type = 0;
  double number = 0;
  std::string text;
  std::shared_ptr<Object> object;
  std::size_t pos = 0, count = 0; ///< 'D' arrays: where the doubles start and how many
};

struct Object {
  std::string type;
  std::map<std::string, Value> components;
};

class Parser {
public:
  explicit Parser(const internal::Bytes& b) : b_(b) {}

  std::shared_ptr<Object> object(std::size_t& at, std::size_t end, int depth) {
    if (depth > 32) fail(b_.path(), "objects nested more than 32 deep (corrupt file)");
    auto o = std::make_shared<Object>();
    o->type = cstring(at, end);
    const std::uint32_t size = b_.le<std::uint32_t>(at, "an object size");
    at += 4;
    if (at > end || size > end - at)
      fail(b_.path(), "truncated or corrupt: object " + o->type.substr(0, 40) + " at byte " + std::to_string(at) +
                          " runs past its container");
    const std::size_t stop = at + size;
    while (at < stop) {
      const std::string name = cstring(at, stop);
      o->components[name] = value(at, stop, depth);
    }
    return o;
  }

private:
  std::string cstring(std::size_t& at, std::size_t end) {
    const char* p = b_.data();
    const std::size_t z = std::string_view(p, end).find('\0', at);
    if (at >= end || z == std::string_view::npos)
      fail(b_.path(), "truncated or corrupt: a name at byte " + std::to_string(at) + " has no terminating NUL");
    std::string s(p + at, z - at);
    at = z + 1;
    return s;
  }
  void need(std::size_t at, std::size_t n, std::size_t end) const {
    if (at > end || n > end - at)
      fail(b_.path(), "truncated or corrupt: a value at byte " + std::to_string(at) + " runs past its object");
  }
  std::size_t element_size(char t) const {
    switch (t) {
    case 'b':
    case 'c': return 1;
    case 'i': return 4;
    case 'q':
    case 'd': return 8;
    default: return 0;
    }
  }
  Value value(std::size_t& at, std::size_t end, int depth) {
    need(at, 1, end);
    Value v;
    v.type = b_.data()[at++];
    const char t = v.type;
    if (const std::size_t n = element_size(t)) {
      need(at, n, end);
      if (t == 'i') v.number = b_.le<std::int32_t>(at);
      else if (t == 'q') v.number = static_cast<double>(b_.le<std::int64_t>(at));
      else if (t == 'd') v.number = b_.le<double>(at);
      else v.number = static_cast<unsigned char>(b_.data()[at]);
      at += n;
    } else if (t == 's') {
      v.text = cstring(at, end);
    } else if (t == 'o') {
      v.object = object(at, end, depth + 1);
    } else if (t == 'C' || t == 'I' || t == 'Q' || t == 'D' || t == 'S' || t == 'O') {
      need(at, 4, end);
      v.count = b_.le<std::uint32_t>(at);
      at += 4;
      const char e = static_cast<char>(t - 'A' + 'a');
      if (const std::size_t n = element_size(e == 'c' ? 'c' : e)) {
        if (v.count > (end - at) / n)
          fail(b_.path(), "truncated or corrupt: an array at byte " + std::to_string(at) + " runs past its object");
        v.pos = at;
        at += v.count * n;
      } else {
        for (std::size_t k = 0; k < v.count; ++k) {
          if (e == 's') (void)cstring(at, end);
          else (void)object(at, end, depth + 1);
        }
      }
    } else {
      fail(b_.path(), "unknown GWY component type '" + std::string(1, t) + "' at byte " + std::to_string(at - 1));
    }
    return v;
  }

  const internal::Bytes& b_;
};

struct Channel {
  int number = 0;
  std::string title;
  std::shared_ptr<Object> field;
};

std::vector<Channel> channels_of(const internal::Bytes& b) {
  if (b.starts_with("GWYO")) fail(b.path(), "Gwyddion 1 files (GWYO) are not supported; save the file with Gwyddion 2");
  if (!b.starts_with("GWYP")) fail(b.path(), "not a Gwyddion .gwy file (bad magic)");
  Parser p(b);
  std::size_t at = 4;
  const std::shared_ptr<Object> root = p.object(at, b.size(), 0);
  if (root->type != "GwyContainer")
    fail(b.path(), "the top object is a " + root->type.substr(0, 40) + ", not a GwyContainer");
  std::vector<Channel> out;
  for (const auto& [key, v] : root->components) {
    // "/N/data" holding a GwyDataField.
    if (key.size() < 7 || key.front() != '/' || key.compare(key.size() - 5, 5, "/data") != 0) continue;
    const std::string num = key.substr(1, key.size() - 6);
    if (num.empty() || num.size() > 6 ||
        !std::all_of(num.begin(), num.end(), [](unsigned char c) { return std::isdigit(c); }))
      continue;
    if (v.type != 'o' || !v.object || v.object->type != "GwyDataField") continue;
    Channel c;
    c.number = std::stoi(num);
    c.field = v.object;
    const auto t = root->components.find(key + "/title");
    c.title = t != root->components.end() && t->second.type == 's' ? t->second.text : "";
    out.push_back(std::move(c));
  }
  std::sort(out.begin(), out.end(), [](const Channel& a, const Channel& c) { return a.number < c.number; });
  return out;
}

double number(const std::string& path, const Object& o, const char* key, bool required, double fallback) {
  const auto it = o.components.find(key);
  if (it == o.components.end() || (it->second.type != 'i' && it->second.type != 'd' && it->second.type != 'q')) {
    if (required) fail(path, std::string("data field without a numeric ") + key);
    return fallback;
  }
  return it->second.number;
}

std::string unit_of(const Object& o, const char* key) {
  const auto it = o.components.find(key);
  if (it == o.components.end() || !it->second.object) return "";
  const auto u = it->second.object->components.find("unitstr");
  return u == it->second.object->components.end() ? "" : u->second.text;
}

} // namespace

std::vector<std::string> gwyddion_gwy_channels(const std::string& path) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  std::vector<std::string> names;
  for (const Channel& c : channels_of(b)) names.push_back(c.title);
  return names;
}

HeightMap read_gwyddion_gwy(const std::string& path, const std::string& channel) {
  const std::string data = internal::read_file(path);
  const internal::Bytes b(path, data);
  const std::vector<Channel> chans = channels_of(b);
  std::vector<std::string> names;
  for (const Channel& c : chans) names.push_back(c.title);
  if (names.empty()) fail(path, "no image channel (/N/data) in the file");
  const std::size_t index = internal::select_channel(path, names, channel);
  const Object& f = *chans[index].field;
  const double xres = number(path, f, "xres", true, 0), yres = number(path, f, "yres", true, 0);
  internal::check_grid_size(path, static_cast<long long>(yres), static_cast<long long>(xres));
  const long long nx = static_cast<long long>(xres), ny = static_cast<long long>(yres);
  const double xreal = number(path, f, "xreal", true, 0), yreal = number(path, f, "yreal", true, 0);
  internal::check_step(path, xreal, "xreal");
  internal::check_step(path, yreal, "yreal");
  // Units are base SI strings ("m"; "" = none); lengths stay as they are when the unit is not a length.
  const std::string uxy = unit_of(f, "si_unit_xy"), uz = unit_of(f, "si_unit_z");
  double fxy = metres_per_unit(uxy);
  if (fxy == 0) fxy = 1;
  const double fz = metres_per_unit(uz);
  const auto d = f.components.find("data");
  if (d == f.components.end() || d->second.type != 'D') fail(path, "data field without its data array");
  if (d->second.count != static_cast<std::size_t>(nx * ny))
    fail(path,
         "data field has " + std::to_string(d->second.count) + " values, xres x yres = " + std::to_string(nx * ny));
  std::vector<double> z(static_cast<std::size_t>(nx * ny));
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double v = b.le<double>(d->second.pos + 8 * k);
    z[k] = std::isfinite(v) ? v * (fz != 0 ? fz : 1.0) : v;
  }
  HeightMap m =
      internal::grid_from_values(path, std::move(z), ny, nx, fxy * xreal / double(nx), fxy * yreal / double(ny));
  m.x0 = fxy * number(path, f, "xoff", false, 0);
  m.y0 = fxy * number(path, f, "yoff", false, 0);
  if (metres_per_unit(uxy) == 0) m.units = uxy;
  m.metadata.format = "Gwyddion GWY";
  m.metadata.software = "Gwyddion";
  m.metadata.channel = names[index];
  m.metadata.channel_index = static_cast<int>(index);
  m.metadata.channels = names;
  if (fz == 0) m.metadata.value_unit = uz;
  return m;
}

} // namespace grainshape::roughness
