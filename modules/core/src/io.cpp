// Format dispatch for read_mesh / read_particles / write_mesh, and the helpers every reader shares.
#include "grainshape/core/io.h"

#include "internal/io_detail.h"
#include "internal/weld.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <new>
#include <unordered_map>

namespace grainshape {
namespace io_detail {

void fail(const std::string& path, const std::string& what) { throw IOError(path + ": " + what); }

void warn(const ReadOptions& options, const std::string& path, const std::string& what) {
  if (options.warnings != nullptr) options.warnings->push_back(path + ": " + what);
}

std::string read_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  // status() reports ELOOP (and EACCES on a folder of the path) as an unknown type, which exists()
  // would call "not found".
  if (ec && ec.value() == ELOOP) fail(path, "symlink loop (too many levels of symbolic links)");
  if (ec && ec.value() != ENOENT && ec.value() != ENOTDIR) fail(path, "cannot access the file: " + ec.message());
  if (!fs::exists(status)) fail(path, "file not found");
  if (fs::is_directory(status)) fail(path, "is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) fail(path, "not a regular file (device, pipe or socket)");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) fail(path, std::string("cannot open for reading: ") + std::strerror(errno));
  std::string data;
  // One read into a buffer of the file's size (no regrowing copies of a large file); a file that grows
  // meanwhile is read on by the loop below.
  const auto expected = fs::file_size(path, ec);
  if (!ec && expected > 0) {
    data.resize(static_cast<std::size_t>(expected));
    data.resize(std::fread(data.data(), 1, data.size(), f.get()));
  }
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, f.get())) > 0) data.append(buffer, n);
  if (std::ferror(f.get())) fail(path, std::string("read error: ") + std::strerror(errno));
  return data;
}

void write_file(const std::string& path, std::string_view bytes) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) fail(path, std::string("cannot open for writing: ") + std::strerror(errno));
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() || std::fflush(f.get()) != 0)
    fail(path, std::string("write failed: ") + std::strerror(errno));
  std::FILE* raw = f.release();
  if (std::fclose(raw) != 0) fail(path, std::string("write failed on close: ") + std::strerror(errno));
}

void add_fan(RawMesh& raw, const std::int64_t* corners, std::size_t count) {
  for (std::size_t k = 1; k + 1 < count; ++k) raw.F.push_back({corners[0], corners[k], corners[k + 1]});
}

Mesh finalize(const std::string& path, RawMesh raw, const ReadOptions& options) {
  const std::size_t nv = raw.V.size() / 3;
  for (std::size_t i = 0; i < nv; ++i) {
    const double* p = &raw.V[3 * i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "vertex %zu has a non-finite coordinate (%g %g %g)", i, p[0], p[1], p[2]);
      fail(path, buf);
    }
  }
  if (raw.F.empty()) fail(path, nv == 0 ? "no triangles (and no vertices) in file" : "no triangles in file (" + std::to_string(nv) + " vertices, 0 faces)");
  if (nv > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    fail(path, "too many vertices (" + std::to_string(nv) + ") for 32-bit indices");
  for (std::size_t f = 0; f < raw.F.size(); ++f)
    for (auto idx : raw.F[f])
      if (idx < 0 || static_cast<std::size_t>(idx) >= nv)
        fail(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(idx) +
                       ", out of range (the file has " + std::to_string(nv) + " vertices)");
  if (raw.F.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    fail(path, "too many faces (" + std::to_string(raw.F.size()) + ")");

  bool keep_normals = options.keep_normals && raw.N.size() == raw.V.size() && nv > 0;
  for (std::size_t i = 0; keep_normals && i < raw.N.size(); ++i)
    if (!std::isfinite(raw.N[i])) keep_normals = false;

  std::vector<int> remap(nv);
  std::size_t out_count = nv;
  if (options.weld_identical) {
    // Equal coordinates (so -0.0 and +0.0 too) become one vertex, the first occurrence's, kept in order.
    const auto rep = internal::representatives(
        Eigen::Map<const Vertices>(raw.V.data(), static_cast<Eigen::Index>(nv), 3), 0.0);
    out_count = 0;
    for (std::size_t i = 0; i < nv; ++i) {
      if (rep[i] == static_cast<int>(i)) {
        if (out_count != i) {
          std::copy_n(&raw.V[3 * i], 3, &raw.V[3 * out_count]);
          if (keep_normals) std::copy_n(&raw.N[3 * i], 3, &raw.N[3 * out_count]);
        }
        remap[i] = static_cast<int>(out_count++);
      } else {
        remap[i] = remap[static_cast<std::size_t>(rep[i])]; // rep[i] < i: already placed
        if (keep_normals) {
          const double* a = &raw.N[3 * static_cast<std::size_t>(remap[i])];
          const double* b = &raw.N[3 * i];
          if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) keep_normals = false; // merged corners disagree
        }
      }
    }
  } else {
    for (std::size_t i = 0; i < nv; ++i) remap[i] = static_cast<int>(i);
  }

  Mesh mesh;
  mesh.V = Eigen::Map<const Vertices>(raw.V.data(), static_cast<Eigen::Index>(out_count), 3);
  if (keep_normals) mesh.N = Eigen::Map<const Vertices>(raw.N.data(), static_cast<Eigen::Index>(out_count), 3);
  mesh.F.resize(static_cast<Eigen::Index>(raw.F.size()), 3);
  for (std::size_t f = 0; f < raw.F.size(); ++f)
    for (int k = 0; k < 3; ++k)
      mesh.F(static_cast<Eigen::Index>(f), k) = remap[static_cast<std::size_t>(raw.F[f][static_cast<std::size_t>(k)])];
  return mesh;
}

RawMesh compact(const RawMesh& raw) {
  RawMesh out;
  out.name = raw.name;
  const bool normals = raw.N.size() == raw.V.size();
  std::unordered_map<std::int64_t, std::int64_t> map;
  out.F.reserve(raw.F.size());
  for (const auto& face : raw.F) {
    std::array<std::int64_t, 3> g{};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto idx = face[k];
      auto [it, inserted] = map.emplace(idx, static_cast<std::int64_t>(out.V.size() / 3));
      if (inserted) {
        if (idx < 0 || static_cast<std::size_t>(idx) >= raw.V.size() / 3) {
          // keep the bad index so that finalize() reports it
          it->second = idx < 0 ? idx : std::numeric_limits<std::int64_t>::max();
        } else {
          out.V.insert(out.V.end(), &raw.V[3 * static_cast<std::size_t>(idx)], &raw.V[3 * static_cast<std::size_t>(idx)] + 3);
          if (normals)
            out.N.insert(out.N.end(), &raw.N[3 * static_cast<std::size_t>(idx)], &raw.N[3 * static_cast<std::size_t>(idx)] + 3);
        }
      }
      g[k] = it->second;
    }
    out.F.push_back(g);
  }
  return out;
}

void validate_for_write(const std::string& path, const Mesh& mesh) {
  const auto nv = mesh.V.rows();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv)
        throw InvalidInputError(path + ": cannot write: face " + std::to_string(f) + " refers to vertex " +
                                std::to_string(mesh.F(f, k)) + ", out of range (mesh has " +
                                std::to_string(nv) + " vertices)");
  for (Eigen::Index i = 0; i < nv; ++i)
    if (!mesh.V.row(i).allFinite())
      throw InvalidInputError(path + ": cannot write: vertex " + std::to_string(i) + " has a non-finite coordinate");
}

void append_double(std::string& out, double value) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, res.ptr);
}

void append_int(std::string& out, long long value) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, res.ptr);
}

bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const auto res = std::from_chars(token.data(), token.data() + token.size(), value);
  return res.ec == std::errc() && res.ptr == token.data() + token.size();
}

bool parse_int(std::string_view token, std::int64_t& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const auto res = std::from_chars(token.data(), token.data() + token.size(), value);
  return res.ec == std::errc() && res.ptr == token.data() + token.size();
}

std::string quote(std::string_view token) {
  std::string s(token.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return "'" + s + (token.size() > 40 ? "...'" : "'");
}

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
} // namespace

void Lexer::skip_space() {
  while (pos_ < text_.size() && is_space(text_[pos_])) {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
  }
}

std::string_view Lexer::next() {
  skip_space();
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
  return text_.substr(start, pos_ - start);
}

std::string_view Lexer::rest_of_line() {
  const std::size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  auto s = trim(text_.substr(start, pos_ - start));
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
  return s;
}

bool Lexer::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = pos_;
  while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
  line = text_.substr(pos_, end - pos_);
  if (end < text_.size() && text_[end] == '\r') {
    ++end;
    if (end < text_.size() && text_[end] == '\n') ++end;
  } else if (end < text_.size()) {
    ++end;
  }
  pos_ = end;
  ++line_;
  return true;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::string extension_of(const std::string& path) {
  const std::filesystem::path p(path);
  std::string ext = p.extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  return to_lower(ext);
}

std::string stem_of(const std::string& path) { return std::filesystem::path(path).stem().string(); }

bool looks_like_obj(std::string_view data) {
  // A text file whose first meaningful lines are OBJ statements.
  LineReader lines(data.substr(0, 4096));
  std::string_view line;
  int statements = 0;
  while (lines.next(line) && statements < 5) {
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    const auto tokens = split(line);
    static const char* const keys[] = {"v", "vn", "vt", "f", "o", "g", "s", "usemtl", "mtllib", "l", "p", "vp"};
    if (std::find_if(std::begin(keys), std::end(keys), [&](const char* k) { return tokens[0] == k; }) == std::end(keys))
      return false;
    ++statements;
  }
  return statements > 0;
}

} // namespace io_detail

namespace {

using namespace io_detail;

enum class Format { Stl, Obj, Ply, Off, Gltf, ThreeMf, Assimp };

bool has_ply_magic(std::string_view data) {
  return data.size() >= 4 && data.substr(0, 3) == "ply" && (data[3] == '\n' || data[3] == '\r');
}

bool assimp_reads(const std::string& ext) {
  if (ext.empty()) return false;
  for (const auto& f : assimp_formats())
    if (f.extension == ext && f.readable) return true;
  return false;
}

/// Reads the file, checks it is non-empty and picks the reader: magic numbers first (a PLY or OFF file
/// with a wrong extension still reads), then the extension, then content sniffing for unknown extensions.
Format choose_reader(const std::string& path, const std::string& data) {
  if (data.empty()) fail(path, "empty file (0 bytes)");
  const std::string ext = extension_of(path);
  if (has_ply_magic(data)) return Format::Ply;
  if (ext != "obj" && looks_like_off(data)) return Format::Off;
  if (ext == "stl") return Format::Stl;
  if (ext == "obj") return Format::Obj;
  if (ext == "ply") return Format::Ply; // the PLY reader reports the missing magic
  if (ext == "off") return Format::Off;
  if (ext == "gltf" || ext == "glb" || looks_like_glb(data)) return Format::Gltf;
  if (ext == "3mf") return Format::ThreeMf;
  if (assimp_reads(ext)) return Format::Assimp;
  if (looks_like_stl(data)) return Format::Stl;
  if (looks_like_obj(data)) return Format::Obj;
  fail(path, ext.empty() ? "unknown file format: no extension and the content is not STL, OBJ, PLY or OFF"
                         : "unknown file format: extension '." + ext +
                               "' is not supported and the content is not STL, OBJ, PLY or OFF");
}

template <class F>
auto guarded(const std::string& path, F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    fail(path, "out of memory while reading (corrupt element counts?)");
  } catch (const std::length_error&) {
    fail(path, "out of memory while reading (corrupt element counts?)");
  } catch (const std::exception& e) {
    fail(path, std::string("unexpected error: ") + e.what());
  } catch (...) {
    fail(path, "unexpected error of unknown type");
  }
}

ParticleSet read_any(const std::string& path, const ReadOptions& options, bool split) {
  const std::string data = read_file(path);
  const Format format = choose_reader(path, data);
  switch (format) {
  case Format::Stl: return read_stl(path, data, options);
  case Format::Obj: return read_obj(path, data, options, split);
  case Format::Ply: {
    ParticleSet set(1);
    set[0].mesh = read_ply(path, data, options);
    return set;
  }
  case Format::Off: {
    ParticleSet set(1);
    set[0].mesh = read_off(path, data, options);
    return set;
  }
  case Format::Gltf:
  case Format::ThreeMf:
    try {
      return format == Format::Gltf ? read_gltf(path, data, options) : read_3mf(path, data, options);
    } catch (const NotCoreGeometry& e) {
      warn(options, path, std::string(e.what()) + "; read by assimp instead (32-bit float coordinates)");
      return read_assimp(path, options);
    }
  case Format::Assimp: return read_assimp(path, options);
  }
  fail(path, "internal error: no reader");
}

Mesh merge(const std::string& path, const ParticleSet& set, const ReadOptions& options) {
  if (set.size() == 1) return set.front().mesh;
  RawMesh raw;
  bool normals = true;
  for (const auto& p : set) normals = normals && p.mesh.has_normals();
  for (const auto& p : set) {
    const auto offset = static_cast<std::int64_t>(raw.V.size() / 3);
    for (Eigen::Index i = 0; i < p.mesh.V.rows(); ++i) {
      for (int k = 0; k < 3; ++k) raw.V.push_back(p.mesh.V(i, k));
      if (normals)
        for (int k = 0; k < 3; ++k) raw.N.push_back(p.mesh.N(i, k));
    }
    for (Eigen::Index f = 0; f < p.mesh.F.rows(); ++f)
      raw.F.push_back({offset + p.mesh.F(f, 0), offset + p.mesh.F(f, 1), offset + p.mesh.F(f, 2)});
  }
  return finalize(path, std::move(raw), options);
}

} // namespace

Mesh read_mesh(const std::string& path, const ReadOptions& options) {
  return guarded(path, [&] {
    const ParticleSet set = read_any(path, options, false);
    return merge(path, set, options);
  });
}

ParticleSet read_particles(const std::string& path, const ReadOptions& options) {
  return guarded(path, [&] {
    ParticleSet set = read_any(path, options, true);
    const std::string stem = stem_of(path);
    for (std::size_t i = 0; i < set.size(); ++i) {
      set[i].source = path;
      if (set[i].name.empty()) set[i].name = set.size() == 1 ? stem : stem + " " + std::to_string(i);
    }
    return set;
  });
}

void write_mesh(const std::string& path, const Mesh& mesh, const WriteOptions& options) {
  validate_for_write(path, mesh);
  const std::string ext = extension_of(path);
  const bool normals = options.write_normals && mesh.has_normals();
  const bool ascii = options.encoding == Encoding::Ascii;
  guarded(path, [&] {
    if (ext == "stl") return write_stl(path, mesh, !ascii);
    if (ext == "obj") return write_obj(path, mesh, normals);
    if (ext == "ply") return write_ply(path, mesh, !ascii, normals);
    if (ext == "off") return write_off(path, mesh, normals);
    for (const auto& f : assimp_formats())
      if (f.extension == ext && !f.export_id.empty()) return write_assimp(path, mesh, f.export_id, normals);
    fail(path, ext.empty() ? "cannot write: no file extension to choose the format from"
                           : "cannot write: unknown or read-only format '." + ext + "'");
  });
}

std::vector<FileFormat> supported_formats() {
  std::map<std::string, FileFormat> formats;
  const auto ours = [&](const char* ext, const char* description, bool dbl) {
    formats[ext] = FileFormat{ext, description, true, true, dbl, "grainshape"};
  };
  ours("stl", "Stereolithography, ASCII and binary (32-bit float coordinates)", false);
  ours("obj", "Wavefront OBJ (exact doubles: shortest round-trip decimals, at most 17 digits)", true);
  ours("ply", "Stanford polygon file, ASCII and binary (64-bit double coordinates)", true);
  ours("off", "Object File Format (exact doubles: shortest round-trip decimals, at most 17 digits)", true);
  // Read by our double-precision readers, written by assimp (32-bit floats): no exact round trip.
  for (const char* ext : {"3mf", "glb", "gltf"})
    formats[ext] = FileFormat{ext, "", true, false, false, "grainshape/assimp"};
  formats["3mf"].description = "3D Manufacturing Format (read: core geometry in double precision; written by assimp)";
  formats["glb"].description = "glTF 2.0 binary (read: core geometry in double precision; written by assimp)";
  formats["gltf"].description = "glTF 2.0 JSON (read: core geometry in double precision; written by assimp)";
  for (const auto& f : assimp_formats()) {
    if (auto it = formats.find(f.extension); it != formats.end()) {
      if (it->second.backend == "grainshape/assimp") it->second.writable = !f.export_id.empty();
      continue;
    }
    formats[f.extension] = FileFormat{f.extension, f.description, f.readable, !f.export_id.empty(), false, "assimp"};
  }
  std::vector<FileFormat> out;
  out.reserve(formats.size());
  for (auto& [ext, f] : formats) out.push_back(std::move(f));
  return out;
}

} // namespace grainshape
