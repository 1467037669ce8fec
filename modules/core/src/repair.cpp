#include "grainshape/core/repair.h"
#include "grainshape/support/disjoint_set.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "internal/topology.h"
#include "internal/validate.h"
#include "internal/weld.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

namespace grainshape {
namespace {

using Face = std::array<int, 3>;

struct Work {
  std::vector<Eigen::Vector3d> V;
  std::vector<Face> F;
};

Work to_work(const Mesh& m) {
  Work w;
  w.V.resize(static_cast<size_t>(m.V.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) w.V[i] = m.V.row(i).transpose();
  w.F.resize(static_cast<size_t>(m.F.rows()));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) w.F[f] = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
  return w;
}

Triangles to_triangles(const std::vector<Face>& F) {
  Triangles T(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k) T(static_cast<Eigen::Index>(f), k) = F[f][k];
  return T;
}

// Drop unused vertices and renumber; returns the number removed.
int compact(Work& w) {
  std::vector<int> map(w.V.size(), -1);
  std::vector<Eigen::Vector3d> V;
  for (auto& f : w.F)
    for (int& v : f) {
      if (map[v] < 0) {
        map[v] = static_cast<int>(V.size());
        V.push_back(w.V[v]);
      }
      v = map[v];
    }
  const int removed = static_cast<int>(w.V.size() - V.size());
  w.V = std::move(V);
  return removed;
}

Mesh to_mesh(const Work& w) {
  Mesh m;
  m.V.resize(static_cast<Eigen::Index>(w.V.size()), 3);
  for (size_t i = 0; i < w.V.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = w.V[i].transpose();
  m.F = to_triangles(w.F);
  return m;
}

double diagonal(const std::vector<Eigen::Vector3d>& V) {
  if (V.empty()) return 0;
  Eigen::Vector3d lo = V[0], hi = V[0];
  for (const auto& p : V) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

using internal::find_root;

// Duplicate every vertex once per extra fan of faces around it, where fans are joined only across
// manifold edges (exactly two faces). Non-manifold edges and vertices become boundary.
int split_non_manifold(Work& w) {
  const Triangles T = to_triangles(w.F);
  const auto h = internal::sorted_half_edges(T);
  std::vector<int> parent(3 * w.F.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (auto first = h.begin(); first != h.end();) {
    auto last = std::find_if(first, h.end(), [&](const internal::HalfEdge& x) {
      return x.lo != first->lo || x.hi != first->hi;
    });
    if (last - first == 2)
      for (int v : {first->lo, first->hi}) {
        const int a = find_root(parent, first->corner_of(v)), b = find_root(parent, std::next(first)->corner_of(v));
        if (a != b) parent[b] = a;
      }
    first = last;
  }
  std::vector<int> fan_root(w.V.size(), -1);
  std::map<int, int> copy_of_root; // corner-root → new vertex index (for the extra fans)
  int added = 0;
  for (size_t f = 0; f < w.F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = w.F[f][k];
      const int r = find_root(parent, static_cast<int>(3 * f + k));
      if (fan_root[v] < 0) fan_root[v] = r;
      if (fan_root[v] == r) continue;
      auto it = copy_of_root.find(r);
      if (it == copy_of_root.end()) {
        it = copy_of_root.emplace(r, static_cast<int>(w.V.size())).first;
        w.V.push_back(w.V[v]);
        ++added;
      }
      w.F[f][k] = it->second;
    }
  return added;
}

// Breadth-first over faces across manifold edges, flipping neighbours that disagree.
// Returns the number of faces flipped; *non_orientable counts edges still inconsistent afterwards.
int orient_consistently(Work& w, int* non_orientable) {
  const Triangles T = to_triangles(w.F);
  const auto h = internal::sorted_half_edges(T);
  std::vector<std::vector<std::pair<int, int>>> adj(w.F.size()); // (neighbour, index into h of own half-edge)
  for (auto first = h.begin(); first != h.end();) {
    auto last = std::find_if(first, h.end(), [&](const internal::HalfEdge& x) {
      return x.lo != first->lo || x.hi != first->hi;
    });
    if (last - first == 2) {
      const auto& a = *first;
      const auto& b = *std::next(first);
      // Same direction → the faces disagree (1); opposite → agree (0).
      const int differ = a.forward == b.forward ? 1 : 0;
      adj[a.face].push_back({b.face, differ});
      adj[b.face].push_back({a.face, differ});
    }
    first = last;
  }
  std::vector<int> flip(w.F.size(), -1);
  int flipped = 0, bad = 0;
  for (size_t s = 0; s < w.F.size(); ++s) {
    if (flip[s] >= 0) continue;
    flip[s] = 0;
    std::deque<int> q{static_cast<int>(s)};
    while (!q.empty()) {
      const int f = q.front();
      q.pop_front();
      for (auto [g, differ] : adj[f]) {
        const int want = flip[f] ^ differ;
        if (flip[g] < 0) {
          flip[g] = want;
          q.push_back(g);
        } else if (flip[g] != want) {
          ++bad;
        }
      }
    }
  }
  for (size_t f = 0; f < w.F.size(); ++f)
    if (flip[f] == 1) {
      std::swap(w.F[f][1], w.F[f][2]);
      ++flipped;
    }
  if (non_orientable) *non_orientable = bad / 2;
  return flipped;
}

// Close boundary loops of at most max_edges edges: a triangle for 3 edges, else a fan around the centroid.
void fill_holes(Work& w, int max_edges, RepairReport& rep) {
  const Triangles T = to_triangles(w.F);
  const auto h = internal::sorted_half_edges(T);
  // Boundary half-edges a→b (as the face runs); the hole runs b→a. next[b] = start of the following one.
  std::map<int, std::vector<int>> out; // a → list of b
  for (auto first = h.begin(); first != h.end();) {
    auto last = std::find_if(first, h.end(), [&](const internal::HalfEdge& x) {
      return x.lo != first->lo || x.hi != first->hi;
    });
    if (last - first == 1) {
      const int a = first->forward ? first->lo : first->hi;
      const int b = first->forward ? first->hi : first->lo;
      out[b].push_back(a); // hole edge b → a
    }
    first = last;
  }
  std::map<int, size_t> used;
  for (auto& [start, targets] : out) {
    for (size_t t = 0; t < targets.size(); ++t) {
      if (used[start] > t) continue;
      // Walk the hole's loop.
      std::vector<int> loop{start};
      int cur = start;
      bool ok = true;
      for (;;) {
        auto it = out.find(cur);
        if (it == out.end() || used[cur] >= it->second.size()) {
          ok = false;
          break;
        }
        const int nxt = it->second[used[cur]++];
        if (nxt == start) break;
        loop.push_back(nxt);
        cur = nxt;
        if (loop.size() > out.size() + 1) {
          ok = false;
          break;
        }
      }
      if (!ok) {
        ++rep.unfilled_holes;
        continue;
      }
      if (static_cast<int>(loop.size()) > max_edges) {
        ++rep.unfilled_holes;
        continue;
      }
      ++rep.filled_holes;
      if (loop.size() == 3) {
        w.F.push_back({loop[0], loop[1], loop[2]});
        ++rep.added_hole_faces;
      } else if (loop.size() > 3) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int v : loop) c += w.V[v];
        c /= static_cast<double>(loop.size());
        const int ci = static_cast<int>(w.V.size());
        w.V.push_back(c);
        for (size_t i = 0; i < loop.size(); ++i) {
          w.F.push_back({loop[i], loop[(i + 1) % loop.size()], ci});
          ++rep.added_hole_faces;
        }
      } else {
        --rep.filled_holes; // a 2-edge "loop" is a pair of faces meeting along one edge twice: leave it
        ++rep.unfilled_holes;
      }
    }
  }
}

// Solid angle of triangle (a,b,c) seen from p (Van Oosterom & Strackee 1983).
double solid_angle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& c) {
  const Eigen::Vector3d x = a - p, y = b - p, z = c - p;
  const double lx = x.norm(), ly = y.norm(), lz = z.norm();
  const double num = x.dot(y.cross(z));
  const double den = lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly;
  return 2.0 * std::atan2(num, den);
}

double winding_number(const Work& w, const std::vector<int>& faces, const Eigen::Vector3d& p) {
  double s = 0;
  for (int f : faces) s += solid_angle(p, w.V[w.F[f][0]], w.V[w.F[f][1]], w.V[w.F[f][2]]);
  return s / (4.0 * std::numbers::pi);
}

double component_volume(const Work& w, const std::vector<int>& faces) {
  Mesh m;
  m.V.resize(static_cast<Eigen::Index>(w.V.size()), 3);
  for (size_t i = 0; i < w.V.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = w.V[i].transpose();
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) m.F(static_cast<Eigen::Index>(i), k) = w.F[faces[i]][k];
  return signed_volume(m);
}

// Orient every closed component outward, or inward when it lies inside an odd number of others (a
// cavity: winding-number test of vertices spread over it). Returns the faces flipped; *particle_of_face
// receives, per face, the outermost-shell component that the face's particle belongs to: each shell
// of even depth starts a particle and the cavities directly inside it join that particle.
int orient_outward(Work& w, std::vector<int>* particle_of_face) {
  const Triangles T = to_triangles(w.F);
  int n = 0;
  const auto comp = internal::face_components(T, static_cast<Eigen::Index>(w.V.size()), &n);
  std::vector<std::vector<int>> faces(static_cast<size_t>(n));
  for (size_t f = 0; f < comp.size(); ++f) faces[comp[f]].push_back(static_cast<int>(f));
  std::vector<double> vol(static_cast<size_t>(n));
  std::vector<Eigen::AlignedBox3d> box(static_cast<size_t>(n));
  std::vector<char> closed(static_cast<size_t>(n));
  for (int c = 0; c < n; ++c) {
    vol[c] = component_volume(w, faces[c]);
    for (int f : faces[c])
      for (int v : w.F[f]) box[c].extend(w.V[v]);
    Triangles Tc(static_cast<Eigen::Index>(faces[c].size()), 3);
    for (size_t i = 0; i < faces[c].size(); ++i)
      for (int k = 0; k < 3; ++k) Tc(static_cast<Eigen::Index>(i), k) = w.F[faces[c][i]][k];
    closed[c] = internal::is_closed(Tc);
  }
  // Enclosing components of each component (only closed ones can enclose).
  std::vector<std::vector<int>> enclosing(static_cast<size_t>(n));
  // c lies inside d when every one of up to 16 vertices spread over c does: components that merely
  // interpenetrate (a self-intersecting scan) are not nested.
  for (int c = 0; c < n && n > 1; ++c) {
    std::vector<Eigen::Vector3d> probes;
    const size_t step = std::max<size_t>(1, faces[c].size() / 16);
    for (size_t i = 0; i < faces[c].size(); i += step) probes.push_back(w.V[w.F[faces[c][i]][0]]);
    for (int d = 0; d < n; ++d) {
      if (d == c || !closed[d] || !box[d].contains(box[c])) continue;
      const bool inside = std::all_of(probes.begin(), probes.end(), [&](const Eigen::Vector3d& p) {
        return std::abs(winding_number(w, faces[d], p)) > 0.5;
      });
      if (inside) enclosing[c].push_back(d);
    }
  }
  int flipped = 0;
  std::vector<int> particle(static_cast<size_t>(n));
  for (int c = 0; c < n; ++c) {
    const size_t depth = enclosing[c].size();
    const bool want_positive = depth % 2 == 0;
    if (closed[c] && vol[c] != 0 && (vol[c] > 0) != want_positive) {
      for (int f : faces[c]) std::swap(w.F[f][1], w.F[f][2]);
      flipped += static_cast<int>(faces[c].size());
    }
    particle[c] = c;
    if (!want_positive) // the innermost enclosing shell is the one with depth − 1
      for (int d : enclosing[c])
        if (enclosing[d].size() + 1 == depth) particle[c] = d;
  }
  if (particle_of_face) {
    particle_of_face->resize(w.F.size());
    for (size_t f = 0; f < w.F.size(); ++f) (*particle_of_face)[f] = particle[comp[f]];
  }
  return flipped;
}

// Faces grouped by label, each group a compact mesh, largest first.
std::vector<Mesh> split_by_label(const Work& w, const std::vector<int>& label) {
  std::map<int, Work> parts;
  for (size_t f = 0; f < w.F.size(); ++f) parts[label[f]].F.push_back(w.F[f]);
  std::vector<Mesh> out;
  for (auto& [id, p] : parts) {
    p.V = w.V;
    compact(p);
    out.push_back(to_mesh(p));
  }
  std::stable_sort(out.begin(), out.end(), [](const Mesh& a, const Mesh& b) { return a.F.rows() > b.F.rows(); });
  return out;
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// Remove the faces of components with fewer than min_faces faces; returns components removed.
int drop_small_components(Work& w, int min_faces) {
  int n = 0;
  const auto comp = internal::face_components(to_triangles(w.F), static_cast<Eigen::Index>(w.V.size()), &n);
  std::vector<int> size(static_cast<size_t>(n), 0);
  for (int c : comp) ++size[c];
  std::vector<Face> kept;
  for (size_t f = 0; f < w.F.size(); ++f)
    if (size[comp[f]] >= min_faces) kept.push_back(w.F[f]);
  w.F = std::move(kept);
  return static_cast<int>(std::count_if(size.begin(), size.end(), [&](int s) { return s < min_faces; }));
}

void log_step(RepairReport& r, int count, const std::string& what) {
  if (count > 0) r.log.push_back(std::to_string(count) + " " + what);
}

} // namespace

Mesh weld_vertices(const Mesh& mesh, double tolerance, int* merged) {
  internal::validate_points(mesh.V, "weld_vertices");
  const auto rep = internal::representatives(mesh.V, tolerance);
  Work w = to_work(mesh);
  for (auto& f : w.F)
    for (int& v : f) v = rep[v];
  int n = 0;
  for (size_t i = 0; i < rep.size(); ++i) n += rep[i] != static_cast<int>(i);
  compact(w);
  if (merged) *merged = n;
  return to_mesh(w);
}

std::vector<Mesh> split_components(const Mesh& mesh) {
  int n = 0;
  const auto comp = internal::face_components(mesh.F, mesh.V.rows(), &n);
  std::vector<Work> parts(static_cast<size_t>(n));
  for (auto& p : parts) p.V.assign(static_cast<size_t>(mesh.V.rows()), Eigen::Vector3d::Zero());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) parts[comp[f]].F.push_back({mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)});
  std::vector<Mesh> out;
  for (auto& p : parts) {
    for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) p.V[i] = mesh.V.row(i).transpose();
    compact(p);
    out.push_back(to_mesh(p));
  }
  std::stable_sort(out.begin(), out.end(), [](const Mesh& a, const Mesh& b) { return a.F.rows() > b.F.rows(); });
  return out;
}

RepairResult repair(const Mesh& mesh, const RepairOptions& o) {
  internal::validate_mesh(mesh, "repair");
  RepairResult result;
  RepairReport& r = result.report;
  Work w = to_work(mesh);
  const double diag = diagonal(w.V);
  {
    std::vector<char> used(w.V.size(), 0);
    for (const auto& f : w.F)
      for (int v : f) used[v] = 1;
    r.removed_isolated_vertices = static_cast<int>(std::count(used.begin(), used.end(), 0));
  }

  if (o.weld) {
    const auto rep = internal::representatives(mesh.V, o.weld_tolerance * diag);
    for (size_t i = 0; i < rep.size(); ++i) r.welded_vertices += rep[i] != static_cast<int>(i);
    for (auto& f : w.F)
      for (int& v : f) v = rep[v];
    log_step(r, r.welded_vertices, "vertices welded (tolerance " + format_number(o.weld_tolerance) + " x diagonal)");
  }
  if (o.remove_degenerate_faces) {
    const double min_area = 1e-14 * diag * diag;
    std::vector<Face> kept;
    for (const auto& f : w.F) {
      const bool repeated = f[0] == f[1] || f[1] == f[2] || f[0] == f[2];
      const double area = repeated ? 0.0 : 0.5 * (w.V[f[1]] - w.V[f[0]]).cross(w.V[f[2]] - w.V[f[0]]).norm();
      if (repeated || area <= min_area) ++r.removed_degenerate_faces;
      else kept.push_back(f);
    }
    w.F = std::move(kept);
    log_step(r, r.removed_degenerate_faces, "degenerate faces removed");
  }
  if (o.remove_duplicate_faces) {
    std::vector<std::pair<Face, int>> keys;
    for (size_t f = 0; f < w.F.size(); ++f) {
      Face k = w.F[f];
      std::sort(k.begin(), k.end());
      keys.push_back({k, static_cast<int>(f)});
    }
    std::sort(keys.begin(), keys.end());
    std::vector<char> drop(w.F.size(), 0);
    for (size_t i = 1; i < keys.size(); ++i)
      if (keys[i].first == keys[i - 1].first) drop[keys[i].second] = 1;
    std::vector<Face> kept;
    for (size_t f = 0; f < w.F.size(); ++f)
      if (!drop[f]) kept.push_back(w.F[f]);
    r.removed_duplicate_faces = static_cast<int>(w.F.size() - kept.size());
    w.F = std::move(kept);
    log_step(r, r.removed_duplicate_faces, "duplicate faces removed");
  }
  if (w.F.empty()) throw InvalidInputError("repair: no faces left after removing degenerate and duplicate faces");
  if (o.split_non_manifold) {
    r.split_non_manifold_vertices = split_non_manifold(w);
    log_step(r, r.split_non_manifold_vertices, "vertex copies made to split non-manifold edges/vertices");
  }
  if (o.orient) {
    int bad = 0;
    r.flipped_faces = orient_consistently(w, &bad);
    log_step(r, r.flipped_faces, "faces flipped for consistent orientation");
    if (bad > 0) r.log.push_back(std::to_string(bad) + " edges cannot be oriented consistently (non-orientable surface)");
  }
  if (o.min_component_faces > 0) {
    // Debris goes before hole filling, which would otherwise close it into a tiny pillow.
    r.dropped_components += drop_small_components(w, o.min_component_faces);
  }
  if (o.fill_holes) {
    fill_holes(w, o.max_hole_edges, r);
    log_step(r, r.filled_holes, "holes filled with " + std::to_string(r.added_hole_faces) + " faces");
    log_step(r, r.unfilled_holes, "holes left open (more than " + std::to_string(o.max_hole_edges) + " edges)");
  }
  std::vector<int> particle_of_face;
  if (o.orient) {
    const int flipped = orient_outward(w, &particle_of_face);
    r.flipped_faces += flipped;
    log_step(r, flipped, "faces flipped to orient outward (cavities inward)");
  } else {
    int n = 0;
    particle_of_face = internal::face_components(to_triangles(w.F), static_cast<Eigen::Index>(w.V.size()), &n);
  }
  // Unreferenced vertices (isolated in the input, merged by welding, or left by removed faces) go.
  compact(w);
  if (o.remove_isolated_vertices) log_step(r, r.removed_isolated_vertices, "isolated vertices removed");
  else r.removed_isolated_vertices = 0;
  Mesh whole = to_mesh(w);
  {
    int n = 0;
    internal::face_components(whole.F, whole.V.rows(), &n);
    r.components = n;
  }
  if (o.split_components) {
    auto parts = split_by_label(w, particle_of_face);
    const double min_volume = o.min_component_volume * diag * diag * diag;
    for (auto& p : parts) {
      const bool tiny = o.min_component_faces > 0 && p.F.rows() < o.min_component_faces;
      const bool flat = min_volume > 0 && internal::is_closed(p.F) && std::abs(signed_volume(p)) <= min_volume;
      if (tiny || flat) {
        ++r.dropped_components;
        continue;
      }
      result.meshes.push_back(std::move(p));
    }
    if (r.components > 1)
      r.log.push_back(std::to_string(r.components) + " components made " + std::to_string(parts.size()) +
                      " particles (cavities stay with their shell)");
    log_step(r, r.dropped_components,
             "components dropped (fewer than " + std::to_string(o.min_component_faces) + " faces, or closed with volume below " +
                 format_number(o.min_component_volume) + " x diagonal^3)");
  } else {
    result.meshes.push_back(std::move(whole));
  }
  if (result.meshes.empty()) throw InvalidInputError("repair: no component left (all smaller than min_component_faces)");
  if (o.require_single_particle) {
    // Count particles (outer shells) even when they were kept together in one mesh.
    std::vector<int> ids(particle_of_face);
    std::sort(ids.begin(), ids.end());
    const auto particles = std::unique(ids.begin(), ids.end()) - ids.begin();
    if (result.meshes.size() > 1 || particles > 1)
      throw TopologyError("repair: the mesh holds " + std::to_string(std::max<long>(particles, static_cast<long>(result.meshes.size()))) +
                          " separate particles, but one was required");
  }
  return result;
}

} // namespace grainshape
