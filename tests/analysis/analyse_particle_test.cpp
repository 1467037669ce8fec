// analyse_particle / analyse_repaired: the pipeline against analytic solids (a box's volume, hull and
// minimal box), against the modules' own functions called one by one (the independent computation the
// pipeline must equal bit for bit, although it shares the check, hull, mass properties, inscribed
// sphere and ellipsoid), and every kind of surface: outward, inward (default and strict), open,
// coplanar, non-finite, several components after repair.
#include <grainshape/analysis/analyse_particle.h>
#include <grainshape/analysis/particle_json.h>
#include <grainshape/core/io.h>
#include <grainshape/core/primitives.h>
#include <grainshape/core/transforms.h>
#include <grainshape/form/ellipsoid_fit.h>
#include <grainshape/form/inscribed_sphere.h>
#include <grainshape/form/obb.h>

#include "core/test_meshes.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

using namespace grainshape;
using grainshape::test::reversed;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

ParticleAnalysisOptions full_options() {
  ParticleAnalysisOptions o;
  o.form = CharacteriseOptions{};
  o.form->obb_methods = {ObbMethod::MinVolume, ObbMethod::Inertia, ObbMethod::MinArea};
  o.form->ellipsoid_methods = {EllipsoidMethod::Inertia, EllipsoidMethod::Mvee};
  return o;
}

Particle rock() {
  const std::filesystem::path path = std::filesystem::path(GRAINSHAPE_EXAMPLES_DIR) / "grains" / "rock_001.ply";
  return Particle{path.string(), "", read_mesh(path.string())};
}

} // namespace

TEST_CASE("analyse_particle: a box, against its analytic values", "[analysis]") {
  const Particle p{"", "box", box(2.0, 3.0, 5.0, 2)};
  const ParticleAnalysis a = analyse_particle(p, full_options());
  REQUIRE(a.ok());
  REQUIRE(a.check);
  CHECK(a.check->is_valid_solid());
  CHECK(a.check->self_intersecting_face_pairs == 0); // the check ran with the self-intersection test
  REQUIRE(a.mass);
  CHECK_THAT(a.mass->volume, WithinRel(30.0, 1e-12));
  CHECK_THAT(a.mass->surface_area, WithinRel(2 * (6.0 + 10.0 + 15.0), 1e-12));
  REQUIRE(a.hull);
  CHECK_THAT(a.hull->volume, WithinRel(30.0, 1e-12));
  REQUIRE(a.form);
  CHECK_FALSE(a.form->from_vertices);
  const ObbResult* box_result = a.form->find(ObbMethod::MinVolume);
  REQUIRE(box_result);
  REQUIRE(box_result->ok());
  CHECK_THAT(box_result->value->extents[0], WithinRel(2.0, 1e-9));
  CHECK_THAT(box_result->value->extents[1], WithinRel(3.0, 1e-9));
  CHECK_THAT(box_result->value->extents[2], WithinRel(5.0, 1e-9));
  // The box's inscribed sphere touches its two closest faces: R_in = 1, and so does roundness's.
  REQUIRE(a.form->inscribed_sphere);
  REQUIRE(a.form->inscribed_sphere->ok());
  CHECK_THAT(a.form->inscribed_sphere->value->sphere.radius, WithinRel(1.0, 1e-9));
  REQUIRE(a.roundness);
  REQUIRE(a.roundness->curvature.ok());
  REQUIRE(a.roundness->roundness);
  REQUIRE(a.roundness->roundness->ok());
  CHECK(a.roundness->roundness->value->inscribed_radius == a.form->inscribed_sphere->value->sphere.radius);
  REQUIRE(a.roundness->harkness_zervos);
  CHECK(a.roundness->harkness_zervos->ok());
  CHECK_FALSE(a.roughness); // not requested
  CHECK(a.surface.num_faces() == 0); // keep_surface is off
  CHECK(a.label() == " [box]");
}

TEST_CASE("analyse_particle equals the modules' functions called one by one", "[analysis]") {
  const Particle p = rock();
  ParticleAnalysisOptions o = full_options();
  o.keep_surface = true;
  const ParticleAnalysis a = analyse_particle(p, o);
  REQUIRE(a.ok());
  REQUIRE(a.form);
  const Mesh& mesh = p.mesh;
  CHECK(a.surface.V == mesh.V);
  CHECK(a.surface.F == mesh.F);

  // The form: characterise on its own (its own check, its methods' own hull and mass properties).
  CharacteriseOptions co = *o.form;
  const FormReport alone = characterise(mesh, co);
  CHECK(a.form->mass.volume == alone.mass.volume);
  CHECK(a.form->hull.volume == alone.hull.volume);
  REQUIRE(a.form->obbs.size() == alone.obbs.size());
  for (std::size_t i = 0; i < alone.obbs.size(); ++i) {
    REQUIRE(a.form->obbs[i].ok());
    CHECK(a.form->obbs[i].value->extents == alone.obbs[i].value->extents);
    // and each box method on its own, which computes the hull and mass properties itself
    ObbOptions bo = co.obb;
    bo.method = alone.obbs[i].method;
    const Obb b = oriented_bounding_box(mesh, bo);
    CHECK(a.form->obbs[i].value->extents == b.extents);
    CHECK(a.form->obbs[i].value->axes == b.axes);
  }
  for (const EllipsoidResult& e : a.form->ellipsoids) {
    REQUIRE(e.ok());
    EllipsoidOptions eo = co.ellipsoid;
    eo.method = e.method;
    const Ellipsoid f = fit_ellipsoid(mesh, eo);
    CHECK(e.value->semi_axes == f.semi_axes);
    CHECK(e.value->center == f.center);
  }
  const InscribedSphere in = maximal_inscribed_sphere(mesh, co.inscribed);
  REQUIRE(a.form->inscribed_sphere->ok());
  CHECK(a.form->inscribed_sphere->value->sphere.radius == in.sphere.radius);

  // Curvature, roundness, angularities and roughness on their own.
  const Curvature c = compute_curvature(mesh, o.roundness.curvature);
  REQUIRE(a.roundness->curvature.ok());
  CHECK(a.roundness->curvature.value->k1 == c.k1);
  CHECK(a.roundness->summary.H.mean == summarise(c).H.mean);
  RoundnessOptions ro;
  ro.inscribed_radius = in.sphere.radius;
  const Roundness r = roundness(mesh, c, ro);
  REQUIRE(a.roundness->roundness->ok());
  CHECK(a.roundness->roundness->value->wadell == r.wadell);
  CHECK(a.roundness->roundness->value->corners.size() == r.corners.size());
  CHECK(a.roundness->angularity_kong_fonseca == kong_fonseca_angularity(mesh, c, in.sphere.radius, ro.corner_tolerance));
  // The pipeline hands characterise's inertia ellipsoid to Harkness–Zervos instead of fitting it again.
  const HarknessZervosAngularity hz = harkness_zervos_angularity(mesh);
  REQUIRE(a.roundness->harkness_zervos->ok());
  CHECK(a.roundness->harkness_zervos->value->angularity == hz.angularity);
  CHECK(a.roundness->harkness_zervos->value->ellipsoid.semi_axes == hz.ellipsoid.semi_axes);
  CHECK_FALSE(a.roughness);

  // Roughness on a finely meshed ellipsoid (the rock is too coarse for a reference surface).
  const Particle fine{"", "ellipsoid", ellipsoid(2.0, 1.5, 1.0, 4)};
  ParticleAnalysisOptions ro_only;
  ro_only.form = CharacteriseOptions{};
  ro_only.roundness.enabled = false;
  ro_only.roughness = roughness::ParticleRoughnessOptions{};
  ro_only.roughness->cutoff = ro_only.roughness->patch_radius = 0.8;
  const ParticleAnalysis fa = analyse_particle(fine, ro_only);
  const roughness::ParticleRoughness rough = roughness::particle_roughness(fine.mesh, *ro_only.roughness);
  REQUIRE(fa.roughness);
  REQUIRE(fa.roughness->ok());
  CHECK(fa.roughness->value->area_weighted.Sq == rough.area_weighted.Sq);
  CHECK(fa.roughness->value->patches.size() == rough.patches.size());

  // With another density and exact arithmetic the box and ellipsoid methods use their own moments,
  // so they still equal the standalone calls; the mass scales with the density.
  o.mass.density = 2650;
  o.mass.arithmetic = Arithmetic::Exact;
  o.roundness.enabled = false;
  const ParticleAnalysis dense = analyse_particle(p, o);
  REQUIRE(dense.ok());
  CHECK_THAT(dense.mass->mass, WithinRel(2650 * a.mass->volume, 1e-12));
  for (std::size_t i = 0; i < dense.form->obbs.size(); ++i)
    CHECK(dense.form->obbs[i].value->extents == a.form->obbs[i].value->extents);
  CHECK_FALSE(dense.roundness);
}

TEST_CASE("analyse_particle: an inward surface is measured as the solid it encloses unless strict", "[analysis]") {
  const Mesh outward = box(1.0, 2.0, 3.0, 1);
  const Particle p{"", "inward", reversed(outward)};
  ParticleAnalysisOptions o = full_options();
  o.roundness.enabled = false;
  o.keep_surface = true;
  const ParticleAnalysis a = analyse_particle(p, o);
  REQUIRE(a.ok());
  CHECK(a.reoriented);
  CHECK(a.check->signed_volume < 0);
  REQUIRE(a.mass);
  CHECK_THAT(a.mass->volume, WithinRel(6.0, 1e-12));
  REQUIRE(a.form);
  CHECK(a.form->reoriented);
  CHECK(a.surface.F == outward.F); // the analysed surface is the reversed one (reversed() twice)

  o.strict = true;
  const ParticleAnalysis s = analyse_particle(p, o);
  REQUIRE(s.ok());
  CHECK_FALSE(s.reoriented);
  CHECK_FALSE(s.form);
  REQUIRE(s.mass);
  CHECK_THAT(s.mass->volume, WithinRel(-6.0, 1e-12));

  // Without a form (`info`), the inward surface also gets the enclosed solid's positive volume.
  ParticleAnalysisOptions info;
  const ParticleAnalysis i = analyse_particle(p, info);
  REQUIRE(i.ok());
  CHECK(i.reoriented);
  CHECK_THAT(i.mass->volume, WithinRel(6.0, 1e-12));
  CHECK_FALSE(i.form);
  CHECK_FALSE(i.roundness);
}

TEST_CASE("analyse_particle: surfaces that bound no solid", "[analysis]") {
  ParticleAnalysisOptions o = full_options();
  o.roughness = roughness::ParticleRoughnessOptions{};
  o.roughness->cutoff = 0.5;

  SECTION("open: the form of the vertices, roundness skipped, no angularity or roughness") {
    Mesh open = box(1.0, 1.0, 1.0, 2);
    open.F.conservativeResize(open.F.rows() - 2, 3); // two triangles of one face cell removed
    const ParticleAnalysis a = analyse_particle(Particle{"", "open", open}, o);
    REQUIRE(a.ok());
    REQUIRE(a.form);
    CHECK(a.form->from_vertices);
    CHECK_FALSE(a.mass);
    REQUIRE(a.hull);
    CHECK_THAT(a.hull->volume, WithinRel(1.0, 1e-12)); // every corner of the cube is still a vertex
    REQUIRE(a.roundness);
    CHECK(a.roundness->curvature.ok());
    CHECK_FALSE(a.roundness->skipped.empty());
    CHECK_FALSE(a.roundness->roundness);
    CHECK_FALSE(a.roundness->harkness_zervos);
    CHECK_FALSE(a.roughness);
    o.strict = true;
    const ParticleAnalysis s = analyse_particle(Particle{"", "open", open}, o);
    REQUIRE(s.ok());
    CHECK_FALSE(s.form);
    CHECK_FALSE(s.mass);
  }
  SECTION("one triangle: no form and the reason, not an error") {
    Mesh tri;
    tri.V.resize(3, 3);
    tri.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    tri.F.resize(1, 3);
    tri.F << 0, 1, 2;
    const ParticleAnalysis a = analyse_particle(Particle{"t.obj", "", tri}, o);
    REQUIRE(a.ok());
    CHECK_FALSE(a.form);
    CHECK_FALSE(a.form_error.empty());
    CHECK(a.label() == "t.obj");
  }
  SECTION("non-finite coordinates: the checks only") {
    Mesh m = box(1.0, 1.0, 1.0, 1);
    m.V(0, 0) = std::numeric_limits<double>::quiet_NaN();
    const ParticleAnalysis a = analyse_particle(Particle{"", "nan", m}, o);
    REQUIRE(a.check);
    CHECK_FALSE(a.check->finite);
    CHECK_FALSE(a.form);
    CHECK_FALSE(a.mass);
  }
}

TEST_CASE("analyse_repaired: each component is a particle with the repair report", "[analysis]") {
  Mesh two = box(1.0, 1.0, 1.0, 1);
  Mesh second = box(2.0, 2.0, 2.0, 1);
  second.V.col(0).array() += 5.0;
  Mesh both;
  both.V.resize(two.V.rows() + second.V.rows(), 3);
  both.V << two.V, second.V;
  both.F.resize(two.F.rows() + second.F.rows(), 3);
  both.F << two.F, (second.F.array() + static_cast<int>(two.V.rows())).matrix();
  ParticleAnalysisOptions o;
  const std::vector<ParticleAnalysis> parts = analyse_repaired(Particle{"f.obj", "grain", both}, o);
  REQUIRE(parts.size() == 2);
  double total = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    REQUIRE(parts[k].ok());
    CHECK(parts[k].name == "grain component " + std::to_string(k + 1));
    REQUIRE(parts[k].repair);
    CHECK(parts[k].repair->components == 2);
    total += parts[k].mass->volume;
  }
  CHECK_THAT(total, WithinRel(9.0, 1e-12));

  // Nothing left after repair: one result, the unrepaired check and the error.
  Mesh flat;
  flat.V.resize(3, 3);
  flat.V << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  flat.F.resize(1, 3);
  flat.F << 0, 1, 2;
  const std::vector<ParticleAnalysis> none = analyse_repaired(Particle{"g.obj", "", flat}, o);
  REQUIRE(none.size() == 1);
  CHECK_FALSE(none[0].ok());
  CHECK(none[0].check);
}

TEST_CASE("particle_json: the CLI's keys, in order, with the analysis's numbers", "[analysis]") {
  const Particle p{"b.obj", "box", box(2.0, 3.0, 5.0, 1)};
  ParticleAnalysisOptions o = full_options();
  o.roundness.enabled = false;
  const ParticleAnalysis a = analyse_particle(p, o);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(particle_json(a, o));
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  REQUIRE(keys.size() > 10);
  CHECK(keys[0] == "source");
  CHECK(keys[1] == "name");
  CHECK(keys[2] == "vertices");
  CHECK(j["volume"].get<double>() == a.mass->volume);
  CHECK(j["obb"]["min_volume"]["dimensions"][2].get<double>() == a.form->find(ObbMethod::MinVolume)->value->extents[2]);
  CHECK(j["inscribed_sphere"]["radius"].get<double>() == a.form->inscribed_sphere->value->sphere.radius);
  CHECK_FALSE(j.contains("error"));
  CHECK_FALSE(j.contains("curvature"));

  // A failed particle: what was computed, then the error (the given message, else the analysis's own).
  Mesh bad = box(1.0, 1.0, 1.0, 1);
  bad.F(0, 0) = 99;
  ParticleAnalysis failed = analyse_particle(Particle{"c.obj", "", bad}, o);
  failed.error = "boom";
  const nlohmann::ordered_json f = nlohmann::ordered_json::parse(particle_json(failed, o));
  CHECK(f["error"] == "boom");
  CHECK(nlohmann::ordered_json::parse(particle_json(failed, o, "c.obj: boom"))["error"] == "c.obj: boom");
  CHECK(std::prev(f.end()).key() == "error");
  CHECK(solid_problems(*failed.check).front() == "face indices out of range");
}
