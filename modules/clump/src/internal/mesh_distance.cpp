#include "internal/mesh_distance.h"

#include "grainshape/support/closest_point_on_triangle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grainshape::internal {

MeshDistance::MeshDistance(const Mesh& mesh) : mesh_(mesh) {
  lo_ = mesh.V.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = mesh.V.colwise().maxCoeff().transpose();
  const double cells = std::clamp(std::cbrt(static_cast<double>(mesh.num_faces())), 1.0, 128.0);
  cell_ = std::max((hi - lo_).maxCoeff() / cells, 1e-300);
  for (int a = 0; a < 3; ++a) n_[a] = std::max(1, static_cast<int>((hi(a) - lo_(a)) / cell_) + 1);
  buckets_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], {});
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Vector3d tlo = mesh.V.row(mesh.F(f, 0)).transpose(), thi = tlo;
    for (int k = 1; k < 3; ++k) {
      tlo = tlo.cwiseMin(mesh.V.row(mesh.F(f, k)).transpose());
      thi = thi.cwiseMax(mesh.V.row(mesh.F(f, k)).transpose());
    }
    int a0[3], a1[3];
    for (int a = 0; a < 3; ++a) {
      a0[a] = std::clamp(static_cast<int>(std::floor((tlo(a) - lo_(a)) / cell_)), 0, n_[a] - 1);
      a1[a] = std::clamp(static_cast<int>(std::floor((thi(a) - lo_(a)) / cell_)), 0, n_[a] - 1);
    }
    for (int k = a0[2]; k <= a1[2]; ++k)
      for (int j = a0[1]; j <= a1[1]; ++j)
        for (int i = a0[0]; i <= a1[0]; ++i)
          buckets_[(static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i].push_back(static_cast<int>(f));
  }
}

double MeshDistance::distance(const Eigen::Vector3d& p) const {
  int c[3];
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>(std::floor((p(a) - lo_(a)) / cell_)), 0, n_[a] - 1);
  // Distance from p to the grid box, so rings are searched only while they can hold something closer.
  double outside = 0;
  for (int a = 0; a < 3; ++a) {
    const double lo = lo_(a), hi = lo_(a) + n_[a] * cell_;
    const double d = p(a) < lo ? lo - p(a) : p(a) > hi ? p(a) - hi : 0;
    outside += d * d;
  }
  outside = std::sqrt(outside);
  double best2 = std::numeric_limits<double>::infinity();
  const int max_ring = std::max({n_[0], n_[1], n_[2]});
  for (int ring = 0; ring <= max_ring; ++ring) {
    const double reach = outside + (ring - 1) * cell_;
    if (ring > 0 && reach > 0 && reach * reach > best2) break;
    for (int k = c[2] - ring; k <= c[2] + ring; ++k)
      for (int j = c[1] - ring; j <= c[1] + ring; ++j)
        for (int i = c[0] - ring; i <= c[0] + ring; ++i) {
          if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != ring) continue;
          if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;
          for (int f : buckets_[(static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i]) {
            const Eigen::Vector3d q = closest_point_on_triangle(p, mesh_.V.row(mesh_.F(f, 0)).transpose(),
                                                                mesh_.V.row(mesh_.F(f, 1)).transpose(),
                                                                mesh_.V.row(mesh_.F(f, 2)).transpose());
            best2 = std::min(best2, (q - p).squaredNorm());
          }
        }
  }
  return std::sqrt(best2);
}

} // namespace grainshape::internal
