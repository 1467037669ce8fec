#pragma once
// Shared by the exporters: unit scaling, the principal-frame convention, number formatting, file writing
// and the face structure of convex polytopes.
#include "grainshape/clump/clump.h"
#include "grainshape/clump/union_properties.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/mesh.h"
#include "grainshape/export/export_options.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace grainshape::internal {

/// A clump ready to write: spheres in output units and in the written frame, its exact union properties
/// there (options' density), and the report entry.
struct PreparedClump {
  Clump clump;
  UnionProperties props;
  ExportedParticle info;
};
/// `templates_only`: the format cannot place particles, so original_pose is ignored.
PreparedClump prepare_clump(const Clump& clump, const ExportOptions& options, const std::string& name,
                            bool templates_only);

struct PreparedMesh {
  Mesh mesh;
  MassProperties props;
  ExportedParticle info;
};
/// \throw TopologyError / InvalidInputError as mass_properties (the mesh must be closed).
PreparedMesh prepare_mesh(const Mesh& mesh, const ExportOptions& options, const std::string& name,
                          bool templates_only);

/// `name_<index+1>` when there are several items, `name` alone for one.
std::string item_name(const ExportOptions& options, std::size_t index, std::size_t count);

/// Shortest decimal that reads back as the same double (%.17g); "-0" is written as "0".
std::string fmt(double value);

/// Write `text` to `path`. \throw IOError naming the path when it cannot be written completely.
void write_text(const std::string& path, const std::string& text);

/// Read a whole file. \throw IOError naming the path.
std::string read_text(const std::string& path);

/// Lines split on '\n' ('\r' stripped).
std::vector<std::string> split_lines(const std::string& text);
/// Whitespace- (and optionally comma-) separated tokens.
std::vector<std::string> tokens(const std::string& line, bool commas = false);
/// The commands of an Itasca (PFC3D, 3DEC) data file: `;` comments stripped, lines ending in `...`
/// joined to the next, empty commands dropped. \throw IOError naming the path.
std::vector<std::string> itasca_commands(const std::string& path);
/// Parse a double; \throw IOError "<path>: line <n>: ..." when malformed.
double parse_double(const std::string& token, const std::string& path, std::size_t line);
/// Append the sphere of tokens x, y, z, r (at least four) of line `line` to `clump`.
/// \throw IOError as parse_double; InvalidInputError as Clump::add.
void add_sphere(Clump& clump, const std::vector<std::string>& t, const std::string& path, std::size_t line);

/// A convex polytope with its planar faces merged (coplanar hull triangles joined into one polygon).
struct ConvexPolytope {
  Vertices V;                           ///< hull vertices
  std::vector<std::vector<int>> faces;  ///< polygons, counter-clockwise seen from outside
  std::vector<Eigen::Vector3d> normals; ///< unit outward normal of each face
  std::vector<double> offsets;          ///< plane distance: n·x = offset for x on the face
};
/// The convex hull of the mesh's vertices with merged faces.
ConvexPolytope convex_polytope(const Mesh& mesh);

/// prepare_mesh, but a non-convex particle is replaced by its convex hull (re-posed in the hull's own
/// principal frame) and a warning is added: for engines whose bodies are convex.
PreparedMesh prepare_convex(const Mesh& mesh, const ExportOptions& options, const std::string& name,
                            bool templates_only, std::vector<std::string>& warnings);

/// Relative volume deficit 1 − V/V_hull (0 for a convex particle).
double non_convexity(const Mesh& mesh);

} // namespace grainshape::internal
