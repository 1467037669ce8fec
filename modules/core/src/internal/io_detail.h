#pragma once
/// \file io_detail.h
/// Shared pieces of the mesh readers and writers (io*.cpp); not installed.

#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#include "grainshape/core/mesh.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace grainshape::io_detail {

/// Throws IOError("<path>: <what>"): every I/O message starts with the file name as the caller gave it.
[[noreturn]] void fail(const std::string& path, const std::string& what);

/// Appends "<path>: <what>" to options.warnings when the caller asked for warnings.
void warn(const ReadOptions& options, const std::string& path, const std::string& what);

/// The whole file; throws IOError when it is missing, a symlink loop, a directory or unreadable (not
/// when empty).
std::string read_file(const std::string& path);

/// Thrown by the glTF and 3MF readers for valid input outside the core geometry they read (Draco
/// compression, sparse accessors, ...): the dispatcher then hands the file to assimp. Not an Error, so
/// that it never escapes read_mesh.
class NotCoreGeometry : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Writes `bytes` to `path`, throwing IOError when the file cannot be created or written completely.
void write_file(const std::string& path, std::string_view bytes);

/// A mesh as the readers collect it, before validation and welding.
struct RawMesh {
  std::string name;
  std::vector<double> V;             ///< x y z per vertex
  std::vector<double> N;             ///< empty, or nx ny nz per vertex
  std::vector<std::array<std::int64_t, 3>> F; ///< zero-based, not yet range-checked
};

/// Appends the fan triangulation of a polygon (v0 v1 v2, v0 v2 v3, ...).
void add_fan(RawMesh& raw, const std::int64_t* corners, std::size_t count);

/// Validates (finite coordinates, indices in range, at least one triangle), welds when asked and converts.
Mesh finalize(const std::string& path, RawMesh raw, const ReadOptions& options);

/// Keeps only the vertices the faces use (for one particle out of a shared vertex list, OBJ groups).
RawMesh compact(const RawMesh& raw);

/// Throws InvalidInputError unless every face index is in range and every coordinate finite.
void validate_for_write(const std::string& path, const Mesh& mesh);

/// Shortest decimal that reads back as the same double (std::to_chars), appended to `out`.
void append_double(std::string& out, double value);
void append_int(std::string& out, long long value);

/// Parses a whole token as a double with std::from_chars (locale-independent, exact); accepts a
/// leading '+', "nan" and "inf" (rejected later as non-finite). False on malformed or out-of-range text.
bool parse_double(std::string_view token, double& value);
/// Parses a whole token as a signed integer. False on malformed or out-of-range text.
bool parse_int(std::string_view token, std::int64_t& value);

/// Quotes a token for an error message, shortened to a readable length.
std::string quote(std::string_view token);

/// Splits text into whitespace-separated tokens, keeping track of the line number.
class Lexer {
public:
  explicit Lexer(std::string_view text) : text_(text) {}
  /// Next token, or an empty view at end of input.
  std::string_view next();
  /// The rest of the current line (without the newline), trimmed; moves to the next line.
  std::string_view rest_of_line();
  [[nodiscard]] bool at_end();
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] std::size_t offset() const { return pos_; }

private:
  void skip_space();
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

/// Splits text into lines (handles \n, \r\n and \r).
class LineReader {
public:
  explicit LineReader(std::string_view text) : text_(text) {}
  /// False at end of input; otherwise sets `line` (without terminator) and advances.
  bool next(std::string_view& line);
  [[nodiscard]] std::size_t line_number() const { return line_; }
  [[nodiscard]] std::size_t offset() const { return pos_; }

private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

/// Whitespace-separated tokens of one line.
std::vector<std::string_view> split(std::string_view line);
std::string_view trim(std::string_view s);
std::string to_lower(std::string_view s);
/// Lower-case extension without the dot ("" when none).
std::string extension_of(const std::string& path);
/// File name without folder and extension, for particle names.
std::string stem_of(const std::string& path);

// Format readers and writers. Readers get the file content already read (non-empty).
ParticleSet read_stl(const std::string& path, std::string_view data, const ReadOptions& options);
/// `split_groups`: one particle per non-empty o/g group (vertices compacted), else one mesh with every vertex.
ParticleSet read_obj(const std::string& path, std::string_view data, const ReadOptions& options, bool split_groups);
Mesh read_ply(const std::string& path, std::string_view data, const ReadOptions& options);
Mesh read_off(const std::string& path, std::string_view data, const ReadOptions& options);
ParticleSet read_assimp(const std::string& path, const ReadOptions& options);
/// glTF 2.0, JSON (.gltf) or binary (.glb): one particle per node that holds a mesh (its primitives
/// merged), node transforms applied. \throw NotCoreGeometry (see above), IOError.
ParticleSet read_gltf(const std::string& path, std::string_view data, const ReadOptions& options);
/// True when the content starts with the GLB magic "glTF".
bool looks_like_glb(std::string_view data);
/// 3MF: one particle per build item (components flattened), transforms applied.
/// \throw NotCoreGeometry (see above), IOError.
ParticleSet read_3mf(const std::string& path, std::string_view data, const ReadOptions& options);

void write_stl(const std::string& path, const Mesh& mesh, bool binary);
void write_obj(const std::string& path, const Mesh& mesh, bool normals);
void write_ply(const std::string& path, const Mesh& mesh, bool binary, bool normals);
void write_off(const std::string& path, const Mesh& mesh, bool normals);
void write_assimp(const std::string& path, const Mesh& mesh, const std::string& format_id, bool normals);

/// True when the content looks like binary STL (size consistent with its triangle count) or ASCII STL.
bool looks_like_stl(std::string_view data);
/// True when the content starts with an OFF header (OFF, COFF, NOFF, CNOFF, optionally "BINARY").
bool looks_like_off(std::string_view data);
bool looks_like_obj(std::string_view data);

/// assimp's readable extensions (lower case, no dot) with importer names, and writable ones with the
/// exporter id to use for each extension.
struct AssimpFormat {
  std::string extension;
  std::string description;
  std::string export_id; ///< empty when assimp cannot write it
  bool readable = false;
};
std::vector<AssimpFormat> assimp_formats();

} // namespace grainshape::io_detail
