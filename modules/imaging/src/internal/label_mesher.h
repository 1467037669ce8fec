#pragma once
// The marching-tetrahedra mesher behind label_surface, shared with the streamed path.

#include "grainshape/core/mesh.h"
#include "grainshape/imaging/label_image.h"
#include "grainshape/imaging/label_surfaces.h"

#include <algorithm>

#include <array>
#include <cstdint>
#include <vector>

namespace grainshape::imaging::internal {

/// The surface of the voxels equal to `label` inside the image-index box [lo, hi] (inclusive, inside the
/// image), read from `grid`, whose voxel (i, j, k) is image voxel (i, j, k) + `offset` and which covers the
/// box; grid.origin and grid.voxel_size are the whole image's. With offset 0 and grid = the image this is
/// label_surface; a cropped grid gives the bit-identical mesh (same vertices, faces and order).
/// Voxels of the grid that are neither `label` nor `background` are other grains (see label_surface).
Mesh mesh_label_box(const LabelImage& grid, const std::array<std::int64_t, 3>& offset, std::uint32_t label,
                    std::uint32_t background, const std::array<std::int64_t, 3>& lo,
                    const std::array<std::int64_t, 3>& hi, const SmoothSurfaceOptions& surface);

/// \throw InvalidInputError for parameters outside their documented ranges.
void require_valid(const SmoothSurfaceOptions& surface);

/// Counts voxel (i, j, k) of label `l` in its statistics (voxel count, bounding box), adding the entry on
/// first sight; `last` caches the previous voxel's entry (runs of one label are the common case). `Map` is
/// any map from label to LabelStatistics (ordered in memory, hashed in the streamed scan).
template <class Map>
void count_voxel(Map& stats, LabelStatistics*& last, std::uint32_t l, std::int64_t i, std::int64_t j, std::int64_t k) {
  if (last == nullptr || last->label != l) {
    auto [it, added] = stats.try_emplace(l);
    last = &it->second;
    if (added) {
      last->label = l;
      last->box_min = {i, j, k};
      last->box_max = {i, j, k};
    }
  }
  ++last->voxel_count;
  const std::array<std::int64_t, 3> p{i, j, k};
  for (int a = 0; a < 3; ++a) {
    last->box_min[a] = std::min(last->box_min[a], p[a]);
    last->box_max[a] = std::max(last->box_max[a], p[a]);
  }
}

/// The counted statistics in label order, each flagged when its box touches the image border (dims
/// `d`); empties `stats`.
template <class Map>
std::vector<LabelStatistics> finish_statistics(Map& stats, const std::array<std::int64_t, 3>& d) {
  std::vector<LabelStatistics> out;
  out.reserve(stats.size());
  for (auto& [l, s] : stats) {
    for (int a = 0; a < 3; ++a)
      if (s.box_min[a] == 0 || s.box_max[a] == d[a] - 1) s.touches_border = true;
    out.push_back(s);
  }
  stats.clear();
  std::sort(out.begin(), out.end(), [](const LabelStatistics& a, const LabelStatistics& b) { return a.label < b.label; });
  return out;
}

} // namespace grainshape::imaging::internal
