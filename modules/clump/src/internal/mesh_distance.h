#pragma once
// Unsigned distance from points to a triangle mesh with a uniform bucket grid (internal to clump).
#include "grainshape/core/mesh.h"

#include <Eigen/Core>
#include <vector>

namespace grainshape::internal {

class MeshDistance {
public:
  explicit MeshDistance(const Mesh& mesh);
  /// Distance from p to the nearest point of any triangle (length).
  [[nodiscard]] double distance(const Eigen::Vector3d& p) const;

private:
  const Mesh& mesh_;
  Eigen::Vector3d lo_;
  double cell_ = 1;
  int n_[3] = {1, 1, 1};
  std::vector<std::vector<int>> buckets_;
};

} // namespace grainshape::internal
