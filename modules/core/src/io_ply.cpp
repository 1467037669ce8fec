// Stanford PLY reader (ASCII, binary little/big endian, any scalar and list types) and writer.
#include "internal/io_detail.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

namespace grainshape::io_detail {

namespace {

enum class Type { I8, U8, I16, U16, I32, U32, F32, F64 };

std::optional<Type> parse_type(std::string_view s) {
  if (s == "char" || s == "int8") return Type::I8;
  if (s == "uchar" || s == "uint8") return Type::U8;
  if (s == "short" || s == "int16") return Type::I16;
  if (s == "ushort" || s == "uint16") return Type::U16;
  if (s == "int" || s == "int32") return Type::I32;
  if (s == "uint" || s == "uint32") return Type::U32;
  if (s == "float" || s == "float32") return Type::F32;
  if (s == "double" || s == "float64") return Type::F64;
  return std::nullopt;
}

std::size_t size_of(Type t) {
  switch (t) {
  case Type::I8:
  case Type::U8: return 1;
  case Type::I16:
  case Type::U16: return 2;
  case Type::I32:
  case Type::U32:
  case Type::F32: return 4;
  case Type::F64: return 8;
  }
  return 1;
}

bool is_float(Type t) { return t == Type::F32 || t == Type::F64; }

struct Property {
  std::string name;
  Type type = Type::F32; ///< scalar type, or the item type of a list
  bool list = false;
  Type count_type = Type::U8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
};

enum class Storage { Ascii, LittleEndian, BigEndian };

/// Reads one value of a given type from the body, in text or binary form. ASCII PLY holds one element
/// entry per line: begin_entry() takes the next line, and end_entry() counts the values the line holds
/// beyond the declared properties (MeshLab's VCG writes such trailing values).
class BodyReader {
public:
  BodyReader(const std::string& path, std::string_view body, Storage storage)
      : path_(path), body_(body), storage_(storage), lines_(body) {}

  void begin_entry(const Element& e, std::uint64_t entry) {
    if (storage_ != Storage::Ascii) return;
    std::string_view line;
    do {
      if (!lines_.next(line))
        fail(path_, "truncated ASCII PLY: file ends inside element '" + e.name + "' entry " + std::to_string(entry) +
                        " of " + std::to_string(e.count));
      tokens_ = split(line);
    } while (tokens_.empty());
    used_ = 0;
  }

  void end_entry(const Element& e) {
    if (storage_ != Storage::Ascii || used_ >= tokens_.size()) return;
    Extra& x = extra_[e.name];
    if (x.lines == 0) x.first_line = lines_.line_number();
    ++x.lines;
    x.values += tokens_.size() - used_;
  }

  /// One warning per element whose lines held values beyond its declared properties.
  void report_extra(const ReadOptions* options, std::vector<std::string>* out) const {
    for (const auto& [name, x] : extra_) {
      const std::string what = "ASCII PLY: " + std::to_string(x.lines) + " '" + name + "' line" + (x.lines == 1 ? " holds " : "s hold ") +
                               std::to_string(x.values) + " value" + (x.values == 1 ? "" : "s") +
                               " beyond the properties the header declares (first on body line " +
                               std::to_string(x.first_line) + "); ignored";
      if (options != nullptr) warn(*options, path_, what);
      if (out != nullptr) out->push_back(path_ + ": " + what);
    }
  }

  double real(Type t, const Element& e, std::uint64_t entry) {
    if (storage_ == Storage::Ascii) {
      const auto tok = token(e, entry);
      double v = 0;
      if (!parse_double(tok, v)) fail(path_, where() + "malformed number " + quote(tok));
      return v;
    }
    const char* p = take(size_of(t), e, entry);
    switch (t) {
    case Type::F32: return static_cast<double>(load<float>(p));
    case Type::F64: return load<double>(p);
    default: return static_cast<double>(integer_from(t, p));
    }
  }

  std::int64_t integer(Type t, const Element& e, std::uint64_t entry) {
    if (storage_ == Storage::Ascii) {
      const auto tok = token(e, entry);
      std::int64_t v = 0;
      if (!parse_int(tok, v)) {
        double d = 0;
        if (is_float(t) && parse_double(tok, d) && d == static_cast<double>(static_cast<std::int64_t>(d)))
          return static_cast<std::int64_t>(d);
        fail(path_, where() + "malformed integer " + quote(tok) + " in element '" + e.name + "'");
      }
      return v;
    }
    const char* p = take(size_of(t), e, entry);
    if (is_float(t)) {
      const double d = t == Type::F32 ? static_cast<double>(load<float>(p)) : load<double>(p);
      if (!(d >= -9e18 && d <= 9e18) || d != static_cast<double>(static_cast<std::int64_t>(d)))
        fail(path_, "binary PLY: non-integer value " + std::to_string(d) + " where element '" + e.name + "' needs an index or count");
      return static_cast<std::int64_t>(d);
    }
    return integer_from(t, p);
  }

  void skip(Type t, const Element& e, std::uint64_t entry) {
    if (storage_ == Storage::Ascii)
      token(e, entry);
    else
      take(size_of(t), e, entry);
  }

  /// Bytes (binary) or values on the current line plus characters after it (ASCII) not yet consumed.
  [[nodiscard]] std::size_t remaining() const {
    if (storage_ == Storage::Ascii) return (tokens_.size() - used_) + (body_.size() - lines_.offset());
    return body_.size() - pos_;
  }

private:
  struct Extra {
    std::size_t lines = 0, values = 0, first_line = 0;
  };

  std::string where() const { return "ASCII PLY body line " + std::to_string(lines_.line_number()) + ": "; }

  std::string_view token(const Element& e, std::uint64_t entry) {
    if (used_ >= tokens_.size())
      fail(path_, where() + "element '" + e.name + "' entry " + std::to_string(entry) + " has " +
                      std::to_string(tokens_.size()) + " values, fewer than its properties need (ASCII PLY holds one entry per line)");
    return tokens_[used_++];
  }

  const char* take(std::size_t n, const Element& e, std::uint64_t entry) {
    if (body_.size() - pos_ < n)
      fail(path_, "truncated binary PLY: file ends inside element '" + e.name + "' entry " + std::to_string(entry) +
                      " of " + std::to_string(e.count));
    const char* p = body_.data() + pos_;
    pos_ += n;
    return p;
  }

  template <class T>
  T load(const char* p) const {
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    const bool big = storage_ == Storage::BigEndian;
    if (big != (std::endian::native == std::endian::big))
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }

  std::int64_t integer_from(Type t, const char* p) const {
    switch (t) {
    case Type::I8: return load<std::int8_t>(p);
    case Type::U8: return load<std::uint8_t>(p);
    case Type::I16: return load<std::int16_t>(p);
    case Type::U16: return load<std::uint16_t>(p);
    case Type::I32: return load<std::int32_t>(p);
    case Type::U32: return load<std::uint32_t>(p);
    default: return 0;
    }
  }

  const std::string& path_;
  std::string_view body_;
  Storage storage_;
  LineReader lines_;
  std::vector<std::string_view> tokens_;
  std::size_t used_ = 0;
  std::map<std::string, Extra> extra_;
  std::size_t pos_ = 0;
};

bool is_face_list(const Element& e, const Property& p) {
  return e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

struct Header {
  Storage storage = Storage::Ascii;
  std::vector<Element> elements;
  std::string_view body; ///< the bytes after end_header
};

// Parses the header and (check_counts) checks the declared counts against the bytes present before
// anything is reserved.
Header parse_header(const std::string& path, std::string_view data, bool check_counts) {
  LineReader lines(data);
  std::string_view line;
  if (!lines.next(line) || trim(line) != "ply") fail(path, "not a PLY file: it does not start with 'ply'");
  std::optional<Storage> storage;
  std::vector<Element> elements;
  bool ended = false;
  const auto where = [&] { return "PLY header line " + std::to_string(lines.line_number()) + ": "; };
  while (lines.next(line)) {
    const auto t = split(line);
    if (t.empty()) continue;
    if (t[0] == "end_header") {
      ended = true;
      break;
    }
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2) fail(path, where() + "'format' without a value");
      if (t[1] == "ascii") storage = Storage::Ascii;
      else if (t[1] == "binary_little_endian") storage = Storage::LittleEndian;
      else if (t[1] == "binary_big_endian") storage = Storage::BigEndian;
      else fail(path, where() + "unknown format " + quote(t[1]));
    } else if (t[0] == "element") {
      std::int64_t count = 0;
      if (t.size() < 3 || !parse_int(t[2], count) || count < 0)
        fail(path, where() + "malformed element line " + quote(trim(line)));
      elements.push_back(Element{std::string(t[1]), static_cast<std::uint64_t>(count), {}});
    } else if (t[0] == "property") {
      if (elements.empty()) fail(path, where() + "'property' before any 'element'");
      Property p;
      if (t.size() >= 5 && t[1] == "list") {
        const auto ct = parse_type(t[2]);
        const auto it = parse_type(t[3]);
        if (!ct || !it) fail(path, where() + "unknown list type in " + quote(trim(line)));
        if (is_float(*ct)) fail(path, where() + "list count type must be an integer type");
        p = Property{std::string(t[4]), *it, true, *ct};
      } else if (t.size() >= 3) {
        const auto ty = parse_type(t[1]);
        if (!ty) fail(path, where() + "unknown property type " + quote(t[1]));
        p = Property{std::string(t[2]), *ty, false, Type::U8};
      } else {
        fail(path, where() + "malformed property line " + quote(trim(line)));
      }
      elements.back().props.push_back(std::move(p));
    } else {
      fail(path, where() + "unknown header keyword " + quote(t[0]) + " (corrupt header?)");
    }
  }
  if (!ended) fail(path, "PLY header has no 'end_header' line");
  if (!storage) fail(path, "PLY header has no 'format' line");
  const std::string_view body = data.substr(lines.offset());
  const bool ascii = *storage == Storage::Ascii;

  // Check the declared counts against the bytes present before reserving anything.
  if (check_counts) {
    std::uint64_t budget = body.size();
    for (const auto& e : elements) {
      std::uint64_t least = 0;
      for (const auto& p : e.props) {
        // A list may hold any number of entries here: a face with fewer than 3 indices is refused
        // by the parser with its own message, not reported as a truncated file.
        if (ascii) least += 2;
        else least += p.list ? size_of(p.count_type) : size_of(p.type);
      }
      if (least == 0 || e.count == 0) continue;
      if (e.count > budget / least)
        fail(path, std::string(ascii ? "ASCII" : "binary") + " PLY header declares " + std::to_string(e.count) +
                       " '" + e.name + "' elements (at least " + std::to_string(least) + " bytes each) but only " +
                       std::to_string(body.size()) + " bytes follow the header: truncated file or corrupt count");
      budget -= e.count * least;
    }
  }

  return Header{*storage, std::move(elements), body};
}

// Reads the body: vertices (normals when asked), then faces only when `faces` (else it stops after
// the vertex element).
RawMesh read_body(const std::string& path, const Header& header, bool keep_normals, bool faces,
                  const ReadOptions* options, std::vector<std::string>* warnings) {
  const auto& elements = header.elements;
  BodyReader in(path, header.body, header.storage);
  RawMesh raw;
  bool saw_vertex = false;
  for (const auto& e : elements) {
    if (e.name == "vertex") {
      if (saw_vertex) fail(path, "PLY file has two 'vertex' elements");
      saw_vertex = true;
      if (e.count > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
        fail(path, "too many vertices (" + std::to_string(e.count) + ") for 32-bit indices");
      int xyz[3] = {-1, -1, -1};
      int nxyz[3] = {-1, -1, -1};
      for (std::size_t i = 0; i < e.props.size(); ++i) {
        const auto& p = e.props[i];
        static const char* const names[] = {"x", "y", "z", "nx", "ny", "nz"};
        for (int k = 0; k < 6; ++k)
          if (!p.list && p.name == names[k]) (k < 3 ? xyz[k] : nxyz[k - 3]) = static_cast<int>(i);
      }
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) fail(path, "PLY 'vertex' element lacks an x, y or z property");
      const bool normals = keep_normals && nxyz[0] >= 0 && nxyz[1] >= 0 && nxyz[2] >= 0;
      raw.V.resize(3 * e.count);
      if (normals) raw.N.resize(3 * e.count);
      for (std::uint64_t v = 0; v < e.count; ++v) {
        in.begin_entry(e, v);
        for (std::size_t i = 0; i < e.props.size(); ++i) {
          const auto& p = e.props[i];
          if (p.list) {
            const auto n = in.integer(p.count_type, e, v);
            if (n < 0 || static_cast<std::uint64_t>(n) > in.remaining())
              fail(path, "PLY element 'vertex' entry " + std::to_string(v) + " has a list of bad length " + std::to_string(n));
            for (std::int64_t j = 0; j < n; ++j) in.skip(p.type, e, v);
            continue;
          }
          const int ii = static_cast<int>(i);
          int slot = -1;
          for (int k = 0; k < 3; ++k) {
            if (ii == xyz[k]) slot = k;
            if (normals && ii == nxyz[k]) slot = 3 + k;
          }
          if (slot < 0) {
            in.skip(p.type, e, v);
          } else {
            const double value = in.real(p.type, e, v);
            if (slot < 3) raw.V[3 * v + static_cast<std::size_t>(slot)] = value;
            else raw.N[3 * v + static_cast<std::size_t>(slot - 3)] = value;
          }
        }
        in.end_entry(e);
      }
      if (!faces) break;
    } else if (e.name == "face") {
      int list = -1;
      for (std::size_t i = 0; i < e.props.size(); ++i)
        if (is_face_list(e, e.props[i]) || (list < 0 && e.props[i].list)) list = static_cast<int>(i);
      if (list < 0 && e.count > 0) fail(path, "PLY 'face' element has no vertex_indices list property");
      raw.F.reserve(e.count);
      std::vector<std::int64_t> corners;
      for (std::uint64_t f = 0; f < e.count; ++f) {
        in.begin_entry(e, f);
        for (std::size_t i = 0; i < e.props.size(); ++i) {
          const auto& p = e.props[i];
          if (!p.list) {
            in.skip(p.type, e, f);
            continue;
          }
          const auto n = in.integer(p.count_type, e, f);
          if (n < 0 || static_cast<std::uint64_t>(n) > in.remaining())
            fail(path, "PLY face " + std::to_string(f) + " has a vertex list of impossible length " + std::to_string(n));
          if (static_cast<int>(i) != list) {
            for (std::int64_t j = 0; j < n; ++j) in.skip(p.type, e, f);
            continue;
          }
          if (n < 3) fail(path, "PLY face " + std::to_string(f) + " has " + std::to_string(n) + " vertices, needs at least 3");
          corners.resize(static_cast<std::size_t>(n));
          for (auto& c : corners) c = in.integer(p.type, e, f);
          add_fan(raw, corners.data(), corners.size());
        }
        in.end_entry(e);
      }
    } else {
      // A binary entry without properties holds no bytes: skipping 2^63 of them one by one would hang.
      // (An ASCII entry takes a line each, so the count is bounded by the file there.)
      if (e.props.empty() && header.storage != Storage::Ascii) continue;
      for (std::uint64_t k = 0; k < e.count; ++k) {
        in.begin_entry(e, k);
        for (const auto& p : e.props) {
          if (!p.list) {
            in.skip(p.type, e, k);
            continue;
          }
          const auto n = in.integer(p.count_type, e, k);
          if (n < 0 || static_cast<std::uint64_t>(n) > in.remaining())
            fail(path, "PLY element '" + e.name + "' entry " + std::to_string(k) + " has a list of impossible length");
          for (std::int64_t j = 0; j < n; ++j) in.skip(p.type, e, k);
        }
        in.end_entry(e);
      }
    }
  }
  in.report_extra(options, warnings);
  if (!saw_vertex) fail(path, faces ? "no triangles in file (PLY without a 'vertex' element)" : "PLY file has no 'vertex' element");
  return raw;
}

std::uint64_t face_count(const Header& header) {
  std::uint64_t faces = 0;
  for (const auto& e : header.elements)
    if (e.name == "face") faces += e.count;
  return faces;
}

} // namespace

Mesh read_ply(const std::string& path, std::string_view data, const ReadOptions& options) {
  return finalize(path, read_body(path, parse_header(path, data, true), options.keep_normals, true, &options, nullptr),
                  options);
}

} // namespace grainshape::io_detail

namespace grainshape {

PlyVertices read_ply_vertices(const std::string& path) {
  using namespace io_detail;
  const std::string data = read_file(path);
  const Header header = parse_header(path, data, true);
  PlyVertices out;
  out.faces = face_count(header);
  const RawMesh raw = read_body(path, header, true, false, nullptr, &out.warnings);
  const std::size_t n = raw.V.size() / 3;
  if (n == 0) fail(path, "no points in the file (0 vertices)");
  for (std::size_t i = 0; i < raw.V.size(); ++i)
    if (!std::isfinite(raw.V[i])) fail(path, "vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
  out.V = Eigen::Map<const Vertices>(raw.V.data(), static_cast<Eigen::Index>(n), 3);
  if (!raw.N.empty()) out.N = Eigen::Map<const Vertices>(raw.N.data(), static_cast<Eigen::Index>(n), 3);
  return out;
}

std::uint64_t ply_face_count(const std::string& path) {
  using namespace io_detail;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) fail(path, "cannot open the file");
  std::string head(1 << 16, '\0');
  head.resize(std::fread(head.data(), 1, head.size(), f));
  std::fclose(f);
  const std::size_t end = head.find("end_header");
  if (end == std::string::npos) fail(path, "PLY header has no 'end_header' line in its first 64 KiB");
  const std::size_t eol = head.find('\n', end);
  const Header header = parse_header(path, std::string_view(head).substr(0, eol == std::string::npos ? head.size() : eol + 1), false);
  return face_count(header);
}

} // namespace grainshape

namespace grainshape::io_detail {

void write_ply(const std::string& path, const Mesh& mesh, bool binary, bool normals) {
  std::string out = "ply\nformat ";
  out += binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
  out += "comment written by grainshape\n";
  out += "element vertex " + std::to_string(mesh.V.rows()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  if (normals) out += "property double nx\nproperty double ny\nproperty double nz\n";
  out += "element face " + std::to_string(mesh.F.rows()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  const auto put = [&](auto value) {
    unsigned char b[sizeof(value)];
    std::memcpy(b, &value, sizeof(value));
    if constexpr (std::endian::native == std::endian::big)
      for (std::size_t i = 0; i < sizeof(value) / 2; ++i) std::swap(b[i], b[sizeof(value) - 1 - i]);
    out.append(reinterpret_cast<const char*>(b), sizeof(value));
  };
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    for (int k = 0; k < (normals ? 6 : 3); ++k) {
      const double x = k < 3 ? mesh.V(i, k) : mesh.N(i, k - 3);
      if (binary) {
        put(x);
      } else {
        if (k > 0) out += ' ';
        append_double(out, x);
      }
    }
    if (!binary) out += '\n';
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    if (binary) {
      put(std::uint8_t{3});
      for (int k = 0; k < 3; ++k) put(static_cast<std::int32_t>(mesh.F(f, k)));
    } else {
      out += '3';
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        append_int(out, mesh.F(f, k));
      }
      out += '\n';
    }
  }
  write_file(path, out);
}

} // namespace grainshape::io_detail
