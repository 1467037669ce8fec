#pragma once
/// \file load_particles.h
/// One loader for every kind of particle input: a path becomes particles plus, per particle, where it came
/// from. What a path is follows from its extension (and, for .ply, its header):
///
/// | input | extensions | particles | provenance |
/// |---|---|---|---|
/// | surface mesh | .stl .obj .ply (with faces) .off .gltf .glb .3mf and the assimp formats | each mesh of the file | — |
/// | labelled image | .tif .tiff .mhd .mha .nrrd .nhdr, a folder of TIFF slices | one per label, "label N" | ImageParticleInfo |
/// | tetrahedral mesh | .msh .inp .vtk .vtu | one per body (region, then connected part) | TetParticleInfo |
/// | point cloud | .xyz .pwn, .ply without faces | one, "reconstruction" | CloudParticleInfo |
///
/// Images are meshed streamed (label_surfaces_streamed.h: memory near one slice plus the open labels'
/// boxes, not the whole image); point clouds are reconstructed (surface_reconstruction.h).

#include "grainshape/core/mesh.h"
#include "grainshape/imaging/label_surfaces.h"
#include "grainshape/imaging/point_cloud_io.h"
#include "grainshape/imaging/surface_reconstruction.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace grainshape::imaging {

enum class InputKind { Mesh, Image, TetMesh, PointCloud };

/// "mesh", "image", "tet_mesh", "point_cloud".
std::string to_string(InputKind kind);

/// What `path` would be read as (opens .ply files to look at the header; a folder is a TIFF stack).
InputKind input_kind(const std::string& path);

struct LoadParticlesOptions {
  // Labelled images.
  std::optional<Eigen::Vector3d> voxel_size; ///< replaces the file's voxel size (each > 0)
  LabelSurfaceOptions surfaces;              ///< min_voxels, labels, background, surface placement
  // Point clouds.
  PointCloudReadOptions cloud;           ///< where XYZ files keep their normals
  ReconstructionOptions reconstruction;  ///< method and neighbours
  /// Remove the vertices no face refers to from every particle (remove_unreferenced), counting them in
  /// ParticleInfo::isolated_vertices_removed: they are not part of the surface, yet they would enter its
  /// bounding box, hull and boxes.
  bool remove_isolated_vertices = true;
};

/// A particle from a labelled image.
struct ImageParticleInfo {
  LabelStatistics statistics;
  double voxel_volume = 0; ///< voxel_count × voxel volume (length³)
  double mesh_volume = 0;  ///< enclosed volume of the surface (length³)
  SurfaceMethod surface = SurfaceMethod::Smooth;
  bool under_resolved = false; ///< fewer than under_resolved_voxels voxels
  Eigen::Vector3d voxel_size = Eigen::Vector3d::Ones(); ///< as used (file or option)
};

/// A body of a tetrahedral mesh.
struct TetParticleInfo {
  std::string element_type;          ///< as read (e.g. "C3D4", "tetra10")
  std::int64_t tetrahedra = 0;
  double tet_volume = 0, surface_volume = 0; ///< length³
  std::int64_t inverted_repaired = 0;        ///< of the whole file
  std::int64_t unused_nodes = 0;             ///< of the whole file
};

/// The surface reconstructed from a point cloud.
struct CloudParticleInfo {
  std::int64_t points = 0;
  ReconstructionMethod method = ReconstructionMethod::AdvancingFront;
  bool normals_estimated = false;
  std::int64_t unoriented_normals = 0, holes_filled = 0, unused_points = 0;
  double max_distance = 0, rms_distance = 0, mesh_volume = 0;
};

/// Where one particle came from.
struct ParticleInfo {
  std::optional<ImageParticleInfo> image; ///< set for labelled images
  std::optional<TetParticleInfo> tet;     ///< set for tetrahedral meshes
  std::optional<CloudParticleInfo> cloud; ///< set for point clouds
  std::int64_t isolated_vertices_removed = 0;
};

struct ParticleInput {
  InputKind kind = InputKind::Mesh;
  ParticleSet particles;          ///< never empty; source = the path
  std::vector<ParticleInfo> info; ///< one per particle
  /// What the readers skipped or repaired, each a one-line message starting with the path.
  std::vector<std::string> warnings;
};

/// Read `path` as input_kind() says.
/// \throw IOError, InvalidInputError, TopologyError or SolverError whose message starts with the path;
///        IOError when the input holds no particle (e.g. every label below min_voxels).
ParticleInput load_particles(const std::string& path, const LoadParticlesOptions& options = {});

} // namespace grainshape::imaging
