#pragma once
// Inside test for points against a closed triangle mesh by vertical rays (private to the form module).
#include "grainshape/core/mesh.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace grainshape::internal {

// Inside test by vertical rays: the triangles are bucketed by their xy bounding boxes, and the signed
// crossings (sign of the normal's z) above a point sum to its winding number, which stays correct for
// self-overlapping surfaces. A ray that grazes an edge or vertex is moved sideways by a tiny amount.
class RayCaster {
public:
  RayCaster(const Mesh& mesh, double h) : mesh_(mesh) {
    lo_ = mesh.V.colwise().minCoeff().head<2>().transpose();
    const Eigen::Vector2d hi = mesh.V.colwise().maxCoeff().head<2>().transpose();
    nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo_.x()) / h)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo_.y()) / h)));
    cell_ = h;
    perturb_ = 1e-7 * h;
    bucket_.resize(static_cast<size_t>(nx_) * static_cast<size_t>(ny_));
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (int k = 0; k < 3; ++k) {
        x0 = std::min(x0, mesh.V(mesh.F(f, k), 0));
        x1 = std::max(x1, mesh.V(mesh.F(f, k), 0));
        y0 = std::min(y0, mesh.V(mesh.F(f, k), 1));
        y1 = std::max(y1, mesh.V(mesh.F(f, k), 1));
      }
      // One cell of margin covers the perturbed rays.
      for (int i = cx(x0) - 1; i <= cx(x1) + 1; ++i)
        for (int j = cy(y0) - 1; j <= cy(y1) + 1; ++j)
          if (i >= 0 && i < nx_ && j >= 0 && j < ny_) bucket_[idx(i, j)].push_back(static_cast<int>(f));
    }
  }

  // Crossings (z, sign) of the vertical line through (x, y), sorted by z; false when it grazes an edge.
  bool crossings(double x, double y, std::vector<std::pair<double, int>>& out) const {
    out.clear();
    const int i = cx(x), j = cy(y);
    if (i < 0 || i >= nx_ || j < 0 || j >= ny_) return true;
    for (int f : bucket_[idx(i, j)]) {
      const Eigen::RowVector3d a = mesh_.V.row(mesh_.F(f, 0)), b = mesh_.V.row(mesh_.F(f, 1)),
                               c = mesh_.V.row(mesh_.F(f, 2));
      const double area = orient(a, b, c.x(), c.y());
      if (area == 0) continue; // vertical or degenerate: no crossing
      const double w0 = orient(b, c, x, y), w1 = orient(c, a, x, y), w2 = orient(a, b, x, y);
      const double eps = 1e-12 * std::abs(area);
      if (std::abs(w0) <= eps || std::abs(w1) <= eps || std::abs(w2) <= eps) {
        if ((w0 >= -eps) == (area > 0) && (w1 >= -eps) == (area > 0) && (w2 >= -eps) == (area > 0)) return false;
        continue;
      }
      if ((w0 > 0) != (area > 0) || (w1 > 0) != (area > 0) || (w2 > 0) != (area > 0)) continue;
      const double z = (w0 * a.z() + w1 * b.z() + w2 * c.z()) / area;
      out.emplace_back(z, area > 0 ? 1 : -1);
    }
    std::sort(out.begin(), out.end());
    return true;
  }

  // Winding numbers at the heights zs (ascending) on the vertical line through (x, y).
  void winding_column(double x, double y, const std::vector<double>& zs, std::vector<int>& w) const {
    std::vector<std::pair<double, int>> hits;
    for (int attempt = 0; attempt < 8; ++attempt) {
      const double dx = perturb_ * attempt * 0.6180339887, dy = perturb_ * attempt * 0.4142135624;
      if (crossings(x + dx, y + dy, hits)) break;
    }
    w.assign(zs.size(), 0);
    int above = 0;
    for (const auto& hit : hits) above += hit.second;
    size_t h = 0;
    for (size_t k = 0; k < zs.size(); ++k) {
      while (h < hits.size() && hits[h].first <= zs[k]) above -= hits[h++].second;
      w[k] = above;
    }
  }

  bool inside(const Eigen::Vector3d& p) const {
    std::vector<int> w;
    winding_column(p.x(), p.y(), {p.z()}, w);
    return w[0] > 0;
  }

private:
  static double orient(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b, double x, double y) {
    return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
  }
  [[nodiscard]] int cx(double x) const { return static_cast<int>(std::floor((x - lo_.x()) / cell_)); }
  [[nodiscard]] int cy(double y) const { return static_cast<int>(std::floor((y - lo_.y()) / cell_)); }
  [[nodiscard]] size_t idx(int i, int j) const {
    return static_cast<size_t>(i) * static_cast<size_t>(ny_) + static_cast<size_t>(j);
  }

  const Mesh& mesh_;
  Eigen::Vector2d lo_;
  int nx_ = 1, ny_ = 1;
  double cell_ = 1, perturb_ = 0;
  std::vector<std::vector<int>> bucket_;
};

} // namespace grainshape::internal
