// STL reader (ASCII and binary, every facet corner welded by finalize) and writer.
#include "internal/io_detail.h"
#include "internal/weld.h"

#include <Eigen/Geometry>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace grainshape::io_detail {

namespace {

constexpr std::size_t header_size = 84;
constexpr std::size_t facet_size = 50;

template <class T>
T load_le(const char* p) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

template <class T>
void store_le(std::string& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (x != b[i]) return false;
  }
  return true;
}

bool is_texty(std::string_view s) {
  for (unsigned char c : s)
    if ((c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') || c >= 0x7f) return false;
  return true;
}

bool starts_with_solid(std::string_view data) {
  const auto t = trim(data.substr(0, 256));
  return t.size() >= 5 && iequals(t.substr(0, 5), "solid") && (t.size() == 5 || std::isspace(static_cast<unsigned char>(t[5])));
}

bool binary_size_matches(std::string_view data) {
  if (data.size() < header_size) return false;
  const auto n = static_cast<std::uint64_t>(load_le<std::uint32_t>(data.data() + 80));
  return header_size + facet_size * n == data.size();
}

bool is_ascii_stl(std::string_view data) { return starts_with_solid(data) && is_texty(data.substr(0, 512)); }

ParticleSet read_binary(const std::string& path, std::string_view data, const ReadOptions& options) {
  const std::size_t size = data.size();
  if (size < header_size)
    fail(path, "not a valid STL file: " + std::to_string(size) +
                   " bytes is too short for binary STL (84-byte header) and it does not start with 'solid'");
  const auto n = static_cast<std::uint64_t>(load_le<std::uint32_t>(data.data() + 80));
  const std::uint64_t needed = header_size + facet_size * n;
  const std::uint64_t held = (size - header_size) / facet_size;
  if (needed > size) {
    std::size_t odd = 0; // bytes no text header or zero padding would contain
    for (unsigned char c : data.substr(0, 80))
      if ((c > 0 && c < 0x09) || c >= 0x80) ++odd;
    if (odd > 16)
      fail(path, "not a valid STL file (binary garbage?): not ASCII STL, and the binary triangle count " +
                     std::to_string(n) + " does not fit the file size of " + std::to_string(size) + " bytes");
    if (n > 4 * held + 1000) // far more than a cut-off file would miss
      fail(path, "corrupt binary STL: header claims " + std::to_string(n) + " triangles (" + std::to_string(needed) +
                     " bytes) but the file has only " + std::to_string(size) + " bytes");
    fail(path, "truncated binary STL: header says " + std::to_string(n) + " triangles, file holds " +
                   std::to_string(held));
  }
  if (needed < size) {
    for (char c : data.substr(needed))
      if (c != 0 && !std::isspace(static_cast<unsigned char>(c)))
        fail(path, "binary STL size mismatch: header says " + std::to_string(n) + " triangles (" +
                       std::to_string(needed) + " bytes) but the file has " + std::to_string(size) +
                       " bytes of which the rest is not padding");
  }
  if (options.weld_identical && n > 0 && 3 * n <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
    // Read and weld in one pass: STL repeats every shared corner bit for bit, so each corner is looked
    // up in a hash table of the exact coordinates; the result is finalize()'s (the first occurrence's
    // coordinates, vertices in order of first occurrence) without the 3n-corner array.
    internal::ExactWelder welder(static_cast<std::size_t>(n) / 2 + 16); // a closed surface has ~n/2 vertices
    ParticleSet set(1);
    Triangles& F = set[0].mesh.F;
    F.resize(static_cast<Eigen::Index>(n), 3);
    const char* p = data.data() + header_size;
    for (std::uint64_t t = 0; t < n; ++t, p += facet_size)
      for (int c = 0; c < 3; ++c) {
        double x[3];
        for (int k = 0; k < 3; ++k) {
          const float v = load_le<float>(p + 12 + 12 * c + 4 * k);
          if (!std::isfinite(v))
            fail(path, "facet " + std::to_string(t) + " vertex " + std::to_string(c) + " has a non-finite coordinate");
          x[k] = static_cast<double>(v);
        }
        F(static_cast<Eigen::Index>(t), c) = welder.insert(x[0], x[1], x[2]);
      }
    set[0].mesh.V =
        Eigen::Map<const Vertices>(welder.points.data(), static_cast<Eigen::Index>(welder.points.size() / 3), 3);
    return set;
  }
  RawMesh raw;
  raw.V.reserve(9 * n);
  raw.F.reserve(n);
  const char* p = data.data() + header_size;
  for (std::uint64_t t = 0; t < n; ++t, p += facet_size) {
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) {
        const float x = load_le<float>(p + 12 + 12 * c + 4 * k);
        if (!std::isfinite(x))
          fail(path, "facet " + std::to_string(t) + " vertex " + std::to_string(c) + " has a non-finite coordinate");
        raw.V.push_back(static_cast<double>(x));
      }
    }
    const auto b = static_cast<std::int64_t>(3 * t);
    raw.F.push_back({b, b + 1, b + 2});
  }
  ParticleSet set(1);
  set[0].mesh = finalize(path, std::move(raw), options);
  return set;
}

ParticleSet read_ascii(const std::string& path, std::string_view data, const ReadOptions& options) {
  Lexer lx(data);
  ParticleSet set;
  std::size_t facets_total = 0;
  const auto where = [&] { return "ASCII STL line " + std::to_string(lx.line()) + ": "; };
  const auto expect = [&](const char* keyword) {
    const auto tok = lx.next();
    if (tok.empty()) fail(path, where() + "unexpected end of file, expected '" + keyword + "'");
    if (!iequals(tok, keyword)) fail(path, where() + "expected '" + keyword + "', found " + quote(tok));
  };
  const auto number = [&]() {
    const auto tok = lx.next();
    if (tok.empty()) fail(path, where() + "unexpected end of file, expected a number");
    double v = 0;
    if (!parse_double(tok, v)) fail(path, where() + "malformed number " + quote(tok));
    return v;
  };
  while (!lx.at_end()) {
    const auto tok = lx.next();
    if (!iequals(tok, "solid")) fail(path, where() + "expected 'solid', found " + quote(tok));
    const std::size_t solid_line = lx.line();
    RawMesh raw;
    raw.name = std::string(lx.rest_of_line());
    std::size_t facet = 0;
    for (;;) {
      auto t = lx.next();
      if (t.empty())
        fail(path, "ASCII STL: missing 'endsolid' at end of file (solid opened on line " + std::to_string(solid_line) + ")");
      if (iequals(t, "endsolid")) {
        lx.rest_of_line();
        break;
      }
      if (!iequals(t, "facet")) fail(path, where() + "expected 'facet' or 'endsolid', found " + quote(t));
      expect("normal");
      for (int k = 0; k < 3; ++k) number();
      expect("outer");
      expect("loop");
      std::vector<std::int64_t> corners;
      std::size_t count = 0;
      for (;;) {
        t = lx.next();
        if (!iequals(t, "vertex")) break;
        double p[3];
        for (double& x : p) x = number();
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
          fail(path, where() + "facet " + std::to_string(facet) + " vertex " + std::to_string(count) +
                         " has a non-finite coordinate");
        const auto index = static_cast<std::int64_t>(raw.V.size() / 3);
        raw.V.insert(raw.V.end(), p, p + 3);
        corners.push_back(index);
        ++count;
      }
      if (t.empty()) fail(path, where() + "unexpected end of file, expected 'endloop'");
      if (!iequals(t, "endloop")) fail(path, where() + "expected 'endloop' or 'vertex', found " + quote(t));
      if (count < 3)
        fail(path, where() + "facet " + std::to_string(facet) + " has " + std::to_string(count) + " vertices, needs 3");
      expect("endfacet");
      add_fan(raw, corners.data(), count);
      ++facet;
    }
    facets_total += facet;
    if (!raw.F.empty()) {
      Particle particle;
      particle.name = raw.name;
      particle.mesh = finalize(path, std::move(raw), options);
      set.push_back(std::move(particle));
    }
  }
  if (set.empty()) fail(path, facets_total == 0 ? "no triangles in file (ASCII STL without facets)" : "no triangles in file");
  return set;
}

void append_float(std::string& out, float value) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, res.ptr);
}

float to_float(const std::string& path, double x) {
  const auto f = static_cast<float>(x);
  if (!std::isfinite(f)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    fail(path, std::string("cannot write: coordinate ") + buf + " exceeds STL's 32-bit float range");
  }
  return f;
}

} // namespace

bool looks_like_stl(std::string_view data) {
  return binary_size_matches(data) || (is_ascii_stl(data) && data.find("facet") != std::string_view::npos);
}

ParticleSet read_stl(const std::string& path, std::string_view data, const ReadOptions& options) {
  if (binary_size_matches(data)) return read_binary(path, data, options);
  if (is_ascii_stl(data)) return read_ascii(path, data, options);
  return read_binary(path, data, options);
}

void write_stl(const std::string& path, const Mesh& mesh, bool binary) {
  std::string out;
  const auto nf = mesh.F.rows();
  if (nf > std::numeric_limits<std::uint32_t>::max()) fail(path, "cannot write: too many faces for binary STL");
  if (binary) {
    out.reserve(header_size + facet_size * static_cast<std::size_t>(nf));
    std::string header = "grainshape binary STL";
    header.resize(80, ' ');
    out += header;
    store_le<std::uint32_t>(out, static_cast<std::uint32_t>(nf));
  } else {
    out += "solid grainshape\n";
  }
  for (Eigen::Index f = 0; f < nf; ++f) {
    float p[3][3];
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) p[c][k] = to_float(path, mesh.V(mesh.F(f, c), k));
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose();
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    n = len > 0 && std::isfinite(len) ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
    if (binary) {
      for (int k = 0; k < 3; ++k) store_le<float>(out, static_cast<float>(n[k]));
      for (auto& corner : p)
        for (float x : corner) store_le<float>(out, x);
      store_le<std::uint16_t>(out, 0);
    } else {
      out += "  facet normal ";
      for (int k = 0; k < 3; ++k) {
        append_float(out, static_cast<float>(n[k]));
        out += k < 2 ? ' ' : '\n';
      }
      out += "    outer loop\n";
      for (auto& corner : p) {
        out += "      vertex ";
        for (int k = 0; k < 3; ++k) {
          append_float(out, corner[k]);
          out += k < 2 ? ' ' : '\n';
        }
      }
      out += "    endloop\n  endfacet\n";
    }
  }
  if (!binary) out += "endsolid grainshape\n";
  write_file(path, out);
}

} // namespace grainshape::io_detail
