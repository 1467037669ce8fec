#pragma once
/// \file transforms.h
/// Rigid and scaling transforms of meshes. All return a new mesh; normals are transformed too.

#include "grainshape/core/mesh.h"

#include <Eigen/Core>

namespace grainshape {

/// x' = R x + t, applied to every vertex (normals: R n). R must be a rotation (orthonormal, det +1).
/// \throw InvalidInputError when R is not a rotation (tolerance 1e-9).
Mesh transformed(const Mesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

/// x' = x + t. \throw InvalidInputError when t is not finite.
Mesh translated(const Mesh& mesh, const Eigen::Vector3d& t);

/// x' = s (x − c) + c about the centre c (default the origin). \throw InvalidInputError when s ≤ 0 or not finite.
Mesh scaled(const Mesh& mesh, double s, const Eigen::Vector3d& c = Eigen::Vector3d::Zero());

/// The same surface wound the other way: each face (a, b, c) becomes (a, c, b), normals negated. A closed,
/// consistently oriented surface wound inward (negative signed volume) bounds the same solid as its
/// reversal, which is wound outward. Vertices and the order of faces are kept.
Mesh with_faces_reversed(const Mesh& mesh);

/// The rigid motion that puts a particle at its centroid in its principal frame, and its inverse.
/// x_principal = rotation · (x − translation); x = rotationᵀ · x_principal + translation.
struct PrincipalPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity(); ///< rows are the principal axes (ascending moments)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< the centroid in the original frame
};

/// Centroid and principal axes from mass_properties (closed mesh required).
/// \throw InvalidInputError / TopologyError as mass_properties (empty, non-finite or open mesh); the
/// same applies to centred, to_principal_axes and scaled_to_volume.
PrincipalPose principal_pose(const Mesh& mesh);

/// Translate so that the centroid (of the solid) is at the origin.
Mesh centred(const Mesh& mesh);

/// Translate to the centroid and rotate so that the principal axes of inertia are x, y, z with moments
/// ascending (x is the axis of least inertia = the longest direction). Returns the pose used in *pose.
Mesh to_principal_axes(const Mesh& mesh, PrincipalPose* pose = nullptr);

/// Scale about the centroid by (V_target / V)^(1/3) so that the volume becomes target_volume
/// (isochoric scaling, Angelidakis 2021 thesis §3). \throw InvalidInputError when target_volume ≤ 0
/// or the mesh's volume is not positive.
Mesh scaled_to_volume(const Mesh& mesh, double target_volume);

} // namespace grainshape
