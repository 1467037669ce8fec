#include "grainshape/imaging/tet_mesh.h"
#include "grainshape/support/disjoint_set.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <unordered_map>

namespace grainshape::imaging {

namespace {

using Face = std::array<int, 3>;

struct FaceHash {
  std::size_t operator()(const Face& f) const {
    std::size_t h = static_cast<std::size_t>(f[0]);
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::size_t>(f[1]);
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::size_t>(f[2]);
    return h;
  }
};

// Outward faces of a positively oriented tetrahedron (a, b, c, d).
std::array<Face, 4> outward_faces(const std::array<int, 4>& t) {
  return {Face{t[0], t[2], t[1]}, Face{t[0], t[1], t[3]}, Face{t[0], t[3], t[2]}, Face{t[1], t[2], t[3]}};
}

Face sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

// Parity of the permutation taking f to sorted(f): true when f is an even permutation of sorted(f).
bool even(const Face& f) {
  int inversions = (f[0] > f[1]) + (f[0] > f[2]) + (f[1] > f[2]);
  return inversions % 2 == 0;
}

std::string where(const TetMesh& m, Eigen::Index t) {
  std::string s = m.source.empty() ? std::string() : m.source + ": ";
  const auto i = static_cast<std::size_t>(t);
  if (i < m.element_line.size() && m.element_line[i] > 0) s += "line " + std::to_string(m.element_line[i]) + ": ";
  s += "element ";
  s += i < m.element_id.size() ? std::to_string(m.element_id[i]) : std::to_string(t + 1);
  return s;
}

using ::grainshape::internal::DisjointSets; // root = lowest index: deterministic order

} // namespace

double tet_signed_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                         const Eigen::Vector3d& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

TetBoundaryResult tet_mesh_boundaries(const TetMesh& mesh, const TetBoundaryOptions& options) {
  const std::string src = mesh.source.empty() ? std::string() : mesh.source + ": ";
  const Eigen::Index nt = mesh.T.rows();
  const Eigen::Index nv = mesh.V.rows();
  if (nt == 0) throw InvalidInputError(src + "no tetrahedra");
  if (!mesh.region.empty() && mesh.region.size() != static_cast<std::size_t>(nt))
    throw InvalidInputError(src + "region list does not match the tetrahedra");
  for (Eigen::Index v = 0; v < nv; ++v)
    if (!mesh.V.row(v).allFinite())
      throw InvalidInputError(src + "node " + std::to_string(v + 1) + " has a non-finite coordinate");

  TetBoundaryResult result;
  std::vector<std::array<int, 4>> tets(static_cast<std::size_t>(nt));
  std::vector<double> volume(static_cast<std::size_t>(nt));
  for (Eigen::Index t = 0; t < nt; ++t) {
    std::array<int, 4> c{mesh.T(t, 0), mesh.T(t, 1), mesh.T(t, 2), mesh.T(t, 3)};
    for (int k = 0; k < 4; ++k)
      if (c[k] < 0 || c[k] >= nv) throw InvalidInputError(where(mesh, t) + ": node index out of range");
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (c[i] == c[j]) throw InvalidInputError(where(mesh, t) + ": repeats a node");
    const Eigen::Vector3d a = mesh.V.row(c[0]), b = mesh.V.row(c[1]), cc = mesh.V.row(c[2]), d = mesh.V.row(c[3]);
    double vol = tet_signed_volume(a, b, cc, d);
    const double longest = std::max({(b - a).norm(), (cc - a).norm(), (d - a).norm(), (cc - b).norm(),
                                     (d - b).norm(), (d - cc).norm()});
    if (!(std::abs(6.0 * vol) >= options.degenerate_tolerance * longest * longest * longest) || vol == 0.0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3g", vol);
      throw TopologyError(where(mesh, t) + ": degenerate tetrahedron (volume " + buf + ", its corners are coplanar)");
    }
    if (vol < 0) {
      std::swap(c[2], c[3]);
      vol = -vol;
      ++result.inverted_repaired;
    }
    tets[static_cast<std::size_t>(t)] = c;
    volume[static_cast<std::size_t>(t)] = vol;
  }

  // Regions in file order.
  const bool regions = options.use_regions && !mesh.region.empty();
  auto region_of = [&](std::size_t t) { return regions ? mesh.region[t] : 0; };

  // Face incidences: which tetrahedra use each (unordered) face, and with which orientation.
  struct Use {
    int tet[2] = {-1, -1};
    bool even[2] = {false, false};
    int count = 0;
  };
  std::unordered_map<Face, Use, FaceHash> faces;
  faces.reserve(static_cast<std::size_t>(nt) * 3);
  DisjointSets sets(static_cast<std::size_t>(nt));
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (const Face& f : outward_faces(tets[t])) {
      Use& u = faces[sorted(f)];
      if (u.count == 2)
        throw TopologyError(where(mesh, static_cast<Eigen::Index>(t)) +
                            ": a face is shared by more than two tetrahedra (non-manifold mesh)");
      u.tet[u.count] = static_cast<int>(t);
      u.even[u.count] = even(f);
      ++u.count;
      if (u.count == 2) {
        const bool same_region = region_of(static_cast<std::size_t>(u.tet[0])) == region_of(t);
        if (same_region && u.even[0] == u.even[1])
          throw TopologyError(where(mesh, static_cast<Eigen::Index>(t)) + " and element " +
                              (static_cast<std::size_t>(u.tet[0]) < mesh.element_id.size()
                                   ? std::to_string(mesh.element_id[static_cast<std::size_t>(u.tet[0])])
                                   : std::to_string(u.tet[0] + 1)) +
                              " lie on the same side of a shared face (overlapping tetrahedra)");
        if (same_region && options.split_components) sets.unite(u.tet[0], u.tet[1]);
      }
    }

  // Body of every tetrahedron: its region, then (optionally) its component.
  std::vector<int> body_of(tets.size(), -1);
  std::vector<std::pair<int, int>> body_key; // (region, root)
  {
    std::vector<int> order(tets.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return region_of(static_cast<std::size_t>(a)) < region_of(static_cast<std::size_t>(b)); });
    std::unordered_map<long long, int> index;
    for (int t : order) {
      const int r = region_of(static_cast<std::size_t>(t));
      const int root = options.split_components ? sets.find(t) : 0;
      const long long key = (static_cast<long long>(r) << 32) ^ static_cast<unsigned>(root);
      auto [it, inserted] = index.emplace(key, static_cast<int>(body_key.size()));
      if (inserted) body_key.emplace_back(r, root);
      body_of[static_cast<std::size_t>(t)] = it->second;
    }
  }
  const std::size_t nb = body_key.size();
  result.bodies.resize(nb);
  std::vector<std::vector<Face>> body_faces(nb);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    TetBody& b = result.bodies[static_cast<std::size_t>(body_of[t])];
    ++b.tetrahedra;
    b.tet_volume += volume[t];
  }
  // Boundary faces in tetrahedron order (deterministic): a face is on the boundary of a body when no other
  // tetrahedron of the same body uses it.
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (const Face& f : outward_faces(tets[t])) {
      const Use& u = faces.at(sorted(f));
      const int other = u.count == 2 ? (u.tet[0] == static_cast<int>(t) ? u.tet[1] : u.tet[0]) : -1;
      if (other < 0 || body_of[static_cast<std::size_t>(other)] != body_of[t])
        body_faces[static_cast<std::size_t>(body_of[t])].push_back(f);
    }

  // Per-body regions counted for naming.
  std::unordered_map<int, int> bodies_in_region;
  for (const auto& k : body_key) ++bodies_in_region[k.first];
  std::unordered_map<int, int> seen_in_region;
  std::vector<char> used(static_cast<std::size_t>(nv), 0);
  for (std::size_t b = 0; b < nb; ++b) {
    TetBody& body = result.bodies[b];
    const int r = body_key[b].first;
    const int k = ++seen_in_region[r];
    if (regions) {
      body.region = r;
      const std::string rn = static_cast<std::size_t>(r) < mesh.region_names.size() && !mesh.region_names[static_cast<std::size_t>(r)].empty()
                                 ? mesh.region_names[static_cast<std::size_t>(r)]
                                 : "region " + std::to_string(r);
      body.name = bodies_in_region[r] > 1 ? rn + " body " + std::to_string(k) : rn;
    } else {
      body.name = "body " + std::to_string(b + 1);
    }
    // Compact the vertices: boundary nodes in ascending original index.
    std::vector<int> nodes;
    for (const Face& f : body_faces[b])
      for (int v : f) nodes.push_back(v);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    std::unordered_map<int, int> local;
    local.reserve(nodes.size());
    body.surface.V.resize(static_cast<Eigen::Index>(nodes.size()), 3);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      local[nodes[i]] = static_cast<int>(i);
      body.surface.V.row(static_cast<Eigen::Index>(i)) = mesh.V.row(nodes[i]);
    }
    body.surface.F.resize(static_cast<Eigen::Index>(body_faces[b].size()), 3);
    for (std::size_t i = 0; i < body_faces[b].size(); ++i)
      for (int c = 0; c < 3; ++c) body.surface.F(static_cast<Eigen::Index>(i), c) = local.at(body_faces[b][i][c]);
    body.surface_volume = signed_volume(body.surface);
  }
  for (const auto& t : tets)
    for (int v : t) used[static_cast<std::size_t>(v)] = 1;
  result.unused_nodes = static_cast<std::int64_t>(std::count(used.begin(), used.end(), 0));
  return result;
}

} // namespace grainshape::imaging
