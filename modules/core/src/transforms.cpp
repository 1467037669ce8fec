#include "grainshape/core/transforms.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"

#include <Eigen/LU>

#include <cmath>
#include <sstream>
#include <string>

namespace grainshape {
namespace {

constexpr double kRotationTolerance = 1e-9;

void require_finite(const Eigen::Vector3d& v, const char* what, const char* function) {
  if (!v.allFinite()) {
    std::ostringstream msg;
    msg << function << ": " << what << " must be finite (got " << v.transpose() << ")";
    throw InvalidInputError(msg.str());
  }
}

/// Applies x' = A x + t to the vertices and n' = A n to the normals (A orthogonal or A = s·I).
Mesh apply(const Mesh& mesh, const Eigen::Matrix3d& A, const Eigen::Vector3d& t, bool rotate_normals) {
  Mesh out = mesh;
  out.V = (mesh.V * A.transpose()).rowwise() + t.transpose();
  if (rotate_normals && mesh.N.rows() > 0) out.N = mesh.N * A.transpose();
  return out;
}

} // namespace

Mesh transformed(const Mesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  if (!R.allFinite()) throw InvalidInputError("transformed: rotation matrix has non-finite entries");
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = R.determinant();
  if (orthogonality > kRotationTolerance || std::abs(det - 1.0) > kRotationTolerance) {
    std::ostringstream msg;
    msg << "transformed: R is not a rotation (max |RᵀR − I| = " << orthogonality << ", det R = " << det
        << ", tolerance " << kRotationTolerance << ")";
    throw InvalidInputError(msg.str());
  }
  require_finite(t, "translation", "transformed");
  return apply(mesh, R, t, true);
}

Mesh translated(const Mesh& mesh, const Eigen::Vector3d& t) {
  require_finite(t, "translation", "translated");
  Mesh out = mesh;
  out.V = mesh.V.rowwise() + t.transpose();
  return out;
}

Mesh scaled(const Mesh& mesh, double s, const Eigen::Vector3d& c) {
  if (!std::isfinite(s) || s <= 0.0) {
    throw InvalidInputError("scaled: scale factor must be positive and finite (got " + std::to_string(s) + ")");
  }
  require_finite(c, "centre", "scaled");
  // Uniform positive scaling leaves unit normals unchanged.
  Mesh out = mesh;
  out.V = ((mesh.V.rowwise() - c.transpose()) * s).rowwise() + c.transpose();
  return out;
}

Mesh with_faces_reversed(const Mesh& mesh) {
  Mesh out = mesh;
  out.F.col(1).swap(out.F.col(2));
  if (out.has_normals()) out.N = -out.N;
  return out;
}

PrincipalPose principal_pose(const Mesh& mesh) {
  const MassProperties mp = mass_properties(mesh);
  PrincipalPose pose;
  pose.rotation = mp.principal_axes.transpose();
  pose.translation = mp.centroid;
  return pose;
}

Mesh centred(const Mesh& mesh) {
  const MassProperties mp = mass_properties(mesh);
  Mesh out = mesh;
  out.V = mesh.V.rowwise() - mp.centroid.transpose();
  return out;
}

Mesh to_principal_axes(const Mesh& mesh, PrincipalPose* pose) {
  const PrincipalPose p = principal_pose(mesh);
  if (pose != nullptr) *pose = p;
  Mesh out = mesh;
  out.V = (mesh.V.rowwise() - p.translation.transpose()) * p.rotation.transpose();
  if (mesh.N.rows() > 0) out.N = mesh.N * p.rotation.transpose();
  return out;
}

Mesh scaled_to_volume(const Mesh& mesh, double target_volume) {
  if (!std::isfinite(target_volume) || target_volume <= 0.0) {
    throw InvalidInputError("scaled_to_volume: target volume must be positive and finite (got " +
                            std::to_string(target_volume) + ")");
  }
  const MassProperties mp = mass_properties(mesh);
  if (!(mp.volume > 0.0)) {
    throw InvalidInputError("scaled_to_volume: the mesh's volume is not positive (" + std::to_string(mp.volume) +
                            "); is it oriented inward or degenerate?");
  }
  return scaled(mesh, std::cbrt(target_volume / mp.volume), mp.centroid);
}

} // namespace grainshape
