#include "grainshape/imaging/label_surfaces.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "internal/label_mesher.h"
#include "internal/smooth_indicator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace grainshape::imaging {
namespace {

void require_consistent(const LabelImage& image) {
  for (std::int64_t d : image.dims)
    if (d < 0) throw InvalidInputError("label image: negative dimension");
  if (static_cast<std::int64_t>(image.labels.size()) != image.num_voxels())
    throw InvalidInputError("label image: " + std::to_string(image.labels.size()) + " labels for " +
                            std::to_string(image.dims[0]) + "x" + std::to_string(image.dims[1]) + "x" +
                            std::to_string(image.dims[2]) + " voxels");
}

using I3 = std::array<std::int64_t, 3>;

I3 cross(const I3& a, const I3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
I3 sub(const I3& a, const I3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
std::int64_t dot(const I3& a, const I3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Marching tetrahedra on the Freudenthal split. Lattice positions are kept in doubled integer
// coordinates, so edge midpoints, orientation tests and vertex identity are exact; each vertex remembers
// its edge (inside and outside lattice point) for the placement of the smooth methods.
class Mesher {
public:
  Mesher(const LabelImage& image, const I3& offset, std::uint32_t label, std::uint32_t background, const I3& lo,
         const I3& hi)
      : image_(image), offset_(offset), label_(label), background_(background), lo_(lo), hi_(hi) {
    for (int a = 0; a < 3; ++a) ext_[a] = 2 * (hi_[a] - lo_[a] + 3) + 1;
  }

  Mesh run(const SmoothSurfaceOptions& surface) {
    // Cubes whose corners span the box plus one voxel of margin on each side.
    for (std::int64_t z = lo_[2] - 1; z <= hi_[2]; ++z)
      for (std::int64_t y = lo_[1] - 1; y <= hi_[1]; ++y)
        for (std::int64_t x = lo_[0] - 1; x <= hi_[0]; ++x) cube({x, y, z});
    Mesh m;
    m.F.resize(static_cast<Eigen::Index>(faces_.size()), 3);
    for (std::size_t i = 0; i < faces_.size(); ++i)
      for (int a = 0; a < 3; ++a) m.F(static_cast<Eigen::Index>(i), a) = faces_[i][a];
    m.V.resize(static_cast<Eigen::Index>(edge_in_.size()), 3);
    if (surface.method == SurfaceMethod::Staircase || edge_in_.empty()) {
      for (std::size_t i = 0; i < edge_in_.size(); ++i)
        for (int a = 0; a < 3; ++a)
          m.V(static_cast<Eigen::Index>(i), a) =
              image_.origin[a] + (0.5 * static_cast<double>(edge_in_[i][a] + edge_out_[i][a])) * image_.voxel_size[a];
      return m;
    }
    place(m, surface);
    return m;
  }

private:
  bool inside(const I3& p) const {
    for (int a = 0; a < 3; ++a)
      if (p[a] < lo_[a] || p[a] > hi_[a]) return false;
    return image_.at(p[0] - offset_[0], p[1] - offset_[1], p[2] - offset_[2]) == label_;
  }

  /// 1 inside, 2 at a voxel of another label (not background; anywhere the grid covers), 0 otherwise.
  int kind(const I3& p) const {
    if (inside(p)) return 1;
    I3 q;
    for (int a = 0; a < 3; ++a) {
      q[a] = p[a] - offset_[a];
      if (q[a] < 0 || q[a] >= image_.dims[a]) return 0;
    }
    const std::uint32_t l = image_.at(q[0], q[1], q[2]);
    return l != label_ && l != background_ ? 2 : 0;
  }

  /// Vertices at the volume-preserving level of the blurred indicator (Smooth) or at the zero of the
  /// thin-plate field (ThinPlate), from fields on the box plus a margin wide enough for the blur's
  /// support and the thin-plate band.
  void place(Mesh& m, const SmoothSurfaceOptions& surface) {
    const std::int64_t margin =
        surface.method == SurfaceMethod::ThinPlate ? std::max(1, surface.band) + 2 : 2;
    internal::BinaryGrid grid;
    I3 g0;
    for (int a = 0; a < 3; ++a) {
      g0[a] = lo_[a] - margin;
      grid.n[a] = hi_[a] - lo_[a] + 1 + 2 * margin;
    }
    grid.inside.assign(static_cast<std::size_t>(grid.size()), 0);
    for (std::int64_t k = lo_[2] - 1; k <= hi_[2] + 1; ++k)
      for (std::int64_t j = lo_[1] - 1; j <= hi_[1] + 1; ++j)
        for (std::int64_t i = lo_[0] - 1; i <= hi_[0] + 1; ++i)
          grid.inside[static_cast<std::size_t>(grid.at(i - g0[0], j - g0[1], k - g0[2]))] =
              static_cast<std::uint8_t>(kind({i, j, k}));
    double own = 0;
    for (std::uint8_t v : grid.inside) own += v == 1 ? 1 : 0;
    SmoothSurfaceOptions resolved = surface;
    if (!(resolved.blur_sigma > 0))
      resolved.blur_sigma = automatic_blur_sigma(static_cast<std::int64_t>(own), image_.voxel_size);
    auto cell = [&](const I3& p) { return static_cast<std::size_t>(grid.at(p[0] - g0[0], p[1] - g0[1], p[2] - g0[2])); };
    const std::size_t nv = edge_in_.size();
    auto position = [&](std::size_t i, double t) {
      for (int a = 0; a < 3; ++a) {
        const double x = static_cast<double>(edge_in_[i][a]) +
                         t * static_cast<double>(edge_out_[i][a] - edge_in_[i][a]);
        m.V(static_cast<Eigen::Index>(i), a) = image_.origin[a] + x * image_.voxel_size[a];
      }
    };
    if (surface.method == SurfaceMethod::ThinPlate) {
      const std::vector<double> f = internal::smooth_indicator(grid, image_.voxel_size, resolved);
      // f >= 1 inside and f <= -1 outside: t = f_in / (f_in - f_out) lies strictly inside the edge.
      for (std::size_t i = 0; i < nv; ++i) {
        const double fi = f[cell(edge_in_[i])], fo = f[cell(edge_out_[i])];
        position(i, fi / (fi - fo));
      }
      return;
    }
    // Smooth: the level c of the indicator blurred by a Gaussian of blur_sigma voxels (of the finest
    // axis), each vertex clamped into the middle 96 % of its edge so that the sign pattern — and with it
    // the topology and every voxel centre's side — is kept; c (below) so that the enclosed volume equals
    // the voxel count's (the volume decreases as c rises). Where the label touches another label
    // (an edge ending in it, or starting at a voxel 26-adjacent to it) the vertex stays at the midpoint:
    // in every tetrahedron with corners of both labels both surfaces are then the zero sets of the
    // linear interpolants of their +-1 indicators, whose sum is <= 0, so the two solids never overlap.
    const Eigen::Vector3d sigma = resolved.blur_sigma * (image_.voxel_size.minCoeff() * image_.voxel_size.cwiseInverse());
    const std::vector<double> b = internal::blurred_indicator(grid, sigma);
    std::vector<std::uint8_t> fixed(nv, 0);
    auto near_other = [&](const I3& p) {
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (grid.inside[cell({p[0] + dx, p[1] + dy, p[2] + dz})] == 2) return true;
      return false;
    };
    // The crossing of level c along the edge: the Catmull-Rom cubic through the blurred values at the
    // lattice points before, at, and after the edge's ends (fourth-order accurate where linear
    // interpolation is second-order, and the lattice-locked ripple of linear interpolation across the
    // blurred step is what curvature estimators see), by Newton from the linear crossing; the linear
    // crossing where the cubic is not monotone on the edge.
    const double eps = 0.02;
    struct Cubic {
      double f1 = 0, a1 = 0, a2 = 0, a3 = 0, slope = 0; // value at the inside end, coefficients, linear slope
      bool monotone = false;
    };
    std::vector<Cubic> cubic(nv);
    for (std::size_t i = 0; i < nv; ++i) {
      fixed[i] = grid.inside[cell(edge_out_[i])] == 2 || near_other(edge_in_[i]);
      I3 before, after;
      for (int a = 0; a < 3; ++a) {
        before[a] = 2 * edge_in_[i][a] - edge_out_[i][a];
        after[a] = 2 * edge_out_[i][a] - edge_in_[i][a];
      }
      const double f0 = b[cell(before)], f1 = b[cell(edge_in_[i])], f2 = b[cell(edge_out_[i])], f3 = b[cell(after)];
      Cubic& q = cubic[i];
      q.f1 = f1;
      q.slope = f1 - f2;
      q.a1 = 0.5 * (f2 - f0);
      q.a2 = 0.5 * (2 * f0 - 5 * f1 + 4 * f2 - f3);
      q.a3 = 0.5 * (-f0 + 3 * f1 - 3 * f2 + f3);
      // Decreasing on [0, 1]: the derivative a1 + 2 a2 t + 3 a3 t^2 < 0 at both ends and at its extremum.
      q.monotone = q.a1 < 0 && q.a1 + 2 * q.a2 + 3 * q.a3 < 0;
      if (q.monotone && q.a3 != 0) {
        const double te = -q.a2 / (3 * q.a3);
        if (te > 0 && te < 1) q.monotone = q.a1 + 2 * q.a2 * te + 3 * q.a3 * te * te < 0;
      }
    }
    auto crossing = [&](const Cubic& q, double c) {
      const double tl = (q.f1 - c) / q.slope;
      if (!q.monotone) return tl;
      double t = std::clamp(tl, 0.0, 1.0);
      for (int it = 0; it < 4; ++it) {
        const double v = q.f1 + t * (q.a1 + t * (q.a2 + t * q.a3)) - c, dv = q.a1 + t * (2 * q.a2 + 3 * q.a3 * t);
        t = std::clamp(t - v / dv, 0.0, 1.0);
      }
      return t;
    };
    auto place_at = [&](double c) {
      for (std::size_t i = 0; i < nv; ++i) {
        double t = 0.5;
        if (!fixed[i] && cubic[i].slope > 0) t = std::clamp(crossing(cubic[i], c), eps, 1 - eps);
        position(i, t);
      }
      return signed_volume(m);
    };
    // The level by regula falsi with the Illinois modification on V(c) - target over [0, 1] (V falls as c
    // rises), to 1e-13 of the target volume or a bracket of 1e-12.
    const double target = own * image_.voxel_size.prod();
    double ca = 0, cb = 1, ga = place_at(ca) - target, gb = place_at(cb) - target;
    double c = 0.5;
    if (ga <= 0) c = ca;      // even the outermost placement is not larger than the voxels: keep it
    else if (gb >= 0) c = cb; // even the innermost is not smaller
    else {
      int side = 0;
      for (int it = 0; it < 60 && cb - ca > 1e-12; ++it) {
        c = (ca * gb - cb * ga) / (gb - ga);
        const double g = place_at(c) - target;
        if (std::abs(g) <= 1e-13 * target) break;
        if (g > 0) {
          ca = c;
          ga = g;
          if (side == 1) gb *= 0.5;
          side = 1;
        } else {
          cb = c;
          gb = g;
          if (side == -1) ga *= 0.5;
          side = -1;
        }
      }
    }
    place_at(c);
  }

  void cube(const I3& c) {
    bool v[2][2][2];
    int count = 0;
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          v[dx][dy][dz] = inside({c[0] + dx, c[1] + dy, c[2] + dz});
          count += v[dx][dy][dz] ? 1 : 0;
        }
    if (count == 0 || count == 8) return;
    static constexpr int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms) {
      I3 q[4];
      q[0] = c;
      q[1] = q[0];
      q[1][p[0]] += 1;
      q[2] = q[1];
      q[2][p[1]] += 1;
      q[3] = {c[0] + 1, c[1] + 1, c[2] + 1};
      bool in[4];
      for (int t = 0; t < 4; ++t) in[t] = v[q[t][0] - c[0]][q[t][1] - c[1]][q[t][2] - c[2]];
      tet(q, in);
    }
  }

  struct Edge {
    I3 in, out;
  };

  void tet(const I3 (&q)[4], const bool (&in)[4]) {
    int ins[4], outs[4], ni = 0, no = 0;
    for (int t = 0; t < 4; ++t) (in[t] ? ins[ni++] : outs[no++]) = t;
    if (ni == 0 || no == 0) return;
    // Reference direction from inside to outside (doubled to keep integers): mean(out) - mean(in).
    I3 ref{0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      std::int64_t so = 0, si = 0;
      for (int t = 0; t < no; ++t) so += q[outs[t]][a];
      for (int t = 0; t < ni; ++t) si += q[ins[t]][a];
      ref[a] = so * ni - si * no;
    }
    if (ni == 1 || no == 1) {
      const int apex = ni == 1 ? ins[0] : outs[0];
      const int* others = ni == 1 ? outs : ins;
      auto e = [&](int o) { return ni == 1 ? Edge{q[apex], q[o]} : Edge{q[o], q[apex]}; };
      triangle(e(others[0]), e(others[1]), e(others[2]), ref);
    } else {
      const int a = ins[0], b = ins[1], c = outs[0], d = outs[1];
      const Edge ac{q[a], q[c]}, ad{q[a], q[d]}, bd{q[b], q[d]}, bc{q[b], q[c]};
      triangle(ac, ad, bd, ref);
      triangle(ac, bd, bc, ref);
    }
  }

  static I3 mid(const Edge& e) { return {e.in[0] + e.out[0], e.in[1] + e.out[1], e.in[2] + e.out[2]}; }

  // The orientation is decided on the midpoints, exactly; it is the same for any vertex placement inside
  // the edges (each triangle is a cross-section of its tetrahedron separating its inside corners).
  void triangle(const Edge& ea, const Edge& eb, const Edge& ec, const I3& ref) {
    const I3 a = mid(ea), b = mid(eb), c = mid(ec);
    const bool flip = dot(cross(sub(b, a), sub(c, a)), ref) < 0;
    const int ia = vertex(ea), ib = vertex(eb), ic = vertex(ec);
    faces_.push_back(flip ? std::array<int, 3>{ia, ic, ib} : std::array<int, 3>{ia, ib, ic});
  }

  int vertex(const Edge& e) {
    const I3 d = mid(e);
    std::int64_t key = 0;
    for (int a = 2; a >= 0; --a) key = key * ext_[a] + (d[a] - 2 * (lo_[a] - 1));
    auto [it, added] = index_.try_emplace(key, static_cast<int>(edge_in_.size()));
    if (added) {
      edge_in_.push_back(e.in);
      edge_out_.push_back(e.out);
    }
    return it->second;
  }

  const LabelImage& image_;
  I3 offset_;
  std::uint32_t label_, background_;
  I3 lo_, hi_, ext_{};
  std::unordered_map<std::int64_t, int> index_;
  std::vector<I3> edge_in_, edge_out_; // per vertex: its edge's inside and outside lattice point
  std::vector<std::array<int, 3>> faces_;
};

} // namespace

void internal::require_valid(const SmoothSurfaceOptions& s) {
  if (!(s.blur_sigma >= 0) || !std::isfinite(s.blur_sigma) || s.blur_sigma > 10)
    throw InvalidInputError("label surfaces: blur_sigma must be in [0, 10] voxels");
  if (s.band < 1 || s.band > 8) throw InvalidInputError("label surfaces: band must be 1 to 8 lattice steps");
  if (s.max_iterations < 0) throw InvalidInputError("label surfaces: max_iterations must be non-negative");
  if (!(s.tolerance > 0) || !std::isfinite(s.tolerance)) throw InvalidInputError("label surfaces: tolerance must be positive");
}

Mesh internal::mesh_label_box(const LabelImage& grid, const I3& offset, std::uint32_t label,
                              std::uint32_t background, const I3& lo, const I3& hi,
                              const SmoothSurfaceOptions& surface) {
  return Mesher(grid, offset, label, background, lo, hi).run(surface);
}

double automatic_blur_sigma(std::int64_t voxel_count, const Eigen::Vector3d& voxel_size) {
  const double h = voxel_size.minCoeff();
  const double volume = static_cast<double>(std::max<std::int64_t>(voxel_count, 1)) * voxel_size.prod() / (h * h * h);
  const double r = std::cbrt(3 * volume / (4 * M_PI));
  return std::clamp(0.55 * std::sqrt(r), 1.0, 2.0);
}

std::string to_string(SurfaceMethod method) {
  switch (method) {
  case SurfaceMethod::Smooth: return "smooth";
  case SurfaceMethod::ThinPlate: return "thin_plate";
  case SurfaceMethod::Staircase: return "staircase";
  }
  return "smooth";
}

SurfaceMethod surface_method_from_string(const std::string& name) {
  for (SurfaceMethod m : {SurfaceMethod::Smooth, SurfaceMethod::ThinPlate, SurfaceMethod::Staircase})
    if (to_string(m) == name) return m;
  throw InvalidInputError("unknown surface method '" + name + "' (smooth, thin_plate, staircase)");
}

std::vector<LabelStatistics> label_statistics(const LabelImage& image, std::uint32_t background) {
  require_consistent(image);
  std::map<std::uint32_t, LabelStatistics> stats;
  const auto& d = image.dims;
  LabelStatistics* last = nullptr;
  std::size_t idx = 0;
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i, ++idx) {
        const std::uint32_t l = image.labels.get(idx);
        if (l == background) continue;
        internal::count_voxel(stats, last, l, i, j, k);
      }
  return internal::finish_statistics(stats, d);
}

Mesh label_surface(const LabelImage& image, std::uint32_t label, const std::array<std::int64_t, 3>& box_min,
                   const std::array<std::int64_t, 3>& box_max, const SmoothSurfaceOptions& surface,
                   std::uint32_t background) {
  require_consistent(image);
  internal::require_valid(surface);
  I3 lo = box_min, hi = box_max;
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max<std::int64_t>(lo[a], 0);
    hi[a] = std::min<std::int64_t>(hi[a], image.dims[a] - 1);
    if (lo[a] > hi[a]) return {};
  }
  return Mesher(image, {0, 0, 0}, label, background, lo, hi).run(surface);
}

LabelSurfaceResult label_surfaces(const LabelImage& image, const LabelSurfaceOptions& options) {
  if (options.min_voxels < 1) throw InvalidInputError("label surfaces: min_voxels must be at least 1");
  internal::require_valid(options.surface);
  LabelSurfaceResult result;
  const double voxel = image.voxel_size.prod();
  for (const LabelStatistics& s : label_statistics(image, options.background)) {
    if (!options.labels.empty() &&
        std::find(options.labels.begin(), options.labels.end(), s.label) == options.labels.end())
      continue;
    if (s.voxel_count < options.min_voxels) {
      result.skipped_labels.push_back(s.label);
      continue;
    }
    LabelSurface surface;
    surface.statistics = s;
    surface.voxel_volume = static_cast<double>(s.voxel_count) * voxel;
    surface.mesh = label_surface(image, s.label, s.box_min, s.box_max, options.surface, options.background);
    surface.method = options.surface.method;
    surface.under_resolved = s.voxel_count < under_resolved_voxels;
    surface.mesh_volume = signed_volume(surface.mesh);
    result.surfaces.push_back(std::move(surface));
  }
  return result;
}

ParticleSet label_particles(const LabelImage& image, const std::string& source, const LabelSurfaceOptions& options) {
  ParticleSet out;
  for (LabelSurface& s : label_surfaces(image, options).surfaces)
    out.push_back(Particle{source, "label " + std::to_string(s.statistics.label), std::move(s.mesh)});
  return out;
}

} // namespace grainshape::imaging
