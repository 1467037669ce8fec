#include "grainshape/imaging/label_surfaces_streamed.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "internal/label_mesher.h"
#include "internal/slice_reader.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <unordered_map>

namespace grainshape::imaging {
namespace {

using I3 = std::array<std::int64_t, 3>;

// Calls f(i, j, label) for every voxel of a slice, without a width branch per voxel.
template <class F>
void for_each_voxel(LabelArray& slice, std::int64_t nx, std::int64_t ny, F&& f) {
  auto run = [&](const auto* p) {
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i, ++p) f(i, j, static_cast<std::uint32_t>(*p));
  };
  if (slice.bytes_per_label() == 1) run(slice.data8().data());
  else if (slice.bytes_per_label() == 2) run(slice.data16().data());
  else run(slice.data32().data());
}

struct OpenBox {
  LabelStatistics stats;
  I3 lo{}, hi{};   // the grid's voxel range: the label's bounding box plus one voxel, inside the image
  LabelImage grid; // over [lo, hi]: 1 = the label, 2 = another label (not background), 0 = background
  bool open = false;
};

} // namespace

StreamedLabelSurfaceResult label_surfaces_streamed(const std::string& path, const ImageReadOptions& read,
                                                   const LabelSurfaceOptions& options) {
  if (options.min_voxels < 1) throw InvalidInputError("label surfaces: min_voxels must be at least 1");
  internal::require_valid(options.surface);
  if (read.voxel_size && (!((*read.voxel_size).array() > 0).all() || !read.voxel_size->allFinite()))
    throw InvalidInputError(path + ": voxel size must be positive and finite");
  StreamedLabelSurfaceResult result;

  // Pass 1: statistics.
  auto reader = internal::open_slice_reader(path);
  LabelImage header = reader->header();
  if (read.voxel_size) header.voxel_size = *read.voxel_size;
  if (read.origin) header.origin = *read.origin;
  const auto& d = header.dims;
  result.dims = d;
  result.voxel_size = header.voxel_size;
  result.origin = header.origin;
  std::unordered_map<std::uint32_t, LabelStatistics> stats;
  LabelArray slice;
  std::size_t peak = 0;
  {
    std::int64_t k = 0;
    LabelStatistics* last = nullptr;
    while (reader->next(slice)) {
      result.bytes_per_label = std::max(result.bytes_per_label, slice.bytes_per_label());
      peak = std::max(peak, slice.size() * static_cast<std::size_t>(slice.bytes_per_label()) + reader->buffer_bytes());
      for_each_voxel(slice, d[0], d[1], [&](std::int64_t i, std::int64_t j, std::uint32_t l) {
        if (l == options.background) return;
        internal::count_voxel(stats, last, l, i, j, k);
      });
      ++k;
    }
  }
  result.image_bytes = static_cast<std::size_t>(d[0] * d[1] * d[2]) * static_cast<std::size_t>(result.bytes_per_label);
  std::vector<LabelStatistics> all = internal::finish_statistics(stats, d);

  // Selection, as label_surfaces does it.
  std::vector<OpenBox> boxes;
  for (const LabelStatistics& s : all) {
    if (!options.labels.empty() &&
        std::find(options.labels.begin(), options.labels.end(), s.label) == options.labels.end())
      continue;
    if (s.voxel_count < options.min_voxels) {
      result.skipped_labels.push_back(s.label);
      continue;
    }
    OpenBox ob{s, {}, {}, {}, false};
    for (int a = 0; a < 3; ++a) {
      ob.lo[a] = std::max<std::int64_t>(0, s.box_min[a] - 1);
      ob.hi[a] = std::min<std::int64_t>(d[a] - 1, s.box_max[a] + 1);
    }
    boxes.push_back(ob);
  }
  all.clear();
  result.surfaces.resize(boxes.size());
  if (boxes.empty()) {
    result.peak_buffer_bytes = peak;
    return result;
  }

  // Pass 2: one sequential pass over [first, last] slices; a box lives from its first to its last slice.
  std::unordered_map<std::uint32_t, std::size_t> index;
  std::int64_t first = d[2], last_z = -1;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    index.emplace(boxes[b].stats.label, b);
    first = std::min(first, boxes[b].lo[2]);
    last_z = std::max(last_z, boxes[b].hi[2]);
  }
  std::vector<std::size_t> by_start(boxes.size());
  for (std::size_t b = 0; b < boxes.size(); ++b) by_start[b] = b;
  std::stable_sort(by_start.begin(), by_start.end(), [&](std::size_t a, std::size_t b) {
    return boxes[a].lo[2] < boxes[b].lo[2];
  });
  std::vector<std::size_t> active, closing;
  std::size_t next_open = 0, open_bytes = 0;
  const double voxel = header.voxel_size.prod();
  reader = internal::open_slice_reader(path);
  reader->skip(first);
  for (std::int64_t k = first; k <= last_z; ++k) {
    if (!reader->next(slice)) throw IOError(path + ": the image changed between the two passes (fewer slices)");
    while (next_open < by_start.size() && boxes[by_start[next_open]].lo[2] == k) {
      OpenBox& ob = boxes[by_start[next_open++]];
      ob.grid.dims = {ob.hi[0] - ob.lo[0] + 1, ob.hi[1] - ob.lo[1] + 1, ob.hi[2] - ob.lo[2] + 1};
      ob.grid.origin = header.origin;
      ob.grid.voxel_size = header.voxel_size;
      ob.grid.labels = LabelArray(static_cast<std::size_t>(ob.grid.num_voxels()), 0, 1);
      ob.open = true;
      open_bytes += ob.grid.labels.size();
      active.push_back(static_cast<std::size_t>(&ob - boxes.data()));
    }
    peak = std::max(peak, slice.size() * static_cast<std::size_t>(slice.bytes_per_label()) + reader->buffer_bytes() +
                              open_bytes);
    // Each open box copies its window of the slice: 1 = its label, 2 = another label, 0 = background.
    for (std::size_t b : active) {
      OpenBox& ob = boxes[b];
      const std::uint32_t own = ob.stats.label;
      const auto& g = ob.grid.dims;
      std::uint8_t* dst = ob.grid.labels.data8().data() + static_cast<std::size_t>(g[0] * g[1] * (k - ob.lo[2]));
      for (std::int64_t j = ob.lo[1]; j <= ob.hi[1]; ++j)
        for (std::int64_t i = ob.lo[0]; i <= ob.hi[0]; ++i, ++dst) {
          const std::uint32_t l = slice.get(static_cast<std::size_t>(i + d[0] * j));
          *dst = l == own ? 1 : l == options.background ? 0 : 2;
        }
    }
    // The boxes whose last slice this was are meshed in parallel (each into its own result slot, so the
    // output is that of a serial run) and then released.
    closing.clear();
    for (std::size_t b : active)
      if (boxes[b].hi[2] == k) closing.push_back(b);
    tbb::parallel_for(std::size_t{0}, closing.size(), [&](std::size_t c) {
      const OpenBox& ob = boxes[closing[c]];
      LabelSurface& surface = result.surfaces[closing[c]];
      surface.statistics = ob.stats;
      surface.voxel_volume = static_cast<double>(ob.stats.voxel_count) * voxel;
      surface.mesh = internal::mesh_label_box(ob.grid, ob.lo, 1, 0, ob.stats.box_min, ob.stats.box_max,
                                              options.surface);
      surface.method = options.surface.method;
      surface.under_resolved = ob.stats.voxel_count < under_resolved_voxels;
      surface.mesh_volume = signed_volume(surface.mesh);
    });
    for (std::size_t a = 0; a < active.size();) {
      OpenBox& ob = boxes[active[a]];
      if (ob.hi[2] != k) {
        ++a;
        continue;
      }
      open_bytes -= ob.grid.labels.size();
      ob.grid.labels.clear();
      ob.open = false;
      active[a] = active.back();
      active.pop_back();
    }
  }
  result.peak_buffer_bytes = peak;
  return result;
}

} // namespace grainshape::imaging
