#pragma once
// Fields whose level sets respect a binary voxel set: the vertex positions of the
// smooth label surfaces (label_surfaces.h, SurfaceMethod::ThinPlate).

#include "grainshape/imaging/label_surfaces.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace grainshape::imaging::internal {

/// A label's voxels on a box of the voxel-centre lattice: `inside[i + n0*(j + n1*k)]`, x fastest, is 1 at
/// the label's voxels, 2 at another (non-background) label's and 0 elsewhere.
struct BinaryGrid {
  std::array<std::int64_t, 3> n{0, 0, 0};
  std::vector<std::uint8_t> inside;
  [[nodiscard]] std::int64_t size() const { return n[0] * n[1] * n[2]; }
  [[nodiscard]] std::int64_t at(std::int64_t i, std::int64_t j, std::int64_t k) const { return i + n[0] * (j + n[1] * k); }
};

/// The ThinPlate field (label_surfaces.h): f > 0 exactly at inside points and f < 0 exactly at the
/// others (the sign pattern of the set is kept, so marching tetrahedra on f has the staircase's
/// topology), minimising the discrete thin-plate energy sum |Hess f|^2 over a band of `band` lattice
/// steps around the boundary subject to f >= 1 inside and f <= -1 outside (Lempitsky 2010, "Surface
/// extraction from binary volumes with higher-order smoothness", CVPR), by accelerated projected gradient
/// (FISTA, Beck & Teboulle 2009, with the adaptive restart of O'Donoghue & Candes 2015), started from the
/// blurred indicator. Second differences use the physical spacing `h`. Where the label touches another
/// label (a point of kind 1 and one of kind 2 are 26-neighbours), f is fixed to +1 and -1 at both, so
/// touching labels' surfaces meet at the edge midpoints and never cross. Points outside the band are set
/// to +-(large) by sign. Deterministic (sequential, fixed order).
std::vector<double> smooth_indicator(const BinaryGrid& grid, const Eigen::Vector3d& h, const SmoothSurfaceOptions& options);

/// The Gaussian-blurred indicator of `grid` (sigma in voxels along each axis, truncated at 3 sigma, zero
/// beyond the grid), values in [0, 1].
std::vector<double> blurred_indicator(const BinaryGrid& grid, const Eigen::Vector3d& sigma);

} // namespace grainshape::imaging::internal
