#pragma once
/// \file signed_distance_grid.h
/// Signed distance to a closed triangle surface, at points and sampled on a regular grid: the discrete
/// level set of LS-DEM (Kawamoto et al. 2016; YADE's LevelSet, Duriez & Galusinski 2021; thesis §7.3.4).
///
/// |φ(p)| is the exact Euclidean distance from p to the nearest point of any triangle (CGAL AABB tree);
/// the sign is that of the generalised winding number w(p) = Σ Ω_f(p) / 4π (Jacobson et al. 2013; the
/// solid angle Ω_f of each triangle by Van Oosterom & Strackee 1983): φ < 0 inside (w > ½), φ > 0 outside.
/// On a grid the winding number is evaluated only where the sign cannot be inferred: a grid point whose
/// distance exceeds the spacing h has no surface within h, so all six of its neighbours share its sign,
/// and the sign is propagated from such points (docs/export.md, "YADE level sets").

#include "grainshape/core/mesh.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace grainshape {

/// Distance queries on one surface; keeps the AABB tree (build once, query many times).
class MeshSignedDistance {
public:
  /// \pre mesh closed (every edge in two faces) and outward oriented (positive enclosed volume).
  /// \throw InvalidInputError (empty, non-finite, bad indices), TopologyError (open, or non-positive volume).
  explicit MeshSignedDistance(const Mesh& mesh);
  ~MeshSignedDistance();
  MeshSignedDistance(MeshSignedDistance&&) noexcept;
  MeshSignedDistance& operator=(MeshSignedDistance&&) noexcept;

  /// Distance from p to the surface (length units of the mesh), exact up to rounding.
  [[nodiscard]] double unsigned_distance(const Eigen::Vector3d& p) const;
  /// The nearest point of the surface to p.
  [[nodiscard]] Eigen::Vector3d closest_point(const Eigen::Vector3d& p) const;
  /// Generalised winding number: 1 inside, 0 outside a closed outward surface (dimensionless).
  [[nodiscard]] double winding_number(const Eigen::Vector3d& p) const;
  /// unsigned_distance with the sign of ½ − winding_number (negative inside).
  [[nodiscard]] double signed_distance(const Eigen::Vector3d& p) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct SignedDistanceGridOptions {
  /// Grid spacing h (length units of the mesh). If ≤ 0: h = d_eq / cells_per_d_eq, with
  /// d_eq = (6V/π)^(1/3) the volume-equivalent sphere diameter.
  double spacing = 0;
  /// Cells per equivalent diameter when spacing ≤ 0 (dimensionless, > 0).
  double cells_per_d_eq = 20;
  /// Whole cells of margin between the surface's bounding box and the grid's boundary on each side
  /// (≥ 1, so that the zero level set is closed inside the grid).
  int padding = 2;
  /// Refuse grids with more points than this (memory: 8 bytes per point).
  std::int64_t max_points = 50'000'000;
};

/// φ sampled on points origin + h·(i, j, k), i < size[0], j < size[1], k < size[2]. The grid is centred
/// on the surface's bounding box.
struct SignedDistanceGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< the point (0, 0, 0), length
  double spacing = 0;                               ///< h, length
  std::array<int, 3> size{0, 0, 0};                 ///< points per axis
  /// φ at (i, j, k), stored with x slowest: values[(i·size[1] + j)·size[2] + k] (YADE's distField[i][j][k]).
  std::vector<double> values;
  std::int64_t winding_queries = 0; ///< points whose sign needed the winding number

  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(i) * size[1] + j) * size[2] + k;
  }
  [[nodiscard]] double value(int i, int j, int k) const { return values[index(i, j, k)]; }
  [[nodiscard]] Eigen::Vector3d point(int i, int j, int k) const { return origin + spacing * Eigen::Vector3d(i, j, k); }
};

/// The signed distance of `mesh` on a regular grid (see the file comment for the method).
/// \throw InvalidInputError (as MeshSignedDistance; non-finite or non-positive spacing or cells_per_d_eq,
/// padding < 1, more than max_points points), TopologyError (as MeshSignedDistance).
SignedDistanceGrid signed_distance_grid(const Mesh& mesh, const SignedDistanceGridOptions& options = {});

/// Trilinear interpolation of the grid at p (Kawamoto et al. 2016, eq. 1); p is clamped into the grid.
double interpolate(const SignedDistanceGrid& grid, const Eigen::Vector3d& p);

} // namespace grainshape
