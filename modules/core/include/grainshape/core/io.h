#pragma once
/// \file io.h
/// Reading and writing surface meshes.
///
/// STL (ASCII and binary), OBJ, PLY (ASCII and binary, float or double) and OFF are read and written by
/// grainshape's own double-precision code: OBJ, PLY and OFF round-trip every double exactly (17
/// significant digits, or binary double for PLY). glTF 2.0 (.gltf, .glb) and 3MF are read by our own
/// double-precision readers for their core geometry (docs/core.md lists what is read, ignored and
/// refused), with assimp as the fallback for what they do not cover (e.g. Draco-compressed glTF); they
/// are written by assimp. Every other format assimp 5.2 knows (COLLADA, FBX, X3D, 3DS, ...) goes
/// through assimp, which stores coordinates as 32-bit floats.
/// Every reader welds coincident vertices so that STL and the assimp formats give a shared-vertex mesh.
///
/// Errors: every problem is an IOError whose one-line message starts with the path as given, e.g.
/// "grain.stl: truncated binary STL: header says 1200 triangles, file holds 731". Vertex and face
/// numbers in messages are zero-based positions in the file (OBJ messages also give the line).
/// Element counts are checked against the file size before anything is allocated. Degenerate but
/// well-formed meshes (collinear, duplicated faces, open, non-manifold, inverted) are not read errors.
///
/// assimp caveats (5.2): FBX is written as ASCII FBX, because assimp cannot read back its own binary
/// FBX; STEP (.stp) is written but assimp reads .stp only as IFC; its pbrt exporter is not offered
/// (it prints to stderr). assimp's importers are less robust than ours against corrupt files: a few
/// corrupt X3D/3MF files abort inside assimp itself.

#include "grainshape/core/mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace grainshape {

struct ReadOptions {
  /// Weld vertices with bit-identical coordinates (STL stores every corner separately); -0.0 and +0.0
  /// count as identical. Unreferenced vertices are kept.
  bool weld_identical = true;
  /// Keep per-vertex normals from the file when it has them (PLY nx/ny/nz, OBJ vn, NOFF, assimp); they
  /// are dropped (N left empty) when welding would merge vertices with different normals, or when an
  /// OBJ vertex is used with different or missing vn.
  bool keep_normals = false;
  /// Read assimp formats in a forked child process, so that a crash inside assimp on a corrupt file
  /// becomes an IOError instead of ending the caller (Debian's assimp 5.2 has such crashes). Turn off
  /// only where fork() is unsafe (e.g. while other threads hold locks).
  bool isolate_assimp = true;
  /// When not null, the readers append one line per kind of input they read past (values beyond a PLY
  /// line's declared properties, OBJ references to undefined normals or texture coordinates, glTF/3MF
  /// parts that are not core geometry, a fallback to assimp), each starting with the path. Null: such
  /// input is still skipped, silently.
  std::vector<std::string>* warnings = nullptr;
};

/// Read a triangle mesh; polygons are fan-triangulated; the format comes from the extension
/// (case-insensitive), and STL/PLY/OFF/OBJ are also recognised by content.
/// \throw IOError naming the file and the problem (missing, a symlink loop, empty, truncated, malformed,
///        NaN/Inf coordinates, face index out of range, no triangles).
Mesh read_mesh(const std::string& path, const ReadOptions& options = {});

/// Every mesh of a file that holds several (assimp scenes with node transforms applied, OBJ o/g groups,
/// ASCII STL solids) as separate particles; a single-mesh file gives one particle. Names come from the
/// file where it has them, else "<file stem>" or "<file stem> <i>"; `source` is `path`.
/// \throw IOError as read_mesh.
ParticleSet read_particles(const std::string& path, const ReadOptions& options = {});

/// The vertices of a PLY file, with or without faces (a point cloud is a PLY with only a vertex
/// element). Same parser as read_mesh's PLY reader: ASCII (one entry per line) and binary of either
/// byte order, any scalar type, extra properties skipped; no welding.
struct PlyVertices {
  Vertices V;              ///< x y z per vertex, in file order
  Vertices N;              ///< nx ny nz per vertex when the file has all three, else empty
  std::uint64_t faces = 0; ///< number of faces the header declares (they are not read)
  /// One line per kind of input read past (ASCII PLY values beyond the declared properties), each
  /// starting with the path.
  std::vector<std::string> warnings;
};
/// \throw IOError naming the file and the problem (missing, truncated, malformed, no vertex element,
///        0 vertices, a non-finite coordinate).
PlyVertices read_ply_vertices(const std::string& path);
/// The number of faces a PLY header declares, reading only the header (its first 64 KiB).
/// \throw IOError when the file is missing or its header malformed.
std::uint64_t ply_face_count(const std::string& path);

enum class Encoding { Default, Ascii, Binary };

struct WriteOptions {
  /// ASCII or binary where the format has both (STL, PLY); Default = binary STL, binary PLY.
  Encoding encoding = Encoding::Default;
  /// Write per-vertex normals when the mesh has them and the format allows.
  bool write_normals = true;
};

/// Write a mesh; the format comes from the extension (case-insensitive). OBJ, ASCII PLY and OFF hold the
/// shortest decimal that reads back as the same double; binary PLY holds little-endian doubles; STL and
/// the assimp formats hold 32-bit floats.
/// \throw IOError when the format is unknown/not writable or the file cannot be written.
/// \throw InvalidInputError when the mesh has face indices out of range or non-finite coordinates.
void write_mesh(const std::string& path, const Mesh& mesh, const WriteOptions& options = {});

/// One file format as grainshape sees it.
struct FileFormat {
  std::string extension;   ///< lower case, without dot, e.g. "ply"
  std::string description; ///< e.g. "Stanford polygon file"
  bool readable = false;
  bool writable = false;
  bool double_precision = false; ///< coordinates round-trip as 64-bit doubles
  std::string backend;           ///< "grainshape" or "assimp"
};

/// All formats that can be read or written, sorted by extension (`grainshape --formats`).
std::vector<FileFormat> supported_formats();

} // namespace grainshape
