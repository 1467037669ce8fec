// The linear-time vertex welding and edge adjacency (modules/core/src/internal) against the sorting
// algorithms they replaced, written out here as the reference: hashed exact welding = lexicographic sort
// welding, the few-cell tolerance grid = a search of every earlier representative, bucketed half-edges =
// std::sort by (lo, hi, face, k), on meshes with duplicates, signed zeros, repeated indices, non-manifold
// edges and a high-degree fan; and the one-pass binary STL reader = the generic reader's welding.
#include <grainshape/core/checks.h>
#include <grainshape/core/io.h>
#include <grainshape/core/primitives.h>

#include "internal/topology.h"
#include "internal/weld.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <tuple>
#include <unistd.h>

using namespace grainshape;

namespace {

// The welding by sort that representatives(V, 0) used before: indices sorted lexicographically by
// coordinates (ties by index), each run of equal coordinates represented by its first index.
std::vector<int> sort_representatives(const Vertices& V) {
  std::vector<int> order(static_cast<size_t>(V.rows()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (V(a, k) != V(b, k)) return V(a, k) < V(b, k);
    return a < b;
  });
  std::vector<int> rep(order.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && V.row(order[j]) == V.row(order[i])) ++j;
    for (size_t k = i; k < j; ++k) rep[static_cast<size_t>(order[k])] = order[i];
    i = j;
  }
  return rep;
}

// The definition of representatives(V, tol): the earliest earlier representative within tol.
std::vector<int> brute_representatives(const Vertices& V, double tol) {
  std::vector<int> rep(static_cast<size_t>(V.rows())), reps;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    int best = static_cast<int>(i);
    for (int j : reps)
      if (j < best && (V.row(i) - V.row(j)).squaredNorm() <= tol * tol) best = j;
    rep[static_cast<size_t>(i)] = best;
    if (best == i) reps.push_back(best);
  }
  return rep;
}

std::vector<internal::HalfEdge> sort_half_edges(const Triangles& F) {
  std::vector<internal::HalfEdge> h;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a != b)
        h.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), static_cast<std::int8_t>(k), a < b});
    }
  std::sort(h.begin(), h.end(), [](const internal::HalfEdge& x, const internal::HalfEdge& y) {
    return std::tie(x.lo, x.hi, x.face, x.k) < std::tie(y.lo, y.hi, y.face, y.k);
  });
  return h;
}

template <class A, class B>
bool same(const A& a, const B& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].lo != b[i].lo || a[i].hi != b[i].hi || a[i].face != b[i].face || a[i].k != b[i].k ||
        a[i].forward != b[i].forward)
      return false;
  return true;
}

// A point set with exact duplicates (bit-identical and -0.0 / +0.0) in shuffled order.
Vertices points_with_duplicates(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> coord(-3, 3); // few distinct values: many duplicates
  Vertices V(n, 3);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const int c = coord(rng);
      V(i, k) = c == 0 ? (rng() % 2 ? -0.0 : 0.0) : 0.25 * c;
    }
  return V;
}

} // namespace

TEST_CASE("hash welding equals sort welding, signed zeros merged", "[weld]") {
  std::mt19937 rng(7);
  for (int n : {1, 2, 10, 343, 5000}) {
    const Vertices V = points_with_duplicates(rng, n);
    REQUIRE(internal::representatives(V, 0.0) == sort_representatives(V));
  }
  Vertices V(3, 3);
  V << -0.0, 1, 0.0, 0.0, 1, -0.0, 0.0, 1, 0.0;
  REQUIRE(internal::representatives(V, 0.0) == std::vector<int>{0, 0, 0});
  // The welded mesh keeps the first occurrence's coordinates, bit for bit (the -0.0 of vertex 0).
  internal::ExactWelder w(1);
  REQUIRE(w.insert(-0.0, 1, 0.0) == 0);
  REQUIRE(w.insert(0.0, 1, -0.0) == 0);
  REQUIRE(w.insert(0.0, 1, 1e-300) == 1);
  REQUIRE(std::signbit(w.points[0]));
  for (int i = 0; i < 100; ++i) REQUIRE(w.insert(i, 2, 3) == i + 2); // past the table's first growth
  for (int i = 0; i < 100; ++i) REQUIRE(w.insert(i, 2, 3) == i + 2);
}

TEST_CASE("the tolerance grid equals the search of every representative", "[weld]") {
  std::mt19937 rng(11);
  const double tol = 1e-3;
  std::uniform_real_distribution<double> u(0, 0.05), jitter(-1.2e-3, 1.2e-3);
  for (int trial = 0; trial < 4; ++trial) {
    Vertices V(800, 3);
    for (int i = 0; i < 400; ++i)
      for (int k = 0; k < 3; ++k) V(i, k) = u(rng);
    // Half the points within about a tolerance of an earlier one: some inside it, some just outside,
    // chains (a point near a point that was itself merged) included.
    for (int i = 400; i < 800; ++i) {
      const int j = static_cast<int>(rng() % static_cast<unsigned>(i));
      for (int k = 0; k < 3; ++k) V(i, k) = V(j, k) + jitter(rng) / std::sqrt(3.0);
    }
    REQUIRE(internal::representatives(V, tol) == brute_representatives(V, tol));
  }
  // Points exactly one tolerance apart along an axis (on a cell boundary of 8 tolerances too).
  Vertices L(40, 3);
  for (int i = 0; i < 40; ++i) L.row(i) << i * 0.125, 0, 0;
  REQUIRE(internal::representatives(L, 0.125) == brute_representatives(L, 0.125));
}

TEST_CASE("check_mesh counts duplicate vertices within tolerance like the definition", "[weld][checks]") {
  Mesh m = icosphere(1, 2);
  const auto nv = m.V.rows();
  m.V.conservativeResize(nv + 3, 3);
  m.V.row(nv) = m.V.row(5) * (1 + 1e-14);    // within 1e-12 of the diagonal
  m.V.row(nv + 1) = m.V.row(7) * (1 + 1e-9); // not
  m.V.row(nv + 2) = m.V.row(5);              // exactly
  REQUIRE(check_mesh(m).duplicate_vertices == 2);
}

TEST_CASE("bucketed half-edges equal the sorted ones on non-manifold input", "[adjacency]") {
  std::mt19937 rng(3);
  SECTION("random faces over few vertices: repeated indices, edges in many faces, both directions") {
    for (int nv : {3, 5, 20}) {
      Triangles F(300, 3);
      for (int f = 0; f < 300; ++f)
        for (int k = 0; k < 3; ++k) F(f, k) = static_cast<int>(rng() % static_cast<unsigned>(nv));
      REQUIRE(same(internal::sorted_half_edges(F), sort_half_edges(F)));
    }
  }
  SECTION("a fan of 200 faces (a bucket past the insertion sort's limit), reversed faces mixed in") {
    Triangles F(200, 3);
    for (int f = 0; f < 200; ++f) {
      F.row(f) << 0, 1 + (f * 37) % 200, 1 + (f * 37 + 1) % 200;
      if (f % 3 == 0) std::swap(F(f, 1), F(f, 2));
    }
    REQUIRE(same(internal::sorted_half_edges(F), sort_half_edges(F)));
  }
  SECTION("negative indices take the sorting path") {
    Triangles F(2, 3);
    F << 0, -1, 2, 2, 1, 0;
    REQUIRE(same(internal::sorted_half_edges(F), sort_half_edges(F)));
  }
  SECTION("edge counts of a closed mesh with a non-manifold edge") {
    Mesh m = icosphere(1, 1);
    const auto nf = m.F.rows();
    const auto nv = m.V.rows();
    m.V.conservativeResize(nv + 1, 3);
    m.V.row(nv) << 5, 5, 5;
    m.F.conservativeResize(nf + 1, 3);
    m.F.row(nf) << m.F(0, 0), m.F(0, 1), static_cast<int>(nv); // a fin on face 0's first edge
    const auto s = internal::summarize_edges(m.F);
    REQUIRE(s.non_manifold == 1);
    REQUIRE(s.boundary == 2);
    REQUIRE(s.edges == 3 * nf / 2 + 2);
  }
}

TEST_CASE("duplicate faces: every repeat of a vertex set counts once", "[adjacency][checks]") {
  Mesh m = icosphere(1, 2);
  const auto nf = m.F.rows();
  m.F.conservativeResize(nf + 4, 3);
  m.F.row(nf) << m.F(3, 1), m.F(3, 2), m.F(3, 0);     // rotated copy
  m.F.row(nf + 1) << m.F(3, 0), m.F(3, 2), m.F(3, 1); // reversed copy
  m.F.row(nf + 2) << m.F(9, 0), m.F(9, 1), m.F(9, 2);
  m.F.row(nf + 3) << m.F(9, 2), m.F(9, 1), m.F(9, 0);
  REQUIRE(check_mesh(m).duplicate_faces == 4);
}

TEST_CASE("the one-pass binary STL reader welds as the generic reader does", "[weld][io]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("grainshape_weld_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Mesh m = icosphere(1.5, 3);
  write_mesh((dir / "b.stl").string(), m);
  const Mesh b = read_mesh((dir / "b.stl").string()); // welded while reading
  ReadOptions unwelded;
  unwelded.weld_identical = false;
  const Mesh raw = read_mesh((dir / "b.stl").string(), unwelded); // every facet corner its own vertex
  REQUIRE(raw.V.rows() == 3 * m.F.rows());
  // The reference: sort welding, vertices in order of first occurrence, faces remapped.
  const auto rep = sort_representatives(raw.V);
  std::vector<int> index(rep.size(), -1);
  Vertices V(m.V.rows(), 3);
  int next = 0;
  for (size_t i = 0; i < rep.size(); ++i)
    if (rep[i] == static_cast<int>(i)) {
      REQUIRE(next < V.rows());
      V.row(next) = raw.V.row(static_cast<Eigen::Index>(i));
      index[i] = next++;
    }
  REQUIRE(next == m.V.rows());
  REQUIRE(b.V == V);
  for (Eigen::Index f = 0; f < raw.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) REQUIRE(b.F(f, k) == index[static_cast<size_t>(rep[static_cast<size_t>(raw.F(f, k))])]);

  // -0.0 and +0.0 are one vertex, the first occurrence's bits kept.
  std::string bytes(80, ' ');
  const std::uint32_t n = 2;
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  const float tris[2][3][3] = {{{-0.0f, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0.0f, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 0};
    bytes.append(reinterpret_cast<const char*>(normal), 12);
    bytes.append(reinterpret_cast<const char*>(t), 36);
    bytes.append(2, '\0');
  }
  std::ofstream((dir / "z.stl").string(), std::ios::binary) << bytes;
  const Mesh z = read_mesh((dir / "z.stl").string());
  REQUIRE(z.V.rows() == 4);
  REQUIRE(std::signbit(z.V(0, 0)));
  REQUIRE(z.F(1, 0) == 0);
  fs::remove_all(dir);
}
