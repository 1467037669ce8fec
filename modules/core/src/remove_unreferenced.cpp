#include "grainshape/core/remove_unreferenced.h"

#include <vector>

namespace grainshape {

std::int64_t remove_unreferenced(Mesh& mesh) {
  std::vector<int> map(static_cast<std::size_t>(mesh.V.rows()), -1);
  for (Eigen::Index i = 0; i < mesh.F.size(); ++i) {
    const int v = mesh.F.data()[i];
    if (v >= 0 && v < mesh.V.rows()) map[static_cast<std::size_t>(v)] = 0;
  }
  int kept = 0;
  for (int& m : map)
    if (m == 0) m = kept++;
  const std::int64_t removed = mesh.V.rows() - kept;
  if (removed == 0 || kept == 0) return 0; // nothing to do, or no faces at all (left to the checks)
  Vertices V(kept, 3), N(mesh.N.rows() == mesh.V.rows() ? kept : 0, 3);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const int m = map[static_cast<std::size_t>(v)];
    if (m < 0) continue;
    V.row(m) = mesh.V.row(v);
    if (N.rows()) N.row(m) = mesh.N.row(v);
  }
  for (Eigen::Index i = 0; i < mesh.F.size(); ++i) {
    int& v = mesh.F.data()[i];
    if (v >= 0 && v < static_cast<int>(map.size())) v = map[static_cast<std::size_t>(v)];
  }
  mesh.V = std::move(V);
  mesh.N = std::move(N);
  return removed;
}

} // namespace grainshape
