#include "grainshape/roundness/curvature.h"

#include "internal/mesh_adjacency.h"

#include <grainshape/core/exceptions.h>

#include <Eigen/Dense>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <mutex>
#include <numbers>
#include <numeric>
#include <vector>

namespace grainshape {

std::string to_string(CurvatureEstimator e) {
  switch (e) {
  case CurvatureEstimator::Meyer: return "meyer";
  case CurvatureEstimator::Jet: return "jet";
  }
  return "unknown";
}

CurvatureEstimator curvature_estimator_from_string(const std::string& name) {
  if (name == "meyer") return CurvatureEstimator::Meyer;
  if (name == "jet") return CurvatureEstimator::Jet;
  throw InvalidInputError("unknown curvature estimator '" + name + "' (valid: meyer, jet)");
}

namespace {

using Vec3 = Eigen::Vector3d;

Vec3 row(const Vertices& V, int i) { return V.row(i).transpose(); }

/// Any unit vector perpendicular to the unit vector n, and the third completing a right-handed frame.
void tangent_frame(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : (std::abs(n.y()) < 0.6 ? Vec3::UnitY() : Vec3::UnitZ());
  t1 = (a - a.dot(n) * n).normalized();
  t2 = n.cross(t1);
}

/// Principal curvatures and directions of the graph w = f(u, v) at the origin of the frame (t1, t2, n)
/// with the sign convention of the header (k > 0 where the surface bends away from n).
struct LocalShape {
  double k1 = 0, k2 = 0;
  Vec3 normal, d1, d2;
};

LocalShape graph_shape(double fu, double fv, double fuu, double fuv, double fvv, const Vec3& t1, const Vec3& t2,
                       const Vec3& n) {
  const double W = std::sqrt(1 + fu * fu + fv * fv);
  Eigen::Matrix2d I, II;
  I << 1 + fu * fu, fu * fv, fu * fv, 1 + fv * fv;
  II << fuu / W, fuv / W, fuv / W, fvv / W;
  // II x = λ I x; λ are the normal curvatures with respect to the upward normal (−fu, −fv, 1)/W.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(II, I);
  LocalShape s;
  // k = −λ: the largest k is the smallest λ (eigenvalues ascend).
  s.k1 = -es.eigenvalues()(0);
  s.k2 = -es.eigenvalues()(1);
  s.normal = ((-fu) * t1 + (-fv) * t2 + n).normalized();
  const Eigen::Vector2d x = es.eigenvectors().col(0);
  s.d1 = (x(0) * (t1 + fu * n) + x(1) * (t2 + fv * n)).normalized();
  s.d1 = (s.d1 - s.d1.dot(s.normal) * s.normal).normalized();
  s.d2 = s.normal.cross(s.d1);
  return s;
}

int jet_coefficients(int degree) { return (degree + 1) * (degree + 2) / 2; }

class JetFitter {
public:
  JetFitter(const Mesh& mesh, const internal::MeshAdjacency& adj, const CurvatureOptions& o)
      : mesh_(mesh), adj_(adj), options_(o), stamp_(mesh.num_vertices(), -1) {}

  /// Neighbourhood of vertex i (including i) by rings or radius, grown until it has `needed` points.
  void neighbourhood(int i, std::size_t needed, std::vector<int>& out) {
    if (options_.jet_radius > 0) {
      double radius = options_.jet_radius;
      for (int attempt = 0; attempt < 12; ++attempt, radius *= 2) {
        within_radius(i, radius, out);
        if (out.size() >= needed) return;
      }
      return;
    }
    int rings = options_.jet_rings;
    for (;; ++rings) {
      within_rings(i, rings, out);
      if (out.size() >= needed || rings >= 8) return;
    }
  }

  /// The requested degree, or the highest lower one (≥ 2) that the neighbourhood determines: a coarse
  /// mesh (a cube's 8 vertices) has too few points for a quartic anywhere.
  LocalShape fit(int i, const Vec3& initial_normal, const std::vector<int>& nbhd) {
    for (int degree = options_.jet_degree; degree > 2; --degree)
      if (nbhd.size() >= static_cast<std::size_t>(jet_coefficients(degree))) {
        try {
          return fit(i, initial_normal, nbhd, degree);
        } catch (const SolverError&) {
        }
      }
    return fit(i, initial_normal, nbhd, 2);
  }

private:
  LocalShape fit(int i, const Vec3& initial_normal, const std::vector<int>& nbhd, int degree) {
    const int nc = jet_coefficients(degree);
    const Vec3 p = row(mesh_.V, i);
    double scale = 0;
    for (const int j : nbhd) scale = std::max(scale, (row(mesh_.V, j) - p).norm());
    if (!(scale > 0)) throw InvalidInputError("vertex " + std::to_string(i) + " coincides with its neighbours");
    Vec3 n = initial_normal;
    LocalShape s;
    for (int pass = 0; pass < 2; ++pass) {
      Vec3 t1, t2;
      tangent_frame(n, t1, t2);
      Eigen::MatrixXd A(static_cast<Eigen::Index>(nbhd.size()), nc);
      Eigen::VectorXd b(static_cast<Eigen::Index>(nbhd.size()));
      for (std::size_t r = 0; r < nbhd.size(); ++r) {
        const Vec3 d = (row(mesh_.V, nbhd[r]) - p) / scale;
        const double u = d.dot(t1), v = d.dot(t2);
        b(static_cast<Eigen::Index>(r)) = d.dot(n);
        // Monomials u^a v^(deg−a) from running products: degree ≤ 4, so at most three roundings each,
        // like std::pow's one, at a small fraction of its cost.
        std::array<double, 5> pu{1, u, u * u, 0, 0}, pv{1, v, v * v, 0, 0};
        pu[3] = pu[2] * u;
        pu[4] = pu[2] * pu[2];
        pv[3] = pv[2] * v;
        pv[4] = pv[2] * pv[2];
        int c = 0;
        for (int deg = 0; deg <= degree; ++deg)
          for (int a = deg; a >= 0; --a)
            A(static_cast<Eigen::Index>(r), c++) =
                pu[static_cast<std::size_t>(a)] * pv[static_cast<std::size_t>(deg - a)];
      }
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
      if (qr.rank() < nc)
        throw SolverError("jet fit at vertex " + std::to_string(i) + ": the neighbourhood of " +
                          std::to_string(nbhd.size()) + " points does not determine a degree-" +
                          std::to_string(degree) + " jet (use a lower degree or more rings)");
      const Eigen::VectorXd c = qr.solve(b);
      // Monomial order 1, u, v, u², uv, v², ...: c1 = f_u, c2 = f_v, c3 = f_uu/2, c4 = f_uv, c5 = f_vv/2.
      // Heights and lengths were both divided by `scale`, so second derivatives scale by 1/scale.
      s = graph_shape(c(1), c(2), 2 * c(3) / scale, c(4) / scale, 2 * c(5) / scale, t1, t2, n);
      n = s.normal;
    }
    return s;
  }

  void within_rings(int i, int rings, std::vector<int>& out) {
    ++generation_;
    out.assign(1, i);
    stamp_[i] = generation_;
    std::size_t begin = 0;
    for (int r = 0; r < rings; ++r) {
      const std::size_t end = out.size();
      for (std::size_t k = begin; k < end; ++k)
        for (const int j : adj_.neighbours[out[k]])
          if (stamp_[j] != generation_) {
            stamp_[j] = generation_;
            out.push_back(j);
          }
      begin = end;
    }
  }

  void within_radius(int i, double radius, std::vector<int>& out) {
    ++generation_;
    out.assign(1, i);
    stamp_[i] = generation_;
    const Vec3 p = row(mesh_.V, i);
    for (std::size_t k = 0; k < out.size(); ++k)
      for (const int j : adj_.neighbours[out[k]])
        if (stamp_[j] != generation_) {
          stamp_[j] = generation_;
          if ((row(mesh_.V, j) - p).norm() <= radius) out.push_back(j);
        }
  }

  const Mesh& mesh_;
  const internal::MeshAdjacency& adj_;
  const CurvatureOptions& options_;
  std::vector<int> stamp_;
  int generation_ = 0;
};

/// Meyer et al. 2003: mean-curvature normal (eq. 8) and angle deficit (eq. 9) over the mixed area.
void meyer(const Mesh& mesh, const internal::MeshAdjacency& adj, const Vertices& normals, Curvature& c) {
  const Eigen::Index n = mesh.num_vertices();
  Vertices kvec = Vertices::Zero(n, 3);
  Eigen::VectorXd angle_sum = Eigen::VectorXd::Zero(n);
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3), d = mesh.F(f, (k + 2) % 3);
      const Vec3 ab = row(mesh.V, b) - row(mesh.V, a), ad = row(mesh.V, d) - row(mesh.V, a);
      const double cr = ab.cross(ad).norm(), dt = ab.dot(ad);
      angle_sum(a) += std::atan2(cr, dt);
      const double cot = dt / cr;
      // The corner at a weighs the opposite edge (b, d): contributes cot·(x_b − x_d) to b and back to d.
      const Vec3 bd = row(mesh.V, b) - row(mesh.V, d);
      kvec.row(b) += cot * bd.transpose();
      kvec.row(d) -= cot * bd.transpose();
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double A = c.vertex_area(i);
    const Vec3 nrm = normals.row(i).transpose();
    c.H(i) = 0.5 * (kvec.row(i).transpose() / (2 * A)).dot(nrm);
    c.K(i) = (2 * std::numbers::pi - angle_sum(i)) / A;
    const double disc = std::sqrt(std::max(0.0, c.H(i) * c.H(i) - c.K(i)));
    c.k1(i) = c.H(i) + disc;
    c.k2(i) = c.H(i) - disc;
    c.normal.row(i) = nrm.transpose();
    // §5.3: fit the tangent curvature tensor B to the normal curvatures κ = −2 d·n / |d|² of the edges.
    Vec3 e1, e2;
    tangent_frame(nrm, e1, e2);
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    const Vec3 p = row(mesh.V, static_cast<int>(i));
    for (const int j : adj.neighbours[i]) {
      const Vec3 d = row(mesh.V, j) - p;
      const double kappa = -2 * d.dot(nrm) / d.squaredNorm();
      const Vec3 t = d - d.dot(nrm) * nrm;
      const double tn = t.norm();
      if (!(tn > 0)) continue;
      const double t1 = t.dot(e1) / tn, t2 = t.dot(e2) / tn;
      const Eigen::Vector3d a(t1 * t1, 2 * t1 * t2, t2 * t2);
      M += a * a.transpose();
      r += kappa * a;
    }
    Eigen::Vector3d B = M.ldlt().solve(r);
    Eigen::Matrix2d T;
    T << B(0), B(1), B(1), B(2);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(T);
    Vec3 d1 = es.eigenvectors()(0, 1) * e1 + es.eigenvectors()(1, 1) * e2;
    if (!d1.allFinite() || d1.norm() == 0) d1 = e1;
    d1.normalize();
    c.d1.row(i) = d1.transpose();
    c.d2.row(i) = nrm.cross(d1).transpose();
  }
  (void)adj;
}

} // namespace

Eigen::VectorXd mixed_voronoi_areas(const Mesh& mesh) {
  internal::validate_mesh(mesh, "mixed_voronoi_areas");
  Eigen::VectorXd A = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const int v[3] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
    const Vec3 p[3] = {row(mesh.V, v[0]), row(mesh.V, v[1]), row(mesh.V, v[2])};
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    double cot[3];
    int obtuse = -1;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      cot[k] = a.dot(b) / a.cross(b).norm();
      if (a.dot(b) < 0) obtuse = k;
    }
    if (obtuse < 0) {
      for (int k = 0; k < 3; ++k) {
        // Voronoi area at corner k: (|e_next|² cot(opposite of e_next) + |e_prev|² cot(...)) / 8.
        const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        A(v[k]) += ((p[k1] - p[k]).squaredNorm() * cot[k2] + (p[k2] - p[k]).squaredNorm() * cot[k1]) / 8;
      }
    } else {
      for (int k = 0; k < 3; ++k) A(v[k]) += k == obtuse ? area / 2 : area / 4;
    }
  }
  return A;
}

Curvature compute_curvature(const Mesh& mesh, const CurvatureOptions& o) {
  internal::validate_mesh(mesh, "compute_curvature");
  if (o.jet_degree < 2 || o.jet_degree > 4)
    throw InvalidInputError("compute_curvature: jet_degree must be 2, 3 or 4, got " + std::to_string(o.jet_degree));
  if (o.jet_rings < 1 || o.jet_rings > 8)
    throw InvalidInputError("compute_curvature: jet_rings must be in [1, 8], got " + std::to_string(o.jet_rings));
  if (!std::isfinite(o.jet_radius))
    throw InvalidInputError("compute_curvature: jet_radius must be finite");
  const internal::MeshAdjacency adj = internal::build_adjacency(mesh);
  if (o.estimator == CurvatureEstimator::Meyer && (adj.boundary_edges > 0 || adj.non_manifold_edges > 0))
    throw TopologyError("compute_curvature (meyer): the mesh has " + std::to_string(adj.boundary_edges) +
                        " boundary and " + std::to_string(adj.non_manifold_edges) +
                        " non-manifold edges; the angle deficit needs a closed manifold (use the jet estimator)");

  const Eigen::Index n = mesh.num_vertices();
  Curvature c;
  c.estimator = o.estimator;
  c.H.resize(n);
  c.K.resize(n);
  c.k1.resize(n);
  c.k2.resize(n);
  c.normal.resize(n, 3);
  c.d1.resize(n, 3);
  c.d2.resize(n, 3);
  c.vertex_area = mixed_voronoi_areas(mesh);
  const Vertices normals = internal::area_weighted_normals(mesh);

  if (o.estimator == CurvatureEstimator::Meyer) {
    meyer(mesh, adj, normals, c);
  } else {
    for (Eigen::Index i = 0; i < n; ++i)
      if (adj.neighbours[static_cast<std::size_t>(i)].empty())
        throw InvalidInputError("compute_curvature: vertex " + std::to_string(i) + " is in no face");
    const std::size_t needed = static_cast<std::size_t>(std::ceil(1.5 * jet_coefficients(o.jet_degree)));
    // Each vertex's fit depends on the mesh alone, so the vertices run in parallel with the same bits for
    // any thread count. A failure is reported for the lowest failing vertex, as a serial loop would.
    struct Worker {
      JetFitter fitter;
      std::vector<int> nbhd;
    };
    tbb::enumerable_thread_specific<Worker> workers([&] { return Worker{JetFitter(mesh, adj, o), {}}; });
    std::mutex failure_mutex;
    Eigen::Index failed_vertex = n;
    std::exception_ptr failure;
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 64), [&](const tbb::blocked_range<Eigen::Index>& r) {
      Worker& w = workers.local();
      for (Eigen::Index i = r.begin(); i != r.end(); ++i) {
        try {
          w.fitter.neighbourhood(static_cast<int>(i), needed, w.nbhd);
          const LocalShape s = w.fitter.fit(static_cast<int>(i), normals.row(i).transpose(), w.nbhd);
          c.k1(i) = s.k1;
          c.k2(i) = s.k2;
          c.H(i) = 0.5 * (s.k1 + s.k2);
          c.K(i) = s.k1 * s.k2;
          c.normal.row(i) = s.normal.transpose();
          c.d1.row(i) = s.d1.transpose();
          c.d2.row(i) = s.d2.transpose();
        } catch (...) {
          const std::lock_guard<std::mutex> lock(failure_mutex);
          if (i < failed_vertex) {
            failed_vertex = i;
            failure = std::current_exception();
          }
          return; // the rest of this range cannot fail at a lower vertex
        }
      }
    });
    if (failure) std::rethrow_exception(failure);
  }

  const Eigen::Index m = mesh.num_faces();
  c.face_H.resize(m);
  c.face_K.resize(m);
  c.face_k1.resize(m);
  c.face_k2.resize(m);
  for (Eigen::Index f = 0; f < m; ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), d = mesh.F(f, 2);
    c.face_H(f) = (c.H(a) + c.H(b) + c.H(d)) / 3;
    c.face_K(f) = (c.K(a) + c.K(b) + c.K(d)) / 3;
    c.face_k1(f) = (c.k1(a) + c.k1(b) + c.k1(d)) / 3;
    c.face_k2(f) = (c.k2(a) + c.k2(b) + c.k2(d)) / 3;
  }
  return c;
}

double weighted_percentile(const Eigen::VectorXd& x, const Eigen::VectorXd& w, double q) {
  if (x.size() == 0 || x.size() != w.size())
    throw InvalidInputError("weighted_percentile: " + std::to_string(x.size()) + " values and " +
                            std::to_string(w.size()) + " weights");
  if (!(q >= 0 && q <= 1)) throw InvalidInputError("weighted_percentile: q must be in [0, 1]");
  std::vector<Eigen::Index> order(static_cast<std::size_t>(x.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return x(a) < x(b); });
  const double target = q * w.sum();
  double cum = 0;
  for (const Eigen::Index i : order) {
    cum += w(i);
    if (cum >= target) return x(i);
  }
  return x(order.back());
}

CurvatureSummary summarise(const Curvature& c) {
  const Eigen::Index n = c.vertex_area.size();
  if (n == 0 || c.H.size() != n || c.K.size() != n || c.k1.size() != n || c.k2.size() != n)
    throw InvalidInputError("summarise: empty or inconsistent curvature vectors");
  const Eigen::VectorXd& w = c.vertex_area;
  const double W = w.sum();
  const double total = w.sum();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  auto stats = [&](const Eigen::VectorXd& x) {
    CurvatureStats s;
    s.mean = w.dot(x) / W;
    s.min = x.minCoeff();
    s.max = x.maxCoeff();
    // weighted_percentile at q = 0.05, 0.5, 0.95 from one sort: the same order and the same cumulative
    // sums as three calls, so the same values.
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return x(a) < x(b); });
    const std::array<double, 3> q = {0.05, 0.5, 0.95};
    std::array<double, 3> value = {x(order.back()), x(order.back()), x(order.back())};
    std::size_t next = 0;
    double cum = 0;
    for (const Eigen::Index i : order) {
      cum += w(i);
      while (next < q.size() && cum >= q[next] * total) value[next++] = x(i);
      if (next == q.size()) break;
    }
    s.p05 = value[0];
    s.p50 = value[1];
    s.p95 = value[2];
    return s;
  };
  CurvatureSummary s;
  s.estimator = c.estimator;
  s.H = stats(c.H);
  s.K = stats(c.K);
  s.k1 = stats(c.k1);
  s.k2 = stats(c.k2);
  s.total_K = w.dot(c.K);
  s.total_H = w.dot(c.H);
  s.area = W;
  return s;
}

} // namespace grainshape
