// characterise(): every section on boxes (analytic values) and an ellipsoid, dimension-source names,
// failures of one method recorded without failing the report, and the error paths.
#include <grainshape/core/exceptions.h>
#include <grainshape/core/primitives.h>
#include <grainshape/core/transforms.h>
#include <grainshape/form/characterise.h>

#include "core/test_meshes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("dimension source names", "[characterise]") {
  CHECK(dimension_source_from_string("min_volume").kind == DimensionSource::Kind::Box);
  CHECK(dimension_source_from_string("min_volume").box == ObbMethod::MinVolume);
  CHECK(dimension_source_from_string("aabb").box == ObbMethod::Aabb);
  // "inertia" is the box; the inertia-equivalent ellipsoid needs its prefix.
  CHECK(dimension_source_from_string("inertia").kind == DimensionSource::Kind::Box);
  CHECK(dimension_source_from_string("inertia").box == ObbMethod::Inertia);
  CHECK(dimension_source_from_string("ellipsoid_inertia").kind == DimensionSource::Kind::Ellipsoid);
  CHECK(dimension_source_from_string("ellipsoid_inertia").ellipsoid == EllipsoidMethod::Inertia);
  CHECK(dimension_source_from_string("lsq").ellipsoid == EllipsoidMethod::Lsq);
  CHECK(dimension_source_from_string("lsq").kind == DimensionSource::Kind::Ellipsoid);
  CHECK(dimension_source_from_string("ellipsoid_mvee").ellipsoid == EllipsoidMethod::Mvee);
  for (const char* name : {"aabb", "pca", "inertia", "cgal", "min_volume", "min_area", "min_edge_sum",
                           "ellipsoid_lsq", "ellipsoid_inertia", "ellipsoid_mvee"})
    CHECK(to_string(dimension_source_from_string(name)) == name);
  CHECK(to_string(dimension_source_from_string("mvee")) == "ellipsoid_mvee");
  REQUIRE_THROWS_AS(dimension_source_from_string("bogus"), InvalidInputError);
  REQUIRE_THROWS_AS(dimension_source_from_string("ellipsoid_min_volume"), InvalidInputError);
  REQUIRE_THROWS_AS(dimension_source_from_string(""), InvalidInputError);
}

TEST_CASE("characterise a rotated 1 x 2 x 5 box", "[characterise]") {
  std::mt19937_64 rng(11);
  const Eigen::Matrix3d R = test::random_rotation(rng);
  const Eigen::Vector3d t(5, -3, 100);
  const Mesh mesh = transformed(box(5, 2, 1, 2), R, t);
  CharacteriseOptions o;
  o.obb_methods = {ObbMethod::MinVolume, ObbMethod::Pca};
  o.ellipsoid_methods = {EllipsoidMethod::Inertia};
  o.dimension_sources = {dimension_source_from_string("min_volume"), dimension_source_from_string("aabb")};
  const FormReport r = characterise(mesh, o);

  CHECK_THAT(r.mass.volume, WithinRel(10.0, 1e-13));
  CHECK_THAT(r.convexity, WithinAbs(1.0, 1e-12));
  CHECK_THAT(r.sphericity_wadell, WithinRel(std::cbrt(36 * std::numbers::pi * 100) / 34, 1e-13));

  // min_volume and pca as requested, then aabb added by the dimension sources.
  REQUIRE(r.obbs.size() == 3);
  CHECK(r.obbs[0].method == ObbMethod::MinVolume);
  CHECK(r.obbs[1].method == ObbMethod::Pca);
  CHECK(r.obbs[2].method == ObbMethod::Aabb);
  const ObbResult* mv = r.find(ObbMethod::MinVolume);
  REQUIRE(mv != nullptr);
  REQUIRE(mv->ok());
  CHECK_THAT(mv->value->extents(0), WithinAbs(1.0, 1e-9));
  CHECK_THAT(mv->value->extents(1), WithinAbs(2.0, 1e-9));
  CHECK_THAT(mv->value->extents(2), WithinAbs(5.0, 1e-9));
  CHECK_THAT((mv->value->center - t).norm(), WithinAbs(0.0, 1e-9));
  CHECK(r.find(ObbMethod::Cgal) == nullptr);

  REQUIRE(r.ellipsoids.size() == 1);
  REQUIRE(r.ellipsoids[0].ok());

  REQUIRE(r.bounding_sphere);
  REQUIRE(r.bounding_sphere->ok());
  CHECK_THAT(r.bounding_sphere->value->sphere.radius, WithinRel(std::sqrt(30.0) / 2, 1e-9));
  REQUIRE(r.inscribed_sphere);
  REQUIRE(r.inscribed_sphere->ok());
  CHECK_THAT(r.inscribed_sphere->value->sphere.radius, WithinAbs(0.5, 1e-9));
  REQUIRE(r.orientation_tensor);
  REQUIRE(r.orientation_tensor->ok());
  CHECK_THAT(r.orientation_tensor->value->eigenvalues(0), WithinAbs(10.0 / 17, 1e-12));
  CHECK_THAT(r.orientation_tensor->value->eigenvalues(2), WithinAbs(2.0 / 17, 1e-12));

  REQUIRE(r.forms.size() == 2);
  CHECK(r.forms[0].name == "min_volume");
  REQUIRE(r.forms[0].ok());
  const FormIndices& f = *r.forms[0].value;
  CHECK_THAT(f.zingg.flatness, WithinAbs(0.5, 1e-9));
  CHECK_THAT(f.zingg.elongation, WithinAbs(0.4, 1e-9));
  CHECK(f.zingg.shape_class == ZinggClass::Blade);
  CHECK_THAT(f.angelidakis.flatness, WithinAbs(5.0 / 18, 1e-9));
  CHECK_THAT(f.angelidakis.elongation, WithinAbs(7.0 / 18, 1e-9));
  CHECK(f.angelidakis.shape_class == AngelidakisClass::Bladed);
  CHECK(f.sneed_folk_class == SneedFolkClass::VeryElongate); // c/a = 0.2, (a − b)/(a − c) = 3/4
  // The axis-aligned box of a rotated box is larger, and not of the box's proportions.
  CHECK(r.forms[1].name == "aabb");
  REQUIRE(r.forms[1].ok());
  const FormDimensions& aabb = r.forms[1].value->dimensions;
  CHECK(aabb.S * aabb.I * aabb.L > 10.0 + 1e-3);
}

TEST_CASE("characterise an axis-aligned unit cube", "[characterise]") {
  const FormReport r = characterise(box(1, 1, 1));
  CHECK_THAT(r.sphericity_wadell, WithinAbs(0.805996, 5e-7));
  REQUIRE(r.forms.size() == 1);
  CHECK(r.forms[0].name == "min_volume");
  REQUIRE(r.forms[0].ok());
  CHECK_THAT(r.forms[0].value->dimensions.S, WithinAbs(1.0, 1e-12));
  CHECK_THAT(r.forms[0].value->dimensions.L, WithinAbs(1.0, 1e-12));
  CHECK(r.forms[0].value->angelidakis.shape_class == AngelidakisClass::Compact);
  CHECK(r.forms[0].value->zingg.shape_class == ZinggClass::Spheroid);
  CHECK(r.forms[0].value->sneed_folk_class == SneedFolkClass::Compact);
  CHECK(r.ellipsoids.empty());
}

TEST_CASE("characterise an ellipsoid: ellipsoid dimensions are full axis lengths", "[characterise]") {
  const Mesh mesh = ellipsoid(3, 2, 1, 4);
  CharacteriseOptions o;
  o.obb_methods = {};
  o.ellipsoid_methods = {EllipsoidMethod::Lsq};
  o.dimension_sources = {dimension_source_from_string("ellipsoid_inertia"), dimension_source_from_string("lsq"),
                         dimension_source_from_string("min_volume")};
  o.inscribed_sphere = false;
  const FormReport r = characterise(mesh, o);
  CHECK_FALSE(r.inscribed_sphere.has_value());
  REQUIRE(r.ellipsoids.size() == 2);
  CHECK(r.ellipsoids[0].method == EllipsoidMethod::Lsq);
  CHECK(r.ellipsoids[1].method == EllipsoidMethod::Inertia);
  REQUIRE(r.obbs.size() == 1);
  REQUIRE(r.forms.size() == 3);
  const FormIndices ideal = form_indices({2, 4, 6});
  for (const FormSourceResult& f : r.forms) {
    INFO(f.name << ": " << f.error);
    REQUIRE(f.ok());
    // The mesh is inscribed in the ideal ellipsoid (4 subdivisions: ~0.3% short of it).
    CHECK_THAT(f.value->dimensions.S, WithinRel(2.0, 1e-2));
    CHECK_THAT(f.value->dimensions.I, WithinRel(4.0, 1e-2));
    CHECK_THAT(f.value->dimensions.L, WithinRel(6.0, 1e-2));
    CHECK_THAT(f.value->angelidakis.flatness, WithinAbs(ideal.angelidakis.flatness, 1e-2));
    CHECK_THAT(f.value->angelidakis.elongation, WithinAbs(ideal.angelidakis.elongation, 1e-2));
    CHECK(f.value->angelidakis.shape_class == ideal.angelidakis.shape_class);
  }
  REQUIRE(r.bounding_sphere);
  REQUIRE(r.bounding_sphere->ok());
  CHECK_THAT(r.bounding_sphere->value->sphere.radius, WithinRel(3.0, 1e-9));
}

TEST_CASE("a failing method is recorded, the report goes on", "[characterise]") {
  // No MVEE design can be certified to 1e-300 (far below rounding), so mvee fails on the rounded box.
  CharacteriseOptions o;
  o.ellipsoid.max_iterations = 1;
  o.ellipsoid.mvee_tolerance = 1e-300;
  o.dimension_sources = {dimension_source_from_string("mvee"), dimension_source_from_string("min_volume")};
  const FormReport r = characterise(rounded_box(3, 2, 1, 0.3, 4), o);
  const EllipsoidResult* mvee = r.find(EllipsoidMethod::Mvee);
  REQUIRE(mvee != nullptr);
  REQUIRE_FALSE(mvee->ok());
  CHECK_FALSE(mvee->error.empty());
  REQUIRE(r.forms.size() == 2);
  CHECK_FALSE(r.forms[0].ok());
  CHECK(r.forms[0].error.find("mvee") != std::string::npos);
  CHECK(r.forms[1].ok());
  CHECK(r.orientation_tensor->ok());
}

TEST_CASE("characterise: invalid particles", "[characterise]") {
  Mesh open = box(1, 1, 1);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  CharacteriseOptions strict;
  strict.reorient_inward = false;
  strict.from_vertices = false;
  REQUIRE_THROWS_AS(characterise(open, strict), TopologyError);
  REQUIRE_THROWS_AS(characterise(test::reversed(box(1, 1, 1)), strict), InvalidInputError);
  REQUIRE_THROWS_AS(characterise(Mesh{}), InvalidInputError);
  Mesh bad_index = box(1, 1, 1);
  bad_index.F(3, 1) = 99;
  REQUIRE_THROWS_AS(characterise(bad_index), InvalidInputError);
  Mesh nan = box(1, 1, 1);
  nan.V(2, 0) = std::nan("");
  REQUIRE_THROWS_AS(characterise(nan), InvalidInputError);
  // Two triangles back to back: closed, oriented, no volume, and flat, so not even a hull.
  Mesh flat;
  flat.V = (Eigen::MatrixX3d(3, 3) << 0, 0, 0, 1, 0, 0, 0, 1, 0).finished();
  flat.F = (Eigen::MatrixX3i(2, 3) << 0, 1, 2, 0, 2, 1).finished();
  REQUIRE_THROWS_AS(characterise(flat, strict), InvalidInputError);
  REQUIRE_THROWS_AS(characterise(flat), InvalidInputError);
}

namespace {

/// Every number characterise reports, in a fixed order, so that two reports compare exactly.
std::vector<double> report_numbers(const FormReport& r) {
  std::vector<double> v = {r.hull.volume};
  if (!r.from_vertices) { // NaN there, and NaN != NaN
    v.insert(v.end(), {r.mass.volume, r.mass.surface_area, r.convexity, r.sphericity_wadell});
    for (int i = 0; i < 3; ++i) v.push_back(r.mass.principal_moments(i));
  }
  for (const ObbResult& b : r.obbs)
    if (b.ok()) v.insert(v.end(), {b.value->extents(0), b.value->extents(1), b.value->extents(2)});
  for (const EllipsoidResult& e : r.ellipsoids)
    if (e.ok()) v.insert(v.end(), {e.value->semi_axes(0), e.value->semi_axes(1), e.value->semi_axes(2)});
  if (r.bounding_sphere && r.bounding_sphere->ok()) v.push_back(r.bounding_sphere->value->sphere.radius);
  if (r.inscribed_sphere && r.inscribed_sphere->ok()) v.push_back(r.inscribed_sphere->value->sphere.radius);
  if (r.orientation_tensor && r.orientation_tensor->ok())
    for (int i = 0; i < 3; ++i) v.push_back(r.orientation_tensor->value->eigenvalues(i));
  for (const FormSourceResult& f : r.forms)
    if (f.ok())
      v.insert(v.end(), {f.value->zingg.flatness, f.value->zingg.elongation, f.value->angelidakis.compactness,
                         f.value->krumbein_sphericity, f.value->max_projection_sphericity});
  return v;
}

bool has_skipped(const FormReport& r, const std::string& quantity) {
  for (const SkippedQuantity& s : r.skipped)
    if (s.quantity == quantity) return !s.reason.empty();
  return false;
}

/// box(lx, ly, lz) without the two triangles of its top face (z = max).
Mesh without_top(const Mesh& m) {
  const double top = m.V.col(2).maxCoeff();
  Mesh out = m;
  Eigen::Index k = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    bool on_top = true;
    for (int j = 0; j < 3; ++j) on_top = on_top && m.V(m.F(f, j), 2) == top;
    if (!on_top) out.F.row(k++) = m.F.row(f);
  }
  out.F.conservativeResize(k, 3);
  return out;
}

} // namespace

TEST_CASE("characterise: an inward-wound solid is the solid it encloses", "[characterise]") {
  CharacteriseOptions o;
  o.obb_methods = {ObbMethod::MinVolume, ObbMethod::Aabb, ObbMethod::Pca, ObbMethod::Inertia};
  o.ellipsoid_methods = {EllipsoidMethod::Lsq, EllipsoidMethod::Inertia, EllipsoidMethod::Mvee};
  o.dimension_sources = {dimension_source_from_string("min_volume"), dimension_source_from_string("ellipsoid_inertia")};
  for (const Mesh& outward : {icosphere(1.0, 3), box(3, 2, 1, 2)}) {
    const FormReport a = characterise(outward, o);
    const FormReport b = characterise(test::reversed(outward), o);
    CHECK_FALSE(a.reoriented);
    CHECK(b.reoriented);
    CHECK_FALSE(b.from_vertices);
    CHECK(b.skipped.empty());
    CHECK(b.mass.volume > 0);
    // Reversing the reversal gives back the outward mesh face for face, so every number is identical.
    const std::vector<double> x = report_numbers(a), y = report_numbers(b);
    REQUIRE(x.size() == y.size());
    REQUIRE(x.size() > 25);
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(x[i] == y[i]);
  }
  // The analytic truth for the box: V = 6, A = 22.
  const FormReport r = characterise(test::reversed(box(3, 2, 1, 2)), o);
  CHECK_THAT(r.mass.volume, WithinRel(6.0, 1e-14));
  CHECK_THAT(r.mass.surface_area, WithinRel(22.0, 1e-14));
  CHECK_THAT(r.obbs[0].value->extents(2), WithinRel(3.0, 1e-12));
  CharacteriseOptions strict = o;
  strict.reorient_inward = false;
  REQUIRE_THROWS_AS(characterise(test::reversed(box(3, 2, 1)), strict), InvalidInputError);
}

TEST_CASE("characterise: an open box from its vertices", "[characterise]") {
  CharacteriseOptions o;
  o.obb_methods = {ObbMethod::MinVolume, ObbMethod::Aabb, ObbMethod::Pca, ObbMethod::Inertia, ObbMethod::MinArea};
  o.ellipsoid_methods = {EllipsoidMethod::Inertia, EllipsoidMethod::Mvee};
  o.dimension_sources = {dimension_source_from_string("min_volume"), dimension_source_from_string("aabb"),
                         dimension_source_from_string("inertia"), dimension_source_from_string("ellipsoid_inertia")};
  const Mesh closed = box(3, 2, 1, 2);
  const Mesh open = without_top(closed);
  REQUIRE(open.F.rows() == closed.F.rows() - 8); // a 2 x 2 grid per face: 8 triangles on top
  const FormReport c = characterise(closed, o);
  const FormReport r = characterise(open, o);
  CHECK(r.from_vertices);
  CHECK_FALSE(r.reoriented);
  CHECK(std::isnan(r.mass.volume));
  CHECK(std::isnan(r.convexity));
  CHECK(std::isnan(r.sphericity_wadell));
  CHECK_FALSE(r.inscribed_sphere.has_value());
  // The hull of the vertices is the closed box's: V = 6, A = 22 exactly up to rounding.
  CHECK_THAT(r.hull.volume, WithinRel(6.0, 1e-14));
  CHECK_THAT(r.hull.surface_area, WithinRel(22.0, 1e-14));
  CHECK(r.hull.volume == c.hull.volume);
  // Boxes from the vertices alone: the aabb exactly, the exact minimum to rounding; no inertia box.
  REQUIRE(r.find(ObbMethod::Aabb));
  REQUIRE(r.find(ObbMethod::Aabb)->ok());
  CHECK(r.find(ObbMethod::Aabb)->value->extents == Eigen::Vector3d(1, 2, 3));
  for (const ObbMethod m : {ObbMethod::MinVolume, ObbMethod::MinArea, ObbMethod::Pca}) {
    REQUIRE(r.find(m));
    REQUIRE(r.find(m)->ok());
    for (int i = 0; i < 3; ++i) CHECK_THAT(r.find(m)->value->extents(i), WithinRel(i + 1.0, 1e-12));
  }
  CHECK(r.find(ObbMethod::Inertia) == nullptr);
  CHECK(r.find(EllipsoidMethod::Inertia) == nullptr);
  REQUIRE(r.find(EllipsoidMethod::Mvee));
  REQUIRE(r.find(EllipsoidMethod::Mvee)->ok());
  // The MVEE of a box's corners has semi-axes √3 · half-extents (the vertices of the closed box's hull).
  for (int i = 0; i < 3; ++i)
    CHECK_THAT(r.find(EllipsoidMethod::Mvee)->value->semi_axes(i), WithinRel(std::sqrt(3.0) * (i + 1) / 2, 1e-6));
  REQUIRE(r.bounding_sphere->ok());
  CHECK_THAT(r.bounding_sphere->value->sphere.radius, WithinRel(std::sqrt(14.0) / 2, 1e-12));
  // The orientation tensor of the surface as given (five faces, Σ A n nᵀ / Σ A): the two x faces have area
  // 2·1 each, the two y faces 3·1, the one z face left 3·2, so the diagonal is (4, 6, 6) / 16.
  REQUIRE(r.orientation_tensor->ok());
  const Eigen::Vector3d f = r.orientation_tensor->value->eigenvalues;
  CHECK_THAT(f(0), WithinRel(6.0 / 16, 1e-12));
  CHECK_THAT(f(1), WithinRel(6.0 / 16, 1e-12));
  CHECK_THAT(f(2), WithinRel(4.0 / 16, 1e-12));
  // Form indices of the box sources are the closed box's; the inertia sources are skipped.
  REQUIRE(r.forms.size() == 2);
  CHECK(r.forms[0].name == "min_volume");
  CHECK(r.forms[1].name == "aabb");
  REQUIRE(r.forms[1].ok());
  CHECK(r.forms[1].value->zingg.flatness == c.forms[1].value->zingg.flatness);
  CHECK(r.forms[1].value->zingg.elongation == c.forms[1].value->zingg.elongation);
  for (const char* q : {"mass_properties", "convexity", "sphericity_wadell", "inscribed_sphere", "obb.inertia",
                        "ellipsoid.inertia", "form.inertia", "form.ellipsoid_inertia"})
    CHECK(has_skipped(r, q));
  CHECK(r.skipped.size() == 8);
  CHECK(r.skipped[0].reason.find("open (8 boundary edges)") != std::string::npos);
  // Deterministic: the same input gives the same numbers.
  CHECK(report_numbers(r) == report_numbers(characterise(open, o)));
}

TEST_CASE("characterise: non-manifold and inconsistently oriented surfaces from their vertices", "[characterise]") {
  const Mesh closed = box(3, 2, 1);
  Mesh duplicated = closed; // one face twice: its three edges are in three faces
  duplicated.F.conservativeResize(closed.F.rows() + 1, 3);
  duplicated.F.row(closed.F.rows()) = closed.F.row(0);
  Mesh flipped = closed; // one face the wrong way round
  flipped.F.row(0) = Eigen::RowVector3i(closed.F(0, 0), closed.F(0, 2), closed.F(0, 1));
  for (const auto& [mesh, why] : {std::pair{duplicated, "non-manifold (3 edges in three or more faces)"},
                                  std::pair{flipped, "inconsistently oriented (3 edges)"}}) {
    const FormReport r = characterise(mesh);
    CHECK(r.from_vertices);
    CHECK_THAT(r.hull.volume, WithinRel(6.0, 1e-14));
    REQUIRE(r.forms.size() == 1);
    REQUIRE(r.forms[0].ok());
    CHECK_THAT(r.forms[0].value->dimensions.L, WithinRel(3.0, 1e-12));
    CHECK_THAT(r.forms[0].value->dimensions.S, WithinRel(1.0, 1e-12));
    REQUIRE_FALSE(r.skipped.empty());
    CHECK(r.skipped[0].reason.find(why) != std::string::npos);
    CharacteriseOptions strict;
    strict.from_vertices = false;
    REQUIRE_THROWS_AS(characterise(mesh, strict), TopologyError);
  }
}
