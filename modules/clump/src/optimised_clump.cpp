#include "grainshape/clump/optimised_clump.h"

#include "grainshape/clump/ferellec_mcdowell.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "internal/particle.h"
#include "internal/voxels.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <random>
#include <iomanip>
#include <sstream>
#include <vector>

namespace grainshape {
namespace {

struct Ball {
  Eigen::Vector3d c; // voxel units, grid coordinates of voxel centres are integers
  double r;
};

/// Coverage counts of the clump over the sample grid and the symmetric difference they give.
class Coverage {
public:
  Coverage(const internal::VoxelGrid& g, const Eigen::Vector3d& centroid) : g_(g), count_(g.size(), 0), c_(centroid) {
    for (std::uint8_t v : g.inside) state_.symdiff += v;
  }

  template <class F> void for_each_voxel(const Ball& b, F&& f) const {
    const int i0 = std::max(0, static_cast<int>(std::ceil(b.c.x() - b.r))), i1 = std::min(g_.n[0] - 1, static_cast<int>(std::floor(b.c.x() + b.r)));
    const int j0 = std::max(0, static_cast<int>(std::ceil(b.c.y() - b.r))), j1 = std::min(g_.n[1] - 1, static_cast<int>(std::floor(b.c.y() + b.r)));
    const int k0 = std::max(0, static_cast<int>(std::ceil(b.c.z() - b.r))), k1 = std::min(g_.n[2] - 1, static_cast<int>(std::floor(b.c.z() + b.r)));
    const double r2 = b.r * b.r;
    for (int k = k0; k <= k1; ++k) {
      const double dz = k - b.c.z();
      for (int j = j0; j <= j1; ++j) {
        const double dy = j - b.c.y(), ryz = r2 - dz * dz - dy * dy;
        if (ryz < 0) continue;
        const double w = std::sqrt(ryz);
        const int a0 = std::max(i0, static_cast<int>(std::ceil(b.c.x() - w))), a1 = std::min(i1, static_cast<int>(std::floor(b.c.x() + w)));
        for (int i = a0; i <= a1; ++i) f(g_.index(i, j, k), i, j, k);
      }
    }
  }
  void add(const Ball& b, int delta) {
    for_each_voxel(b, [&](std::size_t s, int i, int j, int k) {
      if (delta > 0 ? count_[s] == 0 : count_[s] == 1) tally(state_, s, i, j, k, delta);
      count_[s] += delta;
    });
  }
  /// Sums over the covered voxels: symmetric difference (voxels), covered count, and second moments
  /// Σ d dᵀ (d = voxel − particle centroid, voxel units) as xx, yy, zz, xy, xz, yz.
  struct State {
    long symdiff = 0, covered = 0;
    long outside = 0; ///< covered voxels outside the particle (the uncovered ones are symdiff − outside)
    double m[6] = {0, 0, 0, 0, 0, 0};
    double s1[3] = {0, 0, 0}; ///< first moments Σ d
  };
  /// State if ball `from` were replaced by `to`.
  [[nodiscard]] State change(const Ball& from, const Ball& to) const {
    State t = state_;
    // Voxels only in `to` become covered if no other ball covers them; voxels only in `from` may lose cover.
    for_each_voxel(to, [&](std::size_t s, int i, int j, int k) {
      if (count_[s] == 0 && !in_ball(from, i, j, k)) tally(t, s, i, j, k, +1);
    });
    for_each_voxel(from, [&](std::size_t s, int i, int j, int k) {
      if (count_[s] == 1 && !in_ball(to, i, j, k)) tally(t, s, i, j, k, -1);
    });
    return t;
  }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const std::vector<int>& counts() const { return count_; }

private:
  [[nodiscard]] static bool in_ball(const Ball& b, int i, int j, int k) {
    return (Eigen::Vector3d(i, j, k) - b.c).squaredNorm() <= b.r * b.r;
  }
  void tally(State& t, std::size_t s, int i, int j, int k, int sign) const {
    t.symdiff += g_.inside[s] ? -sign : sign;
    t.outside += g_.inside[s] ? 0 : sign;
    t.covered += sign;
    const double x = i - c_.x(), y = j - c_.y(), z = k - c_.z();
    t.m[0] += sign * x * x, t.m[1] += sign * y * y, t.m[2] += sign * z * z;
    t.m[3] += sign * x * y, t.m[4] += sign * x * z, t.m[5] += sign * y * z;
    t.s1[0] += sign * x, t.s1[1] += sign * y, t.s1[2] += sign * z;
  }
  const internal::VoxelGrid& g_;
  std::vector<int> count_;
  State state_;
  Eigen::Vector3d c_;
};

/// The particle as the objective sees it: inside-voxel count, centroid and principal moments of the
/// voxelised particle (voxel units), so that clump and particle are discretised alike.
struct Target {
  long inside = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d moments = Eigen::Vector3d::Ones(); ///< principal moments (unit voxel mass), ascending
  double gyration = 1; ///< radius of gyration (voxel units): scale of the centroid-offset term
};

Eigen::Matrix3d second_moments(const double m[6]) {
  Eigen::Matrix3d M;
  M << m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2];
  return M;
}

/// Principal moments, ascending, of the inertia tr(M)·1 − M of second moments M about the centroid.
Eigen::Vector3d principal_moments_of(const Eigen::Matrix3d& M) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(M.trace() * Eigen::Matrix3d::Identity() - M, Eigen::EigenvaluesOnly);
  return es.eigenvalues();
}

Target target_of(const internal::VoxelGrid& g) {
  Target t;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        if (g.inside[g.index(i, j, k)]) {
          t.centroid += Eigen::Vector3d(i, j, k);
          ++t.inside;
        }
  if (t.inside == 0) return t;
  t.centroid /= static_cast<double>(t.inside);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        if (g.inside[g.index(i, j, k)]) {
          const Eigen::Vector3d d = Eigen::Vector3d(i, j, k) - t.centroid;
          M += d * d.transpose();
        }
  t.moments = principal_moments_of(M);
  t.gyration = std::sqrt(std::max(1e-30, M.trace() / static_cast<double>(t.inside)));
  return t;
}

/// Symmetric difference over the particle volume, plus |volume error|, the worst principal-moment error
/// and the centroid offset over the radius of gyration. The principal moments are those of the clump's
/// inertia about its own centroid, compared in ascending order with the particle's — what clump_quality
/// and the validation report. Taking the second moments about the particle's centroid instead (before
/// 2026-12) let a clump huddled in a flake's thick part buy second moment with a centroid shift: the
/// voxel objective read 3% while the true principal moments were 43% low. Bounding the moment errors by
/// Gershgorin discs in the particle's frame (diagonal error + |off-diagonals|) also works but is so
/// strict that it costs shape (femur, 10 spheres: symmetric difference 0.31 vs 0.24). The symmetric
/// difference alone leaves a cube's corners empty (−4.9% volume, −10.6% moments with 10 spheres); the
/// global terms pull mass there.
/// Volume error, worst principal-moment error and centroid offset / r_g of the clump on the voxels.
struct MassErrors {
  double volume = 0, moments = 0, centroid = 0;
};
MassErrors mass_errors(const Coverage::State& s, const Target& t) {
  const double n = static_cast<double>(t.inside);
  const double covered = std::max(1.0, static_cast<double>(s.covered));
  const Eigen::Vector3d mean = Eigen::Vector3d(s.s1[0], s.s1[1], s.s1[2]) / covered;
  const Eigen::Matrix3d M = second_moments(s.m) - covered * mean * mean.transpose();
  return {std::abs(s.covered - n) / n,
          ((principal_moments_of(M) - t.moments).cwiseQuotient(t.moments)).cwiseAbs().maxCoeff(),
          mean.norm() / t.gyration};
}

/// The surface refinement's tolerances of the penalty (the mass-first objective has no penalty).
struct Tolerances {
  double volume = 0, moments = 0;
};

double objective(const Coverage::State& s, const Target& t, const ClumpObjectiveWeights& w,
                 const Tolerances& tol = {}) {
  const double n = static_cast<double>(t.inside);
  const MassErrors e = mass_errors(s, t);
  const double volume_tolerance = tol.volume, moment_tolerance = tol.moments;
  const double outside = static_cast<double>(s.outside) / n;
  const double symdiff = static_cast<double>(s.symdiff) / n;
  return w.symmetric_difference * symdiff + w.outside * outside + w.uncovered * (symdiff - outside) +
         w.volume * e.volume + w.moments * e.moments + w.centroid * e.centroid +
         w.mass_penalty * (std::max(0.0, e.volume - volume_tolerance) + std::max(0.0, e.moments - moment_tolerance));
}

/// Limits on the spheres, in voxel units of the grid the descent runs on.
struct SphereLimits {
  double min_radius = 0.5;
  double max_overlap = 0;       ///< ≤ 0: no limit
  bool one_sided_moves = false; ///< also try moving one side of a sphere (12 more moves per sphere)
  Tolerances tolerances;        ///< of the objective's mass penalty
};

/// The deepest overlap r_b + r_j − |c_b − c_j| of ball b (as `trial`) with the other balls.
double worst_overlap(const std::vector<Ball>& balls, std::size_t b, const Ball& trial) {
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < balls.size(); ++j)
    if (j != b) worst = std::max(worst, trial.r + balls[j].r - (trial.c - balls[j].c).norm());
  return worst;
}

/// Coordinate descent: per sphere, try ± steps of the radius and of each centre coordinate; halve a
/// sphere's step when nothing helps, until it is below min_step voxels.
double descend(const internal::VoxelGrid& g, const Target& t, std::vector<Ball>& balls, double min_step, int max_sweeps,
               bool coarse_start, const ClumpObjectiveWeights& w, const SphereLimits& lim) {
  const int moves = lim.one_sided_moves ? 20 : 8;
  for (Ball& b : balls) b.r = std::max(b.r, lim.min_radius);
  if (lim.max_overlap > 0) {
    // Make the start feasible: shrink both spheres of a pair that overlaps too deeply by half the excess
    // each (shrinking creates no new excess); a sphere at the minimum radius is not shrunk further.
    for (int pass = 0; pass < 100; ++pass) {
      bool changed = false;
      for (std::size_t i = 0; i < balls.size(); ++i)
        for (std::size_t j = i + 1; j < balls.size(); ++j) {
          const double excess = balls[i].r + balls[j].r - (balls[i].c - balls[j].c).norm() - lim.max_overlap;
          if (excess <= 1e-9) continue;
          const double ri = std::max(lim.min_radius, balls[i].r - 0.5 * excess);
          const double rj = std::max(lim.min_radius, balls[j].r - (excess - (balls[i].r - ri)));
          changed = changed || ri != balls[i].r || rj != balls[j].r;
          balls[i].r = ri;
          balls[j].r = rj;
        }
      if (!changed) break;
    }
  }
  Coverage cov(g, t.centroid);
  for (const Ball& b : balls) cov.add(b, +1);
  double f = objective(cov.state(), t, w, lim.tolerances);
  std::vector<double> step(balls.size());
  for (std::size_t b = 0; b < balls.size(); ++b) step[b] = coarse_start ? std::max(1.0, 0.25 * balls[b].r) : 1.0;
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    bool active = false;
    for (std::size_t b = 0; b < balls.size(); ++b) {
      if (step[b] < min_step) continue;
      active = true;
      const Ball cur = balls[b];
      Ball best = cur;
      double best_f = f;
      const double cur_overlap = lim.max_overlap > 0 ? worst_overlap(balls, b, cur) : 0;
      for (int move = 0; move < moves; ++move) {
        Ball trial = cur;
        const double d = (move % 2 ? -1 : 1) * step[b];
        if (move < 2) {
          trial.r = std::max(lim.min_radius, cur.r + d);
        } else if (move < 8) {
          trial.c(move / 2 - 1) += d;
        } else {
          // One side of the sphere moves by d along an axis, the opposite side stays: centre d/2, radius
          // ±d/2 (a single-coordinate step cannot do this without first making things worse).
          const int a = (move - 8) / 4, side = ((move - 8) / 2) % 2 ? -1 : 1;
          trial.c(a) += side * 0.5 * std::abs(d);
          trial.r = std::max(lim.min_radius, cur.r + 0.5 * d);
        }
        // Balls must stay inside the sample grid: beyond it protrusion would not be counted.
        bool fits = true;
        for (int a = 0; a < 3; ++a) fits = fits && trial.c(a) - trial.r >= 0 && trial.c(a) + trial.r <= g.n[a] - 1;
        if (!fits) continue;
        if (lim.max_overlap > 0) {
          const double o = worst_overlap(balls, b, trial);
          if (o > lim.max_overlap && o >= cur_overlap) continue;
        }
        const double tf = objective(cov.change(cur, trial), t, w, lim.tolerances);
        if (tf < best_f - 1e-12) {
          best_f = tf;
          best = trial;
        }
      }
      if (best_f < f) {
        cov.add(cur, -1);
        cov.add(best, +1);
        balls[b] = best;
        f = best_f;
      } else {
        step[b] /= 2;
      }
    }
    if (!active) break;
  }
  return f;
}

struct Candidate {
  int i, j, k;
  double r;
};

/// Medial candidates (inside voxels whose EDT is a local maximum over the 26 neighbours; radius = EDT −
/// ½ voxel, the distance to the surface) plus a lattice of ~4000 inside voxels, so that particles whose
/// EDT has few local maxima (a cube has one) still offer off-centre candidates; then lazy greedy maximal
/// coverage of the inside voxels (gains only shrink as voxels get covered).
std::vector<Candidate> candidates(const internal::VoxelGrid& g) {
  const std::vector<double> D = internal::squared_edt(g);
  std::vector<Candidate> cand;
  for (int k = 1; k + 1 < g.n[2]; ++k)
    for (int j = 1; j + 1 < g.n[1]; ++j)
      for (int i = 1; i + 1 < g.n[0]; ++i) {
        const double d = D[g.index(i, j, k)];
        if (d == 0) continue;
        bool is_max = true;
        for (int dk = -1; dk <= 1 && is_max; ++dk)
          for (int dj = -1; dj <= 1 && is_max; ++dj)
            for (int di = -1; di <= 1; ++di)
              if (D[g.index(i + di, j + dj, k + dk)] > d) {
                is_max = false;
                break;
              }
        if (is_max) cand.push_back({i, j, k, std::max(0.5, std::sqrt(d) - 0.5)});
      }
  {
    long inside = 0;
    for (std::uint8_t v : g.inside) inside += v;
    const int stride = std::max(1, static_cast<int>(std::ceil(std::cbrt(static_cast<double>(inside) / 4000.0))));
    for (int k = 0; k < g.n[2]; k += stride)
      for (int j = 0; j < g.n[1]; j += stride)
        for (int i = 0; i < g.n[0]; i += stride) {
          const double d = D[g.index(i, j, k)];
          if (d > 0) cand.push_back({i, j, k, std::max(0.5, std::sqrt(d) - 0.5)});
        }
  }
  if (cand.empty()) throw InvalidInputError("optimised clump: no voxel inside the particle; raise resolution");
  return cand;
}

std::vector<Ball> greedy_balls(const internal::VoxelGrid& g, int spheres) {
  const std::vector<Candidate> cand = candidates(g);
  std::vector<std::uint8_t> covered(g.size(), 0);
  const Coverage cov(g, Eigen::Vector3d::Zero());
  auto gain = [&](const Candidate& c) {
    long n = 0;
    cov.for_each_voxel({Eigen::Vector3d(c.i, c.j, c.k), c.r},
                       [&](std::size_t s, int, int, int) { n += g.inside[s] && !covered[s]; });
    return n;
  };
  using Entry = std::pair<long, int>; // gain, −index (ties: lowest index first)
  std::priority_queue<Entry> pq;
  for (std::size_t c = 0; c < cand.size(); ++c) pq.push({gain(cand[c]), -static_cast<int>(c)});
  std::vector<Ball> balls;
  while (static_cast<int>(balls.size()) < spheres && !pq.empty()) {
    auto [stale, negc] = pq.top();
    pq.pop();
    const Candidate& c = cand[static_cast<std::size_t>(-negc)];
    const long fresh = gain(c);
    if (fresh <= 0) continue;
    if (!pq.empty() && fresh < pq.top().first) {
      pq.push({fresh, negc});
      continue;
    }
    const Ball b{Eigen::Vector3d(c.i, c.j, c.k), c.r};
    cov.for_each_voxel(b, [&](std::size_t s, int, int, int) { covered[s] = 1; });
    balls.push_back(b);
  }
  return balls;
}

/// k-means (Lloyd) of the inside voxels, seeded by k-means++ with a fixed seed: one sphere per cluster at
/// its centroid, with the cluster's volume, so the spheres share the particle's mass the way its voxels
/// do (greedy inscribed spheres crowd into the thickest part of a flat grain).
std::vector<Ball> kmeans_balls(const internal::VoxelGrid& g, int spheres, std::uint64_t seed) {
  // Inside voxels on a lattice of stride s (≤ ~20,000 points), each standing for s³ voxels.
  long inside = 0;
  for (std::uint8_t v : g.inside) inside += v;
  const int stride = std::max(1, static_cast<int>(std::ceil(std::cbrt(static_cast<double>(inside) / 20000.0))));
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < g.n[2]; k += stride)
    for (int j = 0; j < g.n[1]; j += stride)
      for (int i = 0; i < g.n[0]; i += stride)
        if (g.inside[g.index(i, j, k)]) pts.emplace_back(i, j, k);
  if (pts.empty()) throw InvalidInputError("optimised clump: no voxel inside the particle; raise resolution");
  const int K = std::min<int>(spheres, static_cast<int>(pts.size()));
  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Eigen::Vector3d> c;
  std::vector<double> d2(pts.size(), std::numeric_limits<double>::infinity());
  c.push_back(pts[static_cast<std::size_t>(uniform() * static_cast<double>(pts.size())) % pts.size()]);
  while (static_cast<int>(c.size()) < K) {
    double total = 0;
    for (std::size_t p = 0; p < pts.size(); ++p) total += d2[p] = std::min(d2[p], (pts[p] - c.back()).squaredNorm());
    double u = uniform() * total;
    std::size_t pick = pts.size() - 1;
    for (std::size_t p = 0; p < pts.size(); ++p)
      if ((u -= d2[p]) < 0) {
        pick = p;
        break;
      }
    c.push_back(pts[pick]);
  }
  std::vector<int> label(pts.size(), -1);
  std::vector<long> count(K);
  for (int it = 0; it < 50; ++it) {
    bool changed = false;
    for (std::size_t p = 0; p < pts.size(); ++p) {
      int best = 0;
      double bd = (pts[p] - c[0]).squaredNorm();
      for (int q = 1; q < K; ++q)
        if (const double d = (pts[p] - c[q]).squaredNorm(); d < bd) bd = d, best = q;
      changed = changed || label[p] != best;
      label[p] = best;
    }
    std::vector<Eigen::Vector3d> sum(K, Eigen::Vector3d::Zero());
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t p = 0; p < pts.size(); ++p) sum[label[p]] += pts[p], ++count[label[p]];
    for (int q = 0; q < K; ++q)
      if (count[q] > 0) c[q] = sum[q] / static_cast<double>(count[q]);
    if (!changed) break;
  }
  std::vector<Ball> balls;
  for (int q = 0; q < K; ++q)
    if (count[q] > 0) balls.push_back({c[q], std::max(0.5, std::cbrt(3.0 * static_cast<double>(count[q]) * stride * stride * stride / (4.0 * std::numbers::pi)))});
  return balls;
}

/// Relocation rounds after a descent: the sphere whose removal raises the objective least is moved to the
/// candidate (medial or lattice inside voxel, radius its EDT) that covers the most particle voxels no
/// other sphere covers, and all spheres are descended again; kept when the objective falls, otherwise the
/// rounds stop. Coordinate descent alone cannot carry a sphere across the particle to an uncovered lobe.
double relocate(const internal::VoxelGrid& g, const Target& t, std::vector<Ball>& balls, double f, int rounds,
                double min_step, int max_sweeps, const ClumpObjectiveWeights& w, const SphereLimits& lim) {
  if (rounds <= 0 || balls.size() < 2) return f;
  const std::vector<Candidate> cand = candidates(g);
  for (int round = 0; round < rounds; ++round) {
    Coverage cov(g, t.centroid);
    for (const Ball& b : balls) cov.add(b, +1);
    std::size_t worst = 0;
    double worst_f = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < balls.size(); ++b) {
      cov.add(balls[b], -1);
      const double fb = objective(cov.state(), t, w, lim.tolerances);
      cov.add(balls[b], +1);
      if (fb < worst_f) worst_f = fb, worst = b;
    }
    cov.add(balls[worst], -1);
    const std::vector<int>& count = cov.counts();
    long best_gain = 0;
    const Candidate* pick = nullptr;
    for (const Candidate& c : cand) {
      if (c.r < lim.min_radius) continue;
      long gain = 0;
      cov.for_each_voxel({Eigen::Vector3d(c.i, c.j, c.k), c.r},
                         [&](std::size_t s, int, int, int) { gain += g.inside[s] && count[s] == 0; });
      if (gain > best_gain) best_gain = gain, pick = &c;
    }
    if (pick == nullptr) break;
    std::vector<Ball> trial = balls;
    trial[worst] = {Eigen::Vector3d(pick->i, pick->j, pick->k), pick->r};
    const double ft = descend(g, t, trial, min_step, max_sweeps, false, w, lim);
    if (!(ft < f - 1e-12)) break;
    balls = std::move(trial);
    f = ft;
  }
  return f;
}

internal::VoxelGrid sample_grid(const Mesh& mesh, int resolution) {
  const Eigen::Vector3d ext = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).transpose();
  // Room for protrusion: 1/8 of the longest edge on every side.
  return internal::voxelise(mesh, ext.maxCoeff() / resolution, std::max(6, resolution / 8));
}

/// The objective only sees the particle through its voxels. When the grid is too coarse for a thin
/// dimension (a 1000:1:1 needle at 96 voxels along its length is 1/10 of a voxel thick), the voxel
/// centres inside hold a volume unrelated to the particle's and the "optimal" clump follows them (90x
/// the needle's volume, 0.09x a 1000:1:1000 flake's): refuse instead of returning such a clump.
void require_resolved(const internal::VoxelGrid& g, double volume, int resolution, bool coarse) {
  const double inside = static_cast<double>(std::count(g.inside.begin(), g.inside.end(), std::uint8_t{1}));
  const double ratio = inside * g.h * g.h * g.h / volume;
  if (!(ratio >= 0.5 && ratio <= 1.5)) {
    std::ostringstream m;
    m << "optimised clump: at resolution " << resolution << " the " << (coarse ? "coarse (half-resolution) " : "")
      << "sample grid (voxel " << g.h << ") does not resolve the particle: its inside voxels hold ";
    if (ratio >= 10)
      m << std::setprecision(3) << ratio << " times the mesh volume";
    else
      m << std::fixed << std::setprecision(1) << ratio * 100 << "% of the mesh volume";
    m << "; raise resolution (the thinnest dimension must span a few voxels)";
    throw InvalidInputError(m.str());
  }
}

} // namespace

Clump optimised_clump(const Mesh& mesh, const OptimisedClumpOptions& o) {
  if (o.spheres < 1 || o.resolution < 8 || o.max_sweeps < 0 || o.restarts < 0)
    throw InvalidInputError("optimised clump: need spheres >= 1, resolution >= 8, max_sweeps >= 0, restarts >= 0");
  const ClumpObjectiveWeights& w = o.weights;
  for (double x : {w.symmetric_difference, w.outside, w.uncovered, w.volume, w.moments, w.centroid, w.mass_penalty,
                   w.mass_tolerance})
    if (!(std::isfinite(x) && x >= 0))
      throw InvalidInputError("optimised clump: objective weights must be finite and >= 0");
  if (!(w.symmetric_difference + w.outside + w.uncovered + w.volume + w.moments + w.centroid > 0))
    throw InvalidInputError("optimised clump: at least one objective weight must be > 0");
  if (!(std::isfinite(o.min_radius_fraction) && o.min_radius_fraction >= 0 && o.min_radius_fraction < 0.5))
    throw InvalidInputError("optimised clump: min_radius_fraction must be in [0, 0.5)");
  if (o.relocations < 0) throw InvalidInputError("optimised clump: relocations must be >= 0");
  if (o.refinement_continuation.empty())
    throw InvalidInputError("optimised clump: refinement_continuation needs at least one stage (1 = the weights as given)");
  for (double k : o.refinement_continuation)
    if (!(std::isfinite(k) && k > 0))
      throw InvalidInputError("optimised clump: refinement_continuation factors must be finite and > 0");
  if (!(std::isfinite(o.max_overlap_fraction) && o.max_overlap_fraction >= 0))
    throw InvalidInputError("optimised clump: max_overlap_fraction must be finite and >= 0");
  internal::require_outward_solid(mesh, "optimised clump");
  // Coarse to fine: greedy placement and the large steps on a half-resolution grid (1/8 of the voxels),
  // then steps of a fine voxel and below on the full grid.
  const bool two_level = o.optimise && o.resolution >= 32;
  const internal::VoxelGrid fine = sample_grid(mesh, o.resolution);
  const internal::VoxelGrid coarse = two_level ? sample_grid(mesh, o.resolution / 2) : internal::VoxelGrid{};
  const internal::VoxelGrid& first = two_level ? coarse : fine;
  const double volume = signed_volume(mesh);
  require_resolved(fine, volume, o.resolution, false);
  if (two_level) require_resolved(coarse, volume, o.resolution, true);
  const double d_eq = std::cbrt(6 * volume / std::numbers::pi);
  auto limits = [&](const internal::VoxelGrid& g, bool refine) {
    return SphereLimits{std::max(0.5, o.min_radius_fraction * d_eq / g.h), o.max_overlap_fraction * d_eq / g.h,
                        refine && o.one_sided_moves, Tolerances{}};
  };
  // The starts and their descent use the mass-first objective (the generator before the surface-fit
  // options); the surface refinement then descends from its result with `weights`, so the surface fit
  // starts where the mass properties are already matched and the penalty keeps them there.
  const ClumpObjectiveWeights base{1, 0, 0, 1, 1, 1, 0, 0};
  std::vector<Ball> balls = greedy_balls(first, o.spheres);
  if (o.optimise) {
    const Target t1 = target_of(first);
    // Several starts, each descended on the coarse grid; the lowest objective goes on to the fine grid
    // (ties keep the earlier start, so the result does not depend on timing or threads).
    const double coarse_min_step = two_level ? 0.5 : 0.25;
    double best = descend(first, t1, balls, coarse_min_step, o.max_sweeps, true, base, limits(first, false));
    for (int r = 0; r < o.restarts; ++r) {
      std::vector<Ball> km = kmeans_balls(first, o.spheres, o.seed + static_cast<std::uint64_t>(r));
      const double f = descend(first, t1, km, coarse_min_step, o.max_sweeps, true, base, limits(first, false));
      if (f < best) best = f, balls = std::move(km);
    }
    if (o.surface_start) {
      // Ferellec & McDowell 2010: spheres grown from surface vertices fit the surface closely but are
      // inscribed (volume and moments low); the descent trades some of that fit for the mass properties.
      FerellecMcDowellOptions fo;
      fo.max_spheres = o.spheres;
      const Clump fm = ferellec_mcdowell_clump(mesh, fo);
      std::vector<Ball> sb;
      const Eigen::Vector3d origin = first.centre(0, 0, 0);
      for (Eigen::Index k = 0; k < fm.size(); ++k) {
        Ball b{(fm.centres.row(k).transpose() - origin) / first.h, fm.radii(k) / first.h};
        bool fits = true;
        for (int a = 0; a < 3; ++a) fits = fits && b.c(a) - b.r >= 0 && b.c(a) + b.r <= first.n[a] - 1;
        if (fits) sb.push_back(b);
      }
      if (!sb.empty()) {
        const double f = descend(first, t1, sb, coarse_min_step, o.max_sweeps, false, base, limits(first, false));
        if (f < best) best = f, balls = std::move(sb);
      }
    }
    if (two_level) {
      const double s = coarse.h / fine.h;
      const Eigen::Vector3d shift = (coarse.centre(0, 0, 0) - fine.centre(0, 0, 0)) / fine.h;
      for (Ball& b : balls) b = {shift + s * b.c, s * b.r};
      descend(fine, target_of(fine), balls, 0.25, o.max_sweeps, false, base, limits(fine, false));
    }
    if (o.surface_refinement) {
      // Neither e_V nor e_I may grow beyond the larger of the mass-first clump's value and mass_tolerance
      // (penalty): the refinement improves the surface without giving up mass properties.
      const Target tf = target_of(fine);
      Coverage cov(fine, tf.centroid);
      for (const Ball& b : balls) cov.add(b, +1);
      const MassErrors e0 = mass_errors(cov.state(), tf);
      SphereLimits lr = limits(fine, true);
      lr.tolerances = {std::max(w.mass_tolerance, e0.volume), std::max(w.mass_tolerance, e0.moments)};
      // Continuation: the surface terms grow over the stages (a weak surface term first moves the spheres
      // where the mass terms allow, a strong one then fits the surface), instead of one descent at the
      // final weights, which stalls earlier (validation/clump_pareto: 50 spheres, 0.109 → 0.082 on
      // sh_grain_000, 0.091 → 0.079 on Human_femur).
      double f = 0;
      for (double k : o.refinement_continuation) {
        ClumpObjectiveWeights wk = w;
        wk.symmetric_difference *= k;
        wk.outside *= k;
        wk.uncovered *= k;
        f = descend(fine, tf, balls, 0.25, o.max_sweeps, false, wk, lr);
      }
      relocate(fine, tf, balls, f, o.relocations, 0.25, o.max_sweeps, w, lr);
    }
  }
  const internal::VoxelGrid& g = fine;
  const double h = fine.h;

  Clump clump;
  clump.method = "optimised";
  std::ostringstream ps;
  ps << "spheres=" << o.spheres << " resolution=" << o.resolution << " max_sweeps=" << o.max_sweeps
     << " optimise=" << (o.optimise ? 1 : 0) << " restarts=" << o.restarts << " seed=" << o.seed
     << " surface_start=" << (o.surface_start ? 1 : 0) << " surface_refinement=" << (o.surface_refinement ? 1 : 0)
     << " one_sided_moves=" << (o.one_sided_moves ? 1 : 0) << " continuation=" << [&] {
          std::ostringstream c;
          for (std::size_t i = 0; i < o.refinement_continuation.size(); ++i) c << (i ? "," : "") << o.refinement_continuation[i];
          return c.str();
        }() << " relocations=" << o.relocations
     << " weights=" << w.symmetric_difference << ',' << w.outside << ',' << w.uncovered << ',' << w.volume << ','
     << w.moments << ',' << w.centroid << ',' << w.mass_penalty << ',' << w.mass_tolerance
     << " min_radius_fraction=" << o.min_radius_fraction << " max_overlap_fraction=" << o.max_overlap_fraction;
  clump.parameters = ps.str();
  for (const Ball& b : balls) clump.add(g.centre(0, 0, 0) + h * b.c, h * b.r);
  if (clump.size() == 0) throw InvalidInputError("optimised clump: no sphere generated");
  return clump;
}

} // namespace grainshape
