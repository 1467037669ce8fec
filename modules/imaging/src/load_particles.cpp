#include "grainshape/imaging/load_particles.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#include "grainshape/core/remove_unreferenced.h"
#include "grainshape/imaging/image_io.h"
#include "grainshape/imaging/label_surfaces_streamed.h"
#include "grainshape/imaging/tet_mesh_io.h"

#include <utility>

namespace grainshape::imaging {
namespace {

// The library's messages start with the path; add it where one does not (e.g. a reconstruction error).
[[noreturn]] void rethrow_with_path(const std::string& path) {
  try {
    throw;
  } catch (const Error& e) {
    const std::string m = e.what();
    if (m.rfind(path, 0) == 0) throw;
    if (dynamic_cast<const SolverError*>(&e)) throw SolverError(path + ": " + m);
    if (dynamic_cast<const TopologyError*>(&e)) throw TopologyError(path + ": " + m);
    if (dynamic_cast<const InvalidInputError*>(&e)) throw InvalidInputError(path + ": " + m);
    throw IOError(path + ": " + m);
  }
}

void read_image(const std::string& path, const LoadParticlesOptions& o, ParticleInput& out) {
  ImageReadOptions read;
  read.voxel_size = o.voxel_size;
  StreamedLabelSurfaceResult streamed = label_surfaces_streamed(path, read, o.surfaces);
  for (LabelSurface& s : streamed.surfaces) {
    ParticleInfo info;
    info.image = ImageParticleInfo{s.statistics, s.voxel_volume, s.mesh_volume, s.method, s.under_resolved,
                                   streamed.voxel_size};
    out.info.push_back(std::move(info));
    out.particles.push_back(Particle{path, "label " + std::to_string(s.statistics.label), std::move(s.mesh)});
  }
  if (out.particles.empty()) throw IOError(path + ": no labels to mesh (all background, filtered or below --min-voxels)");
}

void read_tets(const std::string& path, ParticleInput& out) {
  const TetMesh tets = read_tet_mesh(path);
  TetBoundaryResult r = tet_mesh_boundaries(tets);
  for (TetBody& b : r.bodies) {
    ParticleInfo info;
    info.tet = TetParticleInfo{tets.element_type, b.tetrahedra, b.tet_volume, b.surface_volume, r.inverted_repaired,
                               r.unused_nodes};
    out.info.push_back(std::move(info));
    out.particles.push_back(Particle{path, b.name, std::move(b.surface)});
  }
}

void read_cloud(const std::string& path, const LoadParticlesOptions& o, ParticleInput& out) {
  PointCloud cloud = read_point_cloud(path, o.cloud);
  out.warnings.insert(out.warnings.end(), cloud.warnings.begin(), cloud.warnings.end());
  Reconstruction r = reconstruct_surface(cloud, o.reconstruction);
  ParticleInfo info;
  info.cloud = CloudParticleInfo{cloud.points.rows(), o.reconstruction.method, r.normals_estimated, r.unoriented_normals,
                                 r.holes_filled, r.unused_points, r.max_distance, r.rms_distance, r.volume};
  out.info.push_back(std::move(info));
  out.particles.push_back(Particle{path, "reconstruction", std::move(r.mesh)});
}

} // namespace

std::string to_string(InputKind kind) {
  switch (kind) {
  case InputKind::Mesh: return "mesh";
  case InputKind::Image: return "image";
  case InputKind::TetMesh: return "tet_mesh";
  case InputKind::PointCloud: return "point_cloud";
  }
  return "mesh";
}

InputKind input_kind(const std::string& path) {
  if (is_image_path(path)) return InputKind::Image;
  if (is_tet_mesh_path(path)) return InputKind::TetMesh;
  if (is_point_cloud_path(path)) return InputKind::PointCloud;
  return InputKind::Mesh;
}

ParticleInput load_particles(const std::string& path, const LoadParticlesOptions& options) {
  ParticleInput out;
  try {
    out.kind = input_kind(path);
    switch (out.kind) {
    case InputKind::Image: read_image(path, options, out); break;
    case InputKind::TetMesh: read_tets(path, out); break;
    case InputKind::PointCloud: read_cloud(path, options, out); break;
    case InputKind::Mesh: {
      ReadOptions read;
      read.warnings = &out.warnings;
      out.particles = grainshape::read_particles(path, read);
      out.info.resize(out.particles.size());
      break;
    }
    }
  } catch (const Error&) {
    rethrow_with_path(path);
  }
  if (out.particles.empty()) throw IOError(path + ": no particles in file");
  for (std::size_t i = 0; i < out.particles.size(); ++i) {
    Particle& p = out.particles[i];
    if (p.source.empty()) p.source = path;
    if (options.remove_isolated_vertices) out.info[i].isolated_vertices_removed = remove_unreferenced(p.mesh);
  }
  return out;
}

} // namespace grainshape::imaging
