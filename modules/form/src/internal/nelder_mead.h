#pragma once
// Local maximisation of a piecewise-smooth function of a point by restarted Nelder–Mead (private to the
// form module). Reference: J.A. Nelder, R. Mead (1965), "A simplex method for function minimization",
// The Computer Journal 7(4), 308–313 (standard coefficients: reflection 1, expansion 2, contraction ½,
// shrink ½).
#include <Eigen/Core>

#include <algorithm>
#include <array>

namespace grainshape::internal {

struct LocalMaximum {
  double value;
  Eigen::Vector3d point;
};

/// Maximises f from `start` (value `start_value`): Nelder–Mead with an axis-aligned simplex of edge
/// `step`, restarted with the edge divided by 8 down to `min_step`; at most 400 iterations per restart,
/// converged when the simplex's values agree to value_tol and its points to point_tol. Restarts escape
/// the kinks of a distance function. Never returns less than the start.
template <class F>
LocalMaximum maximise_nelder_mead(const F& f, const Eigen::Vector3d& start, double start_value, double step,
                                  double min_step, double value_tol, double point_tol) {
  LocalMaximum cur{start_value, start};
  for (; step > min_step; step *= 0.125) {
    std::array<Eigen::Vector3d, 4> x;
    std::array<double, 4> fx;
    x[0] = cur.point;
    for (int k = 0; k < 3; ++k) x[static_cast<size_t>(k + 1)] = cur.point + step * Eigen::Vector3d::Unit(k);
    for (size_t k = 0; k < 4; ++k) fx[k] = f(x[k]);
    for (int iter = 0; iter < 400; ++iter) {
      std::array<size_t, 4> o{0, 1, 2, 3};
      std::sort(o.begin(), o.end(), [&](size_t a, size_t b) { return fx[a] > fx[b]; });
      if (fx[o[0]] - fx[o[3]] <= value_tol && (x[o[0]] - x[o[3]]).norm() <= point_tol) break;
      const Eigen::Vector3d centroid = (x[o[0]] + x[o[1]] + x[o[2]]) / 3;
      const Eigen::Vector3d xr = centroid + (centroid - x[o[3]]);
      const double fr = f(xr);
      if (fr > fx[o[0]]) {
        const Eigen::Vector3d xe = centroid + 2 * (centroid - x[o[3]]);
        const double fe = f(xe);
        if (fe > fr) {
          x[o[3]] = xe;
          fx[o[3]] = fe;
        } else {
          x[o[3]] = xr;
          fx[o[3]] = fr;
        }
      } else if (fr > fx[o[2]]) {
        x[o[3]] = xr;
        fx[o[3]] = fr;
      } else {
        const Eigen::Vector3d xc = centroid + 0.5 * (x[o[3]] - centroid);
        const double fc = f(xc);
        if (fc > fx[o[3]]) {
          x[o[3]] = xc;
          fx[o[3]] = fc;
        } else {
          for (size_t k = 1; k < 4; ++k) {
            x[o[k]] = x[o[0]] + 0.5 * (x[o[k]] - x[o[0]]);
            fx[o[k]] = f(x[o[k]]);
          }
        }
      }
    }
    const size_t ib = static_cast<size_t>(std::max_element(fx.begin(), fx.end()) - fx.begin());
    if (fx[ib] > cur.value) cur = {fx[ib], x[ib]};
  }
  return cur;
}

} // namespace grainshape::internal
