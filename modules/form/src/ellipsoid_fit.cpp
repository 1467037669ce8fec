// Fitted ellipsoids: area-weighted algebraic least squares, the inertia-equivalent ellipsoid, and
// Khachiyan's minimum-volume enclosing ellipsoid with Todd–Yildirim away steps. No CGAL here: the
// hull comes from grainshape::convex_hull, the moments from grainshape::mass_properties.
#include "grainshape/form/ellipsoid_fit.h"
#include "internal/shared_pieces.h"

#include "grainshape/core/convex_hull.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "internal/input_checks.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace grainshape {
namespace {

// Semi-axes ascending with their axes as columns; deterministic signs (largest-magnitude component of
// columns 0 and 1 positive, as core's principal_frame) and right-handed (column 2 = column 0 × column 1).
void set_frame(Ellipsoid& e, const Eigen::Vector3d& radii, const Eigen::Matrix3d& vectors) {
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return radii[i] < radii[j]; });
  for (int k = 0; k < 3; ++k) {
    e.semi_axes[k] = radii[order[k]];
    e.axes.col(k) = vectors.col(order[k]).normalized();
  }
  for (int k = 0; k < 2; ++k) {
    Eigen::Index imax = 0;
    e.axes.col(k).cwiseAbs().maxCoeff(&imax);
    if (e.axes(imax, k) < 0) e.axes.col(k) = -e.axes.col(k);
  }
  e.axes.col(2) = e.axes.col(0).cross(e.axes.col(1)).normalized();
}

std::string format(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

// True when some undirected edge is used by other than exactly two faces.
bool has_boundary(const Mesh& mesh) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<size_t>(mesh.F.rows()) * 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) return true;
    i = j;
  }
  return false;
}

// Generalised winding number of the triangles about p (Jacobson et al. 2013): the signed solid angle
// over 4π, by the Van Oosterom–Strackee formula. 1 inside a closed outward surface; for an open
// surface the fraction of directions it covers as seen from p.
double winding_number(const Mesh& mesh, const Eigen::Vector3d& p) {
  double total = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose() - p;
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose() - p;
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2 * std::atan2(num, den);
  }
  return total / (4 * std::numbers::pi);
}

Ellipsoid fit_lsq(const Mesh& mesh) {
  const char* what = "fit_ellipsoid (lsq)";
  internal::require_points(mesh.V, 9, what);
  internal::require_faces(mesh, what);
  const Eigen::Index n = mesh.V.rows();

  // One third of each triangle's area to each of its corners: the lumped (barycentric) mass matrix.
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const double area = 0.5 * (b - a).cross(c - a).norm();
    for (int k = 0; k < 3; ++k) w[mesh.F(f, k)] += area / 3;
  }
  const double wsum = w.sum();
  if (!(wsum > 0)) throw InvalidInputError(std::string(what) + ": the surface has zero area");
  w /= wsum;

  // Centre and scale to unit RMS radius so the 10×10 scatter matrix is well conditioned.
  const Eigen::Vector3d g = (mesh.V.transpose() * w);
  const double scale = std::sqrt((mesh.V.rowwise() - g.transpose()).rowwise().squaredNorm().dot(w));
  if (!(scale > 0)) throw InvalidInputError(std::string(what) + ": all points coincide");

  // Monomials scaled by √2 on the cross terms make |p| = ‖A‖_F² + |b|² + c² rotation-invariant, so the
  // unit-norm fit does not depend on how the particle is oriented.
  const double r2 = std::numbers::sqrt2;
  Eigen::Matrix<double, 10, 10> S = Eigen::Matrix<double, 10, 10>::Zero();
  std::vector<Eigen::Vector3d> y(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d q = (mesh.V.row(i).transpose() - g) / scale;
    y[static_cast<size_t>(i)] = q;
    Eigen::Matrix<double, 10, 1> d;
    d << q.x() * q.x(), q.y() * q.y(), q.z() * q.z(), r2 * q.x() * q.y(), r2 * q.x() * q.z(), r2 * q.y() * q.z(),
        q.x(), q.y(), q.z(), 1.0;
    S.noalias() += w[i] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 10, 10>> es(S);
  const auto& mu = es.eigenvalues();
  // A second (near-)null direction means the data lie on a pencil of quadrics: flat, linear or too
  // few distinct points, so no unique ellipsoid exists.
  if (mu[1] <= 1e-10 * mu[9])
    throw SolverError(std::string(what) + ": the points do not determine a unique quadric (flat or "
                                          "degenerate data; second scatter eigenvalue " +
                      format(mu[1] / mu[9]) + " of the largest)");
  const Eigen::Matrix<double, 10, 1> p = es.eigenvectors().col(0);

  Eigen::Matrix3d A;
  A << p[0], p[3] / r2, p[4] / r2, p[3] / r2, p[1], p[5] / r2, p[4] / r2, p[5] / r2, p[2];
  Eigen::Vector3d b(p[6] / 2, p[7] / 2, p[8] / 2);
  double c = p[9];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ea(A);
  Eigen::Vector3d lambda = ea.eigenvalues();
  if (lambda[2] < 0) {
    A = -A;
    b = -b;
    c = -c;
    ea.compute(A);
    lambda = ea.eigenvalues();
  }
  if (!(lambda[0] > 1e-12 * lambda[2]))
    throw SolverError(std::string(what) + ": the fitted quadric is not an ellipsoid (eigenvalues " +
                      format(lambda[0]) + ", " + format(lambda[1]) + ", " + format(lambda[2]) +
                      " of its quadratic part: hyperboloid, paraboloid or cylinder); partial or flat data?");
  const Eigen::Vector3d y0 = -A.ldlt().solve(b);
  const double k = y0.dot(A * y0) - c;
  if (!(k > 0))
    throw SolverError(std::string(what) + ": the fitted quadric is an empty (imaginary) ellipsoid");

  Ellipsoid e;
  e.method = EllipsoidMethod::Lsq;
  e.center = g + scale * y0;
  Eigen::Vector3d radii;
  for (int i = 0; i < 3; ++i) radii[i] = scale * std::sqrt(k / lambda[i]);
  set_frame(e, radii, ea.eigenvectors());

  // Sampson's first-order geometric distance Q/|∇Q|, area-weighted RMS, back in length units.
  double ss = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d& q = y[static_cast<size_t>(i)];
    const double Q = q.dot(A * q) + 2 * b.dot(q) + c;
    const double grad = (2 * (A * q + b)).norm();
    if (grad > 0) ss += w[i] * (Q / grad) * (Q / grad);
  }
  e.residual = scale * std::sqrt(ss);

  // An open surface (a scan of part of a particle) fits exactly the ellipsoid of any patch it lies on,
  // so the quadric alone cannot tell a cap from a whole. Require the data to surround the centre.
  if (has_boundary(mesh)) {
    const double coverage = std::abs(winding_number(mesh, e.center));
    if (coverage < 0.5)
      throw SolverError(std::string(what) + ": the open surface covers only " + format(100 * coverage) +
                        "% of the directions around the fitted centre (a partial cap?); the ellipsoid "
                        "would be extrapolated");
  }
  return e;
}

// Inertia-equivalent ellipsoid. A solid ellipsoid with semi-axes a₁, a₂, a₃ along its axes has
// I₁/m = (a₂² + a₃²)/5 (cyclically), so a₁² = 5(I₂ + I₃ − I₁)/(2m): the same mass-normalised principal
// moments as the particle (density-free, since I ∝ ρ and m ∝ ρ).
Ellipsoid fit_inertia(const Mesh& mesh, const MassProperties* shared_mass) {
  const char* what = "fit_ellipsoid (inertia)";
  internal::require_points(mesh.V, 4, what);
  internal::require_faces(mesh, what);
  const MassProperties mp = shared_mass ? *shared_mass : mass_properties(mesh);
  if (!(mp.volume > 0))
    throw TopologyError(std::string(what) + ": the mesh encloses a non-positive volume (" + format(mp.volume) +
                        "): oriented inward or flat");
  const Eigen::Vector3d& I = mp.principal_moments;
  const double sum = I.sum();
  Eigen::Vector3d radii;
  for (int i = 0; i < 3; ++i) {
    const double a2 = 5 * (sum - 2 * I[i]) / (2 * mp.mass);
    if (!(a2 > 0) || !std::isfinite(a2))
      throw SolverError(std::string(what) + ": principal moments " + format(I[0]) + ", " + format(I[1]) + ", " +
                        format(I[2]) + " admit no ellipsoid (flat particle)");
    radii[i] = std::sqrt(a2);
  }
  Ellipsoid e;
  e.method = EllipsoidMethod::Inertia;
  e.center = mp.centroid;
  set_frame(e, radii, mp.principal_axes);
  return e;
}

// A near-optimal design for the lifted MVEE problem by a primal–dual interior-point method (as Sun &
// Freund 2004, "Computation of minimum-volume covering ellipsoids", Operations Research 52(5)):
//   minimise −log det A  subject to  q_iᵀ A q_i + s_i = 1, s_i ≥ 0,
// over the 10 entries a of the symmetric 4×4 matrix A (q_iᵀ A q_i = φ_i·a), with multipliers u_i ≥ 0.
// The KKT conditions are A⁻¹ = Σ u_i q_i q_iᵀ, φ_iᵀa + s_i = 1 and u_i s_i = 0; Σ u_i = 4 at the
// optimum, and u/Σu is then the optimal design of the dual (Khachiyan's) problem. Each Newton step
// of the perturbed conditions u_i s_i = σμ reduces to one 10×10 system (H + Φ diag(u/s) Φᵀ) Δa = r,
// so an iteration costs O(n), and a few dozen iterations suffice whatever the point set. The slacks
// s_i are variables, not 1 − φ_i·a, so the small slacks of the support points keep their digits.
// The coordinate steps below instead slow down when hundreds of points lie on or near the optimal
// ellipsoid (a near-spherical particle: 10^5 of them reach only ε ≈ 1e-5 on a perturbed 642-vertex
// icosphere, and fail on SHAPE's Sphere_R_1 and femur meshes). The weights returned are a warm start:
// fit_mvee recomputes M from them and certifies ε itself.
Eigen::VectorXd mvee_interior_point_design(const Eigen::Matrix<double, 4, Eigen::Dynamic>& Q_in, double target) {
  const Eigen::Index n = Q_in.cols();
  // The optimal design is invariant under any linear map q → T q of the lifted points (every
  // q_iᵀ X(u)⁻¹ q_i is), so the points are whitened first by the equal-weight moment matrix
  // Q Qᵀ/n = L Lᵀ: on a 1000:1 needle or flake the Newton systems would otherwise span 12 orders of
  // magnitude.
  const Eigen::Matrix4d X0 = Q_in * Q_in.transpose() / static_cast<double>(n);
  const Eigen::LLT<Eigen::Matrix4d> chol(X0);
  if (chol.info() != Eigen::Success) return Eigen::VectorXd::Constant(n, std::nan(""));
  const Eigen::Matrix<double, 4, Eigen::Dynamic> Q = chol.matrixL().solve(Q_in);
  constexpr int m = 10;
  static constexpr int J[m] = {0, 1, 2, 3, 0, 0, 0, 1, 1, 2}, K[m] = {0, 1, 2, 3, 1, 2, 3, 2, 3, 3};
  // φ_i: q_iᵀ A q_i = φ_i · a for the entries a of A (off-diagonal entries count twice).
  Eigen::Matrix<double, m, Eigen::Dynamic> Phi(m, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int t = 0; t < m; ++t) Phi(t, i) = (J[t] == K[t] ? 1.0 : 2.0) * Q(J[t], i) * Q(K[t], i);
  auto matrix = [&](const Eigen::Matrix<double, m, 1>& x) {
    Eigen::Matrix4d A;
    for (int t = 0; t < m; ++t) A(J[t], K[t]) = A(K[t], J[t]) = x[t];
    return A;
  };
  std::array<Eigen::Matrix4d, m> E; // symmetric basis: dA = Σ da_t E_t
  for (int t = 0; t < m; ++t) {
    E[t].setZero();
    E[t](J[t], K[t]) = E[t](K[t], J[t]) = 1;
  }
  // Start strictly inside: A = I / (2 max |q|²), s = 1 − φ·a ≥ 1/2, u = 4/n (Σ u = 4).
  Eigen::Matrix<double, m, 1> a = Eigen::Matrix<double, m, 1>::Zero();
  const double r2 = Q.colwise().squaredNorm().maxCoeff();
  for (int t = 0; t < 4; ++t) a[t] = 1 / (2 * r2);
  Eigen::VectorXd s = (1.0 - (Phi.transpose() * a).array()).matrix();
  Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 4.0 / static_cast<double>(n));
  const double nn = static_cast<double>(n);
  for (int it = 0; it < 200; ++it) {
    const double mu = u.dot(s) / nn;
    const Eigen::Matrix4d B = matrix(a).inverse();
    // Gradient and Hessian of −log det A in the entries a: −w_t B_jk and tr(B E_t B E_u).
    Eigen::Matrix<double, m, 1> g;
    Eigen::Matrix<double, m, m> H;
    for (int t = 0; t < m; ++t) {
      g[t] = -(J[t] == K[t] ? 1.0 : 2.0) * B(J[t], K[t]);
      const Eigen::Matrix4d BEB = B * E[t] * B;
      for (int v = t; v < m; ++v) H(t, v) = H(v, t) = (BEB * E[v]).trace();
    }
    const Eigen::Matrix<double, m, 1> r_d = g + Phi * u;                   // stationarity
    const Eigen::VectorXd r_p = (Phi.transpose() * a + s).array() - 1.0;    // feasibility
    // Stop once the design u/Σu would be within `target` (ε ≤ nμ/4 on the central path) and the
    // residuals are negligible.
    if (nn * mu / 4 <= target && r_p.lpNorm<Eigen::Infinity>() < 1e-12 && r_d.lpNorm<Eigen::Infinity>() < 1e-9 * (1 + g.norm()))
      break;
    const double sigma = 0.1;
    const Eigen::VectorXd r_c = (sigma * mu - u.array() * s.array()).matrix(); // complementarity
    const Eigen::VectorXd D = u.cwiseQuotient(s);
    const Eigen::Matrix<double, m, m> M = H + Phi * D.asDiagonal() * Phi.transpose();
    const Eigen::VectorXd w = (r_c.array() / s.array() + D.array() * r_p.array()).matrix();
    const Eigen::Matrix<double, m, 1> da = M.ldlt().solve(-r_d - Phi * w);
    const Eigen::VectorXd ds = -r_p - Phi.transpose() * da;
    const Eigen::VectorXd du = ((r_c.array() - u.array() * ds.array()) / s.array()).matrix();
    // Fraction to the boundary (0.99) for s and u; halve further while A is not positive definite.
    double step = 1;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (ds[i] < 0) step = std::min(step, -0.99 * s[i] / ds[i]);
      if (du[i] < 0) step = std::min(step, -0.99 * u[i] / du[i]);
    }
    while (step > 1e-12 && matrix(a + step * da).llt().info() != Eigen::Success) step *= 0.5;
    if (!(step > 1e-12)) break; // no progress left in floating point
    a += step * da;
    s += step * ds;
    u += step * du;
  }
  return u / u.sum();
}

// Khachiyan (1996) with the away steps of Todd & Yildirim (2007) on the hull vertices. u are the
// weights of the lifted points q = (p, 1); M_i = q_iᵀ X(u)⁻¹ q_i with X = Σ u_i q_i q_iᵀ, and at the
// optimum max M_i = d + 1 = 4. X⁻¹ and M are updated by Sherman–Morrison (O(n) per iteration) and
// recomputed from scratch every 64 iterations, when the points that provably cannot touch the optimal
// ellipsoid are also dropped (Harman & Pronzato 2007): on the thesis torus's 15,300 hull vertices
// this cuts the cost per iteration several-fold.
Ellipsoid fit_mvee(const Mesh& mesh, const EllipsoidOptions& opt, const ConvexHull* shared_hull) {
  const char* what = "fit_ellipsoid (mvee)";
  internal::require_points(mesh.V, 4, what);
  if (!(opt.mvee_tolerance > 0) || opt.max_iterations < 1)
    throw InvalidInputError(std::string(what) + ": mvee_tolerance must be > 0 and max_iterations ≥ 1");
  const ConvexHull own = shared_hull ? ConvexHull{} : convex_hull(mesh.V);
  const ConvexHull& hull = shared_hull ? *shared_hull : own;
  const Eigen::Index n_all = hull.mesh.V.rows();
  const Eigen::Vector3d g = hull.mesh.V.colwise().mean().transpose();
  const double scale = (hull.mesh.V.rowwise() - g.transpose()).rowwise().norm().maxCoeff();
  Eigen::Matrix<double, 4, Eigen::Dynamic> Q_all(4, n_all);
  for (Eigen::Index i = 0; i < n_all; ++i) {
    Q_all.block<3, 1>(0, i) = (hull.mesh.V.row(i).transpose() - g) / scale;
    Q_all(3, i) = 1;
  }
  constexpr double d1 = 4; // d + 1
  Eigen::Matrix<double, 4, Eigen::Dynamic> Q = Q_all;
  Eigen::Index n = n_all;
  Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
  Eigen::Matrix4d Xinv;
  Eigen::VectorXd M(n);
  auto recompute = [&] {
    const Eigen::Matrix4d X = Q * u.asDiagonal() * Q.transpose();
    Xinv = X.inverse();
    M = (Q.array() * (Xinv * Q).array()).colwise().sum().transpose();
  };
  // Harman–Pronzato bound: with ε = max M / (d+1) − 1, a point with M below (d+1)(1 + ε/2 −
  // √(ε(4 + ε − 4/(d+1)))/2) has zero weight in every optimal design.
  auto eliminate = [&] {
    const double eps = M.maxCoeff() / d1 - 1;
    const double bound = d1 * (1 + eps / 2 - std::sqrt(eps * (4 + eps - 4 / d1)) / 2);
    Eigen::Index kept = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (M[i] >= bound) {
        Q.col(kept) = Q.col(i);
        u[kept] = u[i];
        ++kept;
      }
    if (kept == n || kept < 4) return;
    n = kept;
    Q.conservativeResize(4, n);
    u.conservativeResize(n);
    u /= u.sum();
    recompute();
  };
  recompute();
  // Equal weights are optimal for symmetric point sets (an affine image of a Platonic solid or an
  // icosphere): then no iteration is needed. Otherwise the interior-point design is the start; it is
  // usually within the tolerance already, and the coordinate steps finish what rounding left.
  if (const double eps_equal = M.maxCoeff() / d1 - 1; eps_equal > opt.mvee_tolerance) {
    const Eigen::VectorXd equal = u;
    u = mvee_interior_point_design(Q, 0.25 * opt.mvee_tolerance);
    if (u.allFinite() && u.minCoeff() >= 0) recompute();
    // Should rounding ever spoil the interior-point design (a near-singular 10×10 system on
    // needle- or sheet-like data), the coordinate steps start from equal weights as before.
    if (!u.allFinite() || !(u.minCoeff() >= 0) || !(M.maxCoeff() / d1 - 1 <= eps_equal)) {
      u = equal;
      recompute();
    }
  }
  int it = 0;
  double eps = 0;
  for (;; ++it) {
    Eigen::Index j = 0;
    const double Mmax = M.maxCoeff(&j);
    eps = Mmax / d1 - 1;
    if (eps <= opt.mvee_tolerance) break;
    if (it >= opt.max_iterations)
      throw SolverError(std::string(what) + ": no convergence in " + std::to_string(opt.max_iterations) +
                        " iterations (achieved tolerance " + format(eps) + ")");
    Eigen::Index k = -1;
    double Mmin = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (u[i] > 0 && (k < 0 || M[i] < Mmin)) {
        k = i;
        Mmin = M[i];
      }
    // u ← (1 − τ)u + τ e_idx: τ > 0 moves weight towards the farthest point, τ < 0 (away step) away from
    // the nearest weighted one, at most until its weight vanishes.
    Eigen::Index idx = j;
    double tau = (Mmax - d1) / (d1 * (Mmax - 1));
    if (d1 - Mmin > Mmax - d1 && k >= 0 && u[k] < 1) {
      idx = k;
      tau = -std::min((d1 - Mmin) / (d1 * (Mmin - 1)), u[k] / (1 - u[k]));
    }
    u *= (1 - tau);
    u[idx] += tau;
    if (u[idx] < 0) u[idx] = 0;
    if ((it + 1) % 64 == 0) {
      recompute();
      eliminate();
      continue;
    }
    const double t = tau / (1 - tau);
    const Eigen::Vector4d z = Xinv * Q.col(idx);
    const double denom = 1 + t * M[idx];
    const Eigen::VectorXd s = Q.transpose() * z;
    M = (M - (t / denom) * s.cwiseAbs2()) / (1 - tau);
    Xinv = (Xinv - (t / denom) * z * z.transpose()) / (1 - tau);
  }
  recompute();
  const Eigen::Matrix<double, 3, Eigen::Dynamic> P = Q.topRows<3>();
  const Eigen::Vector3d c = P * u;
  const Eigen::Matrix3d Sigma = P * u.asDiagonal() * P.transpose() - c * c.transpose();
  // Every hull vertex (eliminated ones included) satisfies (p − c)ᵀΣ⁻¹(p − c) = M_i − 1 ≤ Mmax − 1:
  // scaling by that bound makes the ellipsoid enclose all points, within a factor (1 + ε)^(3/2) of the
  // optimal volume.
  const double Mmax = (Q_all.array() * (Xinv * Q_all).array()).colwise().sum().maxCoeff();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Sigma);
  Eigen::Vector3d radii;
  for (int i = 0; i < 3; ++i) {
    const double r2 = es.eigenvalues()[i] * (Mmax - 1);
    if (!(r2 > 0)) throw SolverError(std::string(what) + ": degenerate ellipsoid (flat point set)");
    radii[i] = scale * std::sqrt(r2);
  }
  Ellipsoid e;
  e.method = EllipsoidMethod::Mvee;
  e.center = g + scale * c;
  set_frame(e, radii, es.eigenvectors());
  e.residual = std::max(0.0, Mmax / d1 - 1);
  e.iterations = it;
  return e;
}

} // namespace

std::string to_string(EllipsoidMethod m) {
  switch (m) {
  case EllipsoidMethod::Lsq: return "lsq";
  case EllipsoidMethod::Inertia: return "inertia";
  case EllipsoidMethod::Mvee: return "mvee";
  }
  return "unknown";
}

EllipsoidMethod ellipsoid_method_from_string(const std::string& name) {
  for (EllipsoidMethod m : {EllipsoidMethod::Lsq, EllipsoidMethod::Inertia, EllipsoidMethod::Mvee})
    if (name == to_string(m)) return m;
  throw InvalidInputError("unknown ellipsoid method '" + name + "' (known: lsq, inertia, mvee)");
}

Ellipsoid fit_ellipsoid(const Mesh& mesh, const EllipsoidOptions& options) {
  return internal::fit_ellipsoid(mesh, options, {});
}

Ellipsoid internal::fit_ellipsoid(const Mesh& mesh, const EllipsoidOptions& options, const SharedPieces& shared) {
  switch (options.method) {
  case EllipsoidMethod::Lsq: return fit_lsq(mesh);
  case EllipsoidMethod::Inertia: return fit_inertia(mesh, shared.mass);
  case EllipsoidMethod::Mvee: return fit_mvee(mesh, options, shared.hull);
  }
  throw InvalidInputError("fit_ellipsoid: unknown method");
}

} // namespace grainshape
