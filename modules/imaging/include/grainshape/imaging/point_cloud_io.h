#pragma once
/// \file point_cloud_io.h
/// Point clouds (laser scans, structured-light scans): reading XYZ and PLY files.
///
/// - XYZ `.xyz` / `.pwn`: one point per line, `x y z` or `x y z nx ny nz` (spaces, tabs or commas);
///   blank lines and lines starting with `#` or `//` are skipped. Every point line must have the same
///   number of values, at least 3. Extra columns (CloudCompare's `x y z r g b a`, scalar fields) are
///   ignored with a warning. A comment before the first point that names the columns
///   (`//X,Y,Z,R,G,B,Nx,Ny,Nz`) says where x, y, z and the normals are; without one, x y z are the first
///   three columns and a 6-column file holds normals unless columns 4-6 are all integers with some
///   above 1 (colours). PointCloudReadOptions overrides the normals' columns.
/// - PLY `.ply` (ASCII, binary little or big endian): the `vertex` element's x, y, z and, when all three
///   are present, nx, ny, nz (any scalar type); other properties and elements are skipped. A PLY file is a
///   point cloud when it has no `face` element or zero faces (is_point_cloud_path peeks at the header).
///
/// Normals need not be unit length or oriented: surface_reconstruction.h normalises and orients them.
/// Errors: IOError with a one-line message starting with the path, naming the line (XYZ, ASCII PLY) or
/// the vertex (binary PLY): missing file, wrong number of values, non-finite coordinates, counts larger
/// than the file, no points.

#include "grainshape/core/mesh.h"

#include <string>
#include <vector>

namespace grainshape::imaging {

struct PointCloud {
  Vertices points;  ///< n×3 coordinates (length units of the file)
  Vertices normals; ///< empty, or n×3 normals as given in the file (any length, any orientation)
  /// One line per kind of input read past (XYZ columns beyond x y z and normals, ASCII PLY values
  /// beyond the declared properties), each starting with the path.
  std::vector<std::string> warnings;

  [[nodiscard]] bool has_normals() const { return normals.rows() == points.rows() && points.rows() > 0; }
};

/// Where an XYZ file's normals are.
enum class XyzNormals {
  Auto,    ///< the columns a header comment names nx ny nz; else columns 4-6 of 6-column files (not colours)
  None,    ///< no normals (e.g. x y z r g b with colours in 0..1)
  Columns, ///< columns normal_column .. normal_column + 2 (zero-based)
};

struct PointCloudReadOptions {
  XyzNormals xyz_normals = XyzNormals::Auto;
  int normal_column = 3; ///< zero-based first normal column, for XyzNormals::Columns
};

/// True for .xyz and .pwn, and for a .ply file whose header declares no faces (the file is opened).
bool is_point_cloud_path(const std::string& path);

/// Read a point cloud; the format comes from the extension (.xyz, .pwn, .ply).
/// \throw IOError as described in the file comment (also when XyzNormals::Columns names columns the
///        points do not have).
PointCloud read_point_cloud(const std::string& path, const PointCloudReadOptions& options = {});

/// Write `x y z [nx ny nz]` lines with 17 significant digits (round-trips every double).
/// \throw IOError when the file cannot be written.
void write_xyz(const std::string& path, const PointCloud& cloud);

} // namespace grainshape::imaging
