#include "internal/smooth_indicator.h"

#include "grainshape/core/exceptions.h"

#include <algorithm>
#include <cmath>

namespace grainshape::imaging::internal {
namespace {

using Index = std::int64_t;

/// One squared term of the discrete thin-plate energy: (sum_k w_k f[idx_k])^2.
struct Term {
  std::array<std::int32_t, 4> idx{};
  std::array<double, 4> w{};
  int count = 0;
};

/// 1-D Gaussian taps for sigma (voxels), truncated at 3 sigma and normalised; {1} for sigma <= 0.
std::vector<double> gaussian_taps(double sigma) {
  if (!(sigma > 0)) return {1.0};
  const Index r = std::max<Index>(1, static_cast<Index>(std::ceil(3 * sigma)));
  std::vector<double> w(static_cast<std::size_t>(2 * r + 1));
  double s = 0;
  for (Index t = -r; t <= r; ++t)
    s += w[static_cast<std::size_t>(t + r)] = std::exp(-0.5 * static_cast<double>(t * t) / (sigma * sigma));
  for (double& x : w) x /= s;
  return w;
}

/// Applies `op(line)` to every grid line along `axis`: the line's values are copied out, `op` rewrites
/// them in place, and they are copied back.
template <class T, class Op>
void for_each_line(std::vector<T>& f, const std::array<Index, 3>& n, int axis, Op&& op) {
  const Index stride = axis == 0 ? 1 : axis == 1 ? n[0] : n[0] * n[1];
  const Index len = n[axis];
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  std::vector<T> line(static_cast<std::size_t>(len));
  for (Index v = 0; v < n[a2]; ++v)
    for (Index u = 0; u < n[a1]; ++u) {
      std::array<Index, 3> p{0, 0, 0};
      p[a1] = u;
      p[a2] = v;
      const Index base = p[0] + n[0] * (p[1] + n[1] * p[2]);
      for (Index s = 0; s < len; ++s) line[static_cast<std::size_t>(s)] = f[static_cast<std::size_t>(base + s * stride)];
      op(line);
      for (Index s = 0; s < len; ++s) f[static_cast<std::size_t>(base + s * stride)] = line[static_cast<std::size_t>(s)];
    }
}

/// Separable convolution along `axis` with zero values beyond the grid.
void convolve_axis(std::vector<double>& f, const std::array<Index, 3>& n, int axis, const std::vector<double>& taps) {
  if (taps.size() == 1) return;
  const Index r = static_cast<Index>(taps.size() / 2);
  std::vector<double> out(static_cast<std::size_t>(n[axis]));
  for_each_line(f, n, axis, [&](std::vector<double>& line) {
    const Index len = static_cast<Index>(line.size());
    for (Index s = 0; s < len; ++s) {
      double acc = 0;
      const Index t0 = std::max<Index>(-r, -s), t1 = std::min<Index>(r, len - 1 - s);
      for (Index t = t0; t <= t1; ++t) acc += taps[static_cast<std::size_t>(t + r)] * line[static_cast<std::size_t>(s + t)];
      out[static_cast<std::size_t>(s)] = acc;
    }
    line.swap(out);
  });
}

/// Chebyshev dilation of a 0/1 mask by r steps along each axis (separable running maximum).
void dilate(std::vector<std::uint8_t>& m, const std::array<Index, 3>& n, int r) {
  if (r <= 0) return;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(n[axis]));
    for_each_line(m, n, axis, [&](std::vector<std::uint8_t>& line) {
      const Index len = static_cast<Index>(line.size());
      for (Index s = 0; s < len; ++s) {
        std::uint8_t any = 0;
        for (Index t = std::max<Index>(0, s - r); t <= std::min<Index>(len - 1, s + r) && !any; ++t)
          any = line[static_cast<std::size_t>(t)];
        out[static_cast<std::size_t>(s)] = any;
      }
      line.swap(out);
    });
  }
}

} // namespace

std::vector<double> blurred_indicator(const BinaryGrid& grid, const Eigen::Vector3d& sigma) {
  std::vector<double> f(static_cast<std::size_t>(grid.size()));
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = grid.inside[i] == 1 ? 1.0 : 0.0;
  for (int a = 0; a < 3; ++a) convolve_axis(f, grid.n, a, gaussian_taps(sigma[a]));
  return f;
}

std::vector<double> smooth_indicator(const BinaryGrid& grid, const Eigen::Vector3d& h, const SmoothSurfaceOptions& options) {
  const auto& n = grid.n;
  const Index N = grid.size();
  const double hmin = h.minCoeff();
  const Eigen::Vector3d hs = h / hmin; // spacing in units of the finest axis
  const Eigen::Vector3d sigma = options.blur_sigma * hs.cwiseInverse();
  std::vector<double> blur = blurred_indicator(grid, sigma);

  const double big = 1e3;
  std::vector<double> f(static_cast<std::size_t>(N));
  // Starting field: the blurred indicator around its 0.5 level, scaled so that the first points off a
  // flat boundary sit near +-1 (the blurred step at half a voxel from its edge is ~0.5 +- 0.2/sigma),
  // with the sign of the binary set enforced.
  const double scale = 5.0 * std::max(1.0, options.blur_sigma);
  for (Index p = 0; p < N; ++p) {
    const double v = scale * (blur[static_cast<std::size_t>(p)] - 0.5);
    f[static_cast<std::size_t>(p)] = grid.inside[static_cast<std::size_t>(p)] == 1 ? std::max(v, 1.0) : std::min(v, -1.0);
  }

  // Band: points within `band` lattice steps (Chebyshev) of a point with a 6-neighbour of the other kind.
  std::vector<std::uint8_t> band(static_cast<std::size_t>(N), 0);
  auto in = [&](Index i, Index j, Index k) -> bool {
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) return false;
    return grid.inside[static_cast<std::size_t>(grid.at(i, j, k))] == 1;
  };
  for (Index k = 0; k < n[2]; ++k)
    for (Index j = 0; j < n[1]; ++j)
      for (Index i = 0; i < n[0]; ++i) {
        const bool c = in(i, j, k);
        if (in(i - 1, j, k) != c || in(i + 1, j, k) != c || in(i, j - 1, k) != c || in(i, j + 1, k) != c ||
            in(i, j, k - 1) != c || in(i, j, k + 1) != c)
          band[static_cast<std::size_t>(grid.at(i, j, k))] = 1;
      }
  dilate(band, n, std::max(1, options.band));

  std::vector<std::int32_t> var(static_cast<std::size_t>(N), -1);
  std::vector<Index> point; // variable -> grid index
  for (Index p = 0; p < N; ++p)
    if (band[static_cast<std::size_t>(p)]) {
      var[static_cast<std::size_t>(p)] = static_cast<std::int32_t>(point.size());
      point.push_back(p);
    } else {
      f[static_cast<std::size_t>(p)] = grid.inside[static_cast<std::size_t>(p)] == 1 ? big : -big;
    }
  const Index M = static_cast<Index>(point.size());

  // Terms of sum over the band of f_xx^2 + f_yy^2 + f_zz^2 + 2 (f_xy^2 + f_xz^2 + f_yz^2) with central
  // differences; a term is kept only when its whole stencil lies in the band (free boundary).
  std::vector<Term> terms;
  terms.reserve(static_cast<std::size_t>(6 * M));
  auto var_at = [&](Index i, Index j, Index k) -> std::int32_t {
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) return -1;
    return var[static_cast<std::size_t>(grid.at(i, j, k))];
  };
  for (Index v = 0; v < M; ++v) {
    const Index p = point[static_cast<std::size_t>(v)];
    const Index i = p % n[0], j = (p / n[0]) % n[1], k = p / (n[0] * n[1]);
    const Index c[3] = {i, j, k};
    for (int a = 0; a < 3; ++a) {
      Index lo[3] = {c[0], c[1], c[2]}, hi[3] = {c[0], c[1], c[2]};
      --lo[a];
      ++hi[a];
      const std::int32_t vl = var_at(lo[0], lo[1], lo[2]), vh = var_at(hi[0], hi[1], hi[2]);
      if (vl < 0 || vh < 0) continue;
      const double s = 1.0 / (hs[a] * hs[a]);
      Term t;
      t.idx = {vl, static_cast<std::int32_t>(v), vh, 0};
      t.w = {s, -2 * s, s, 0};
      t.count = 3;
      terms.push_back(t);
    }
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) {
        std::int32_t q[4];
        bool ok = true;
        int m = 0;
        for (int sa = -1; sa <= 1 && ok; sa += 2)
          for (int sb = -1; sb <= 1 && ok; sb += 2) {
            Index x[3] = {c[0], c[1], c[2]};
            x[a] += sa;
            x[b] += sb;
            q[m] = var_at(x[0], x[1], x[2]);
            ok = q[m] >= 0;
            ++m;
          }
        if (!ok) continue;
        // sqrt(2) * (f(++) - f(+-) - f(-+) + f(--)) / (4 ha hb); the corners in the loop order (--, -+, +-, ++).
        const double s = std::sqrt(2.0) / (4 * hs[a] * hs[b]);
        Term t;
        t.idx = {q[0], q[1], q[2], q[3]};
        t.w = {s, -s, -s, s};
        t.count = 4;
        terms.push_back(t);
      }
  }

  // Lipschitz constant of the gradient D^T D: Gershgorin bound max_i sum_t |w_ti| sum_j |w_tj|.
  std::vector<double> row(static_cast<std::size_t>(M), 0.0);
  for (const Term& t : terms) {
    double s = 0;
    for (int q = 0; q < t.count; ++q) s += std::abs(t.w[static_cast<std::size_t>(q)]);
    for (int q = 0; q < t.count; ++q) row[static_cast<std::size_t>(t.idx[static_cast<std::size_t>(q)])] += std::abs(t.w[static_cast<std::size_t>(q)]) * s;
  }
  double L = 0;
  for (double r : row) L = std::max(L, r);
  if (!(L > 0)) L = 1;

  std::vector<double> x(static_cast<std::size_t>(M)), y, xn(static_cast<std::size_t>(M)), g(static_cast<std::size_t>(M));
  // Bounds: f >= 1 inside, f <= -1 outside; where the label touches another label (26-neighbours, a
  // superset of the Freudenthal edges) f = +1 at its own and -1 at the other label's points, so that the
  // surfaces of both meet at the edge midpoints there and never overlap (f_A + f_B <= 0 at every corner
  // of every tetrahedron, hence everywhere: the linear interpolants cannot both be positive).
  std::vector<double> lower(static_cast<std::size_t>(M)), upper(static_cast<std::size_t>(M));
  auto kind = [&](Index i, Index j, Index k) -> int {
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) return 0;
    return grid.inside[static_cast<std::size_t>(grid.at(i, j, k))];
  };
  for (Index v = 0; v < M; ++v) {
    const Index p = point[static_cast<std::size_t>(v)];
    const std::size_t u = static_cast<std::size_t>(v);
    x[u] = f[static_cast<std::size_t>(p)];
    const int c = grid.inside[static_cast<std::size_t>(p)];
    lower[u] = c == 1 ? 1.0 : -big;
    upper[u] = c == 1 ? big : -1.0;
    if (c == 0) continue;
    const Index i = p % n[0], j = (p / n[0]) % n[1], k = p / (n[0] * n[1]);
    bool contact = false;
    for (int dz = -1; dz <= 1 && !contact; ++dz)
      for (int dy = -1; dy <= 1 && !contact; ++dy)
        for (int dx = -1; dx <= 1 && !contact; ++dx) contact = kind(i + dx, j + dy, k + dz) == 3 - c;
    if (contact) lower[u] = upper[u] = c == 1 ? 1.0 : -1.0;
    x[u] = std::clamp(x[u], lower[u], upper[u]);
  }
  y = x;
  double tk = 1;
  for (int it = 0; it < options.max_iterations; ++it) {
    std::fill(g.begin(), g.end(), 0.0);
    for (const Term& t : terms) {
      double r = 0;
      for (int q = 0; q < t.count; ++q) r += t.w[static_cast<std::size_t>(q)] * y[static_cast<std::size_t>(t.idx[static_cast<std::size_t>(q)])];
      for (int q = 0; q < t.count; ++q) g[static_cast<std::size_t>(t.idx[static_cast<std::size_t>(q)])] += t.w[static_cast<std::size_t>(q)] * r;
    }
    double change = 0, restart = 0;
    for (Index v = 0; v < M; ++v) {
      const std::size_t u = static_cast<std::size_t>(v);
      double z = y[u] - g[u] / L;
      z = std::clamp(z, lower[u], upper[u]);
      xn[u] = z;
      change = std::max(change, std::abs(z - x[u]));
      restart += (y[u] - z) * (z - x[u]);
    }
    const double tn = 0.5 * (1 + std::sqrt(1 + 4 * tk * tk));
    const double beta = restart > 0 ? 0.0 : (tk - 1) / tn;
    tk = restart > 0 ? 1.0 : tn;
    for (Index v = 0; v < M; ++v) {
      const std::size_t u = static_cast<std::size_t>(v);
      y[u] = xn[u] + beta * (xn[u] - x[u]);
      x[u] = xn[u];
    }
    if (change < options.tolerance) break;
  }
  for (Index v = 0; v < M; ++v) f[static_cast<std::size_t>(point[static_cast<std::size_t>(v)])] = x[static_cast<std::size_t>(v)];
  return f;
}

} // namespace grainshape::imaging::internal
