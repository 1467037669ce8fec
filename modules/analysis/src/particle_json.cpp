#include "grainshape/analysis/particle_json.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace grainshape {

namespace {

using Json = nlohmann::ordered_json;

/// The dump never throws on invalid UTF-8 in file or group names: such bytes become U+FFFD.
std::string dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

Json vector_json(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json matrix_rows_json(const Eigen::Matrix3d& m) {
  Json rows = Json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(vector_json(m.row(i).transpose()));
  return rows;
}

} // namespace

std::vector<std::string> solid_problems(const MeshCheck& c) {
  std::vector<std::string> out;
  auto count = [](std::int64_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  if (!c.finite) out.emplace_back("non-finite coordinates");
  if (!c.indices_valid) out.emplace_back("face indices out of range");
  if (c.boundary_edges > 0)
    out.push_back("open: " + count(c.boundary_edges, "boundary edge", "boundary edges"));
  if (c.non_manifold_edges > 0) out.push_back("non-manifold: " + count(c.non_manifold_edges, "edge", "edges"));
  if (c.non_manifold_vertices > 0)
    out.push_back("non-manifold: " + count(c.non_manifold_vertices, "vertex", "vertices"));
  if (c.inconsistent_edges > 0)
    out.push_back("inconsistently oriented: " + count(c.inconsistent_edges, "edge", "edges"));
  // Inward orientation is only meaningful once the surface is closed and consistently oriented.
  // A zero or non-finite signed volume is not an orientation problem (two faces back to back, coincident
  // vertices, coordinates that overflow).
  if (c.closed && c.oriented && !c.outward)
    out.emplace_back(c.signed_volume < 0    ? "oriented inward (negative volume)"
                     : c.signed_volume == 0 ? "encloses no volume (flat or collapsed surface)"
                                            : "volume not finite (coordinates too large)");
  if (c.degenerate_faces > 0)
    out.push_back(count(c.degenerate_faces, "degenerate face", "degenerate faces"));
  if (c.self_intersecting_face_pairs > 0)
    out.push_back(
        count(c.self_intersecting_face_pairs, "self-intersecting face pair", "self-intersecting face pairs"));
  if (out.empty() && !c.is_valid_solid()) out.emplace_back("not a valid closed solid");
  return out;
}

namespace {

void add_checks(Json& particle, const MeshCheck& c) {
  particle["vertices"] = c.vertices;
  particle["faces"] = c.faces;
  particle["closed"] = c.closed;
  particle["manifold"] = c.manifold;
  particle["oriented"] = c.oriented;
  particle["outward"] = c.outward;
  particle["components"] = c.components;
  // -1 is the library's "not defined" (open, non-manifold or several components): JSON says null.
  particle["genus"] = c.genus >= 0 ? Json(c.genus) : Json(nullptr);
  particle["euler_characteristic"] = c.euler_characteristic;
  particle["edges"] = c.edges;
  particle["boundary_edges"] = c.boundary_edges;
  particle["non_manifold_edges"] = c.non_manifold_edges;
  particle["non_manifold_vertices"] = c.non_manifold_vertices;
  particle["inconsistent_edges"] = c.inconsistent_edges;
  particle["isolated_vertices"] = c.isolated_vertices;
  particle["degenerate_faces"] = c.degenerate_faces;
  particle["duplicate_vertices"] = c.duplicate_vertices;
  particle["duplicate_faces"] = c.duplicate_faces;
  particle["self_intersections"] =
      c.self_intersecting_face_pairs >= 0 ? Json(c.self_intersecting_face_pairs) : Json(nullptr);
  particle["valid_solid"] = c.is_valid_solid();
  if (!c.is_valid_solid()) particle["problems"] = solid_problems(c);
  particle["bbox"] = Json{{"min", vector_json(c.bbox_min)}, {"max", vector_json(c.bbox_max)}};
}

void add_mass_properties(Json& particle, const MassProperties& mp) {
  particle["volume"] = mp.volume;
  particle["surface_area"] = mp.surface_area;
  particle["mass"] = mp.mass;
  particle["centroid"] = vector_json(mp.centroid);
  particle["inertia_tensor"] = matrix_rows_json(mp.inertia);
  particle["principal_inertia"] = vector_json(mp.principal_moments);
  // The library stores the axes as columns; rows read more naturally in JSON (axes[i] is axis i).
  particle["principal_axes"] = matrix_rows_json(mp.principal_axes.transpose());
}

void add_convex_hull(Json& particle, const ConvexHull& hull, double volume) {
  particle["hull_volume"] = hull.volume;
  particle["hull_area"] = hull.surface_area;
  // Same ratio as grainshape::convexity(), without building the hull a second time.
  particle["convexity"] = volume / hull.volume;
}

template <class T, class F>
Json result_json(const MethodResult<T>& r, F&& to_json) {
  return r.ok() ? to_json(*r.value) : Json{{"error", r.error}};
}

Json obb_json(const Obb& b) {
  Json j;
  j["center"] = vector_json(b.center);
  j["axes"] = matrix_rows_json(b.axes.transpose()); // rows, in the order of dimensions
  j["dimensions"] = vector_json(b.extents);
  j["volume"] = b.volume;
  // Exact methods only (NaN for the heuristics): proven relative gap to the minimum, 0 when optimal.
  if (std::isfinite(b.optimality_gap)) j["optimality_gap"] = b.optimality_gap;
  return j;
}

Json ellipsoid_json(const Ellipsoid& e) {
  Json j;
  j["center"] = vector_json(e.center);
  j["axes"] = matrix_rows_json(e.axes.transpose());
  j["dimensions"] = vector_json(2 * e.semi_axes); // full axis lengths, like the box extents
  j["residual"] = e.residual;
  return j;
}

Json sphere_json(const Sphere& s) { return Json{{"center", vector_json(s.center)}, {"radius", s.radius}}; }

Json orientation_tensor_json(const OrientationTensor& t) {
  Json j;
  j["eigenvalues"] = vector_json(t.eigenvalues);
  j["eigenvectors"] = matrix_rows_json(t.eigenvectors.transpose());
  j["compactness"] = t.compactness;
  j["flatness"] = t.flatness;
  j["elongation"] = t.elongation;
  return j;
}


Json form_indices_json(const FormIndices& f) {
  Json j;
  j["dimensions"] = Json::array({f.dimensions.S, f.dimensions.I, f.dimensions.L});
  j["zingg"] = Json{{"flatness", f.zingg.flatness},
                    {"elongation", f.zingg.elongation},
                    {"class", to_string(f.zingg.shape_class)}};
  j["kong_fonseca"] = Json{{"flatness", f.kong_fonseca.flatness}, {"elongation", f.kong_fonseca.elongation}};
  j["potticary"] = Json{{"flatness", f.potticary.flatness},
                        {"elongation", f.potticary.elongation},
                        {"compactness", f.potticary.compactness}};
  j["angelidakis"] = Json{{"flatness", f.angelidakis.flatness},
                          {"elongation", f.angelidakis.elongation},
                          {"compactness", f.angelidakis.compactness},
                          {"class", to_string(f.angelidakis.shape_class)}};
  j["krumbein_sphericity"] = f.krumbein_sphericity;
  j["max_projection_sphericity"] = f.max_projection_sphericity;
  j["effective_form"] = f.effective_form;
  j["sneed_folk_class"] = to_string(f.sneed_folk_class);
  return j;
}

void add_characterisation(Json& particle, const FormReport& r) {
  Json boxes = Json::object();
  for (const ObbResult& b : r.obbs) boxes[to_string(b.method)] = result_json(b, obb_json);
  particle["obb"] = std::move(boxes);
  Json ellipsoids = Json::object();
  for (const EllipsoidResult& e : r.ellipsoids) ellipsoids[to_string(e.method)] = result_json(e, ellipsoid_json);
  particle["ellipsoid"] = std::move(ellipsoids);
  if (r.bounding_sphere)
    particle["bounding_sphere"] =
        result_json(*r.bounding_sphere, [](const BoundingSphere& b) { return sphere_json(b.sphere); });
  if (r.inscribed_sphere)
    particle["inscribed_sphere"] = result_json(*r.inscribed_sphere, [](const InscribedSphere& s) {
      Json j = sphere_json(s.sphere);
      j["method"] = to_string(s.method);
      if (std::isfinite(s.upper_bound)) j["upper_bound"] = s.upper_bound;
      return j;
    });
  if (r.orientation_tensor)
    particle["orientation_tensor"] = result_json(*r.orientation_tensor, orientation_tensor_json);
  if (!r.from_vertices) particle["sphericity_wadell"] = r.sphericity_wadell;
  Json forms = Json::object();
  for (const FormSourceResult& f : r.forms) forms[f.name] = result_json(f, form_indices_json);
  particle["form"] = std::move(forms);
}

Json stats_json(const CurvatureStats& s) {
  return Json{{"mean", s.mean}, {"min", s.min}, {"p05", s.p05}, {"p50", s.p50}, {"p95", s.p95}, {"max", s.max}};
}
Json curvature_json(const CurvatureSummary& s) {
  Json j;
  j["estimator"] = to_string(s.estimator);
  j["mean_H"] = s.H.mean;
  j["mean_K"] = s.K.mean;
  j["total_K"] = s.total_K;
  j["max_k1"] = s.k1.max;
  j["min_k2"] = s.k2.min;
  j["area"] = s.area;
  j["H"] = stats_json(s.H);
  j["K"] = stats_json(s.K);
  j["k1"] = stats_json(s.k1);
  j["k2"] = stats_json(s.k2);
  return j;
}

Json roundness_json(const Roundness& r) {
  Json j;
  j["inscribed_radius"] = r.inscribed_radius;
  j["wadell"] = r.wadell;
  j["wentworth"] = r.wentworth;
  j["corners"] = r.corners.size();
  Json list = Json::array();
  for (const Corner& c : r.corners)
    list.push_back(Json{{"vertices", c.vertices.size()}, {"area", c.area}, {"radius", c.radius},
                        {"max_k1", c.max_k1}, {"centroid", vector_json(c.centroid)}});
  j["corner_list"] = std::move(list);
  return j;
}

Json harkness_zervos_json(const HarknessZervosAngularity& h) {
  return Json{{"ellipsoid", to_string(h.ellipsoid.method)}, {"overlap_ratio", h.overlap_ratio},
              {"overlap_volume", h.overlap_volume}, {"ellipsoid_volume", h.ellipsoid_volume},
              {"method", to_string(h.method)}};
}

/// "curvature" and "roundness" (docs/cli.md); each failure is {"error": ...} in its key.
void add_roundness(Json& entry, const RoundnessAnalysis& ra) {
  if (!ra.curvature.ok()) {
    entry["curvature"] = Json{{"error", ra.curvature.error}};
    return;
  }
  entry["curvature"] = curvature_json(ra.summary);
  Json r;
  if (!ra.skipped.empty()) {
    r["skipped"] = ra.skipped;
  } else if (!ra.roundness->ok()) {
    r["error"] = ra.roundness->error;
  } else {
    r = roundness_json(*ra.roundness->value);
    r["angularity_kong_fonseca"] = ra.angularity_kong_fonseca;
  }
  if (ra.harkness_zervos) {
    if (ra.harkness_zervos->ok()) {
      r["angularity_harkness_zervos"] = ra.harkness_zervos->value->angularity;
      r["harkness_zervos"] = harkness_zervos_json(*ra.harkness_zervos->value);
    } else {
      r["angularity_harkness_zervos"] = nullptr;
      r["harkness_zervos"] = Json{{"error", ra.harkness_zervos->error}};
    }
  }
  entry["roundness"] = std::move(r);
}

Json repair_json(const RepairReport& r) {
  Json j;
  j["welded_vertices"] = r.welded_vertices;
  j["removed_degenerate_faces"] = r.removed_degenerate_faces;
  j["removed_duplicate_faces"] = r.removed_duplicate_faces;
  j["removed_isolated_vertices"] = r.removed_isolated_vertices;
  j["split_non_manifold_vertices"] = r.split_non_manifold_vertices;
  j["flipped_faces"] = r.flipped_faces;
  j["filled_holes"] = r.filled_holes;
  j["added_hole_faces"] = r.added_hole_faces;
  j["unfilled_holes"] = r.unfilled_holes;
  j["components"] = r.components;
  j["dropped_components"] = r.dropped_components;
  j["log"] = r.log;
  return j;
}


/// The vertex-form keys (docs/cli.md): the hull of the vertices, characterise's keys, and "skipped".
void add_vertex_form(Json& entry, const ParticleAnalysis& a, const ParticleAnalysisOptions& o) {
  const FormReport& form = *a.form;
  entry["from_vertices"] = true;
  entry["hull_volume"] = form.hull.volume;
  entry["hull_area"] = form.hull.surface_area;
  add_characterisation(entry, form);
  Json skipped = Json::array();
  for (const SkippedQuantity& s : form.skipped) skipped.push_back(Json{{"quantity", s.quantity}, {"reason", s.reason}});
  const std::string reason = form.skipped.empty() ? std::string() : form.skipped.front().reason;
  if (a.roundness) {
    add_roundness(entry, *a.roundness);
    skipped.push_back(Json{{"quantity", "roundness"}, {"reason", reason}});
  }
  if (o.roughness) skipped.push_back(Json{{"quantity", "roughness"}, {"reason", reason}});
  entry["skipped"] = std::move(skipped);
}

/// The solid-form keys: mass properties, hull, characterise's keys, roundness, roughness.
void add_solid_form(Json& entry, const ParticleAnalysis& a, const ParticleAnalysisOptions& o) {
  const FormReport& form = *a.form;
  entry["reoriented"] = form.reoriented;
  add_mass_properties(entry, form.mass);
  add_convex_hull(entry, form.hull, form.mass.volume);
  entry["from_vertices"] = false;
  add_characterisation(entry, form);
  if (a.roundness) add_roundness(entry, *a.roundness);
  if (a.roughness) {
    if (!a.roughness->ok()) {
      entry["roughness"] = Json{{"error", a.roughness->error}};
    } else {
      const roughness::PatchRoughness& r = a.roughness->value->area_weighted;
      entry["roughness"] = Json{{"lambda_c", o.roughness->cutoff}, {"patch_radius", o.roughness->patch_radius},
                                {"patches", a.roughness->value->patches.size()}, {"Sa", r.Sa}, {"Sq", r.Sq},
                                {"Ssk", r.Ssk}, {"Sku", r.Sku}, {"Sp", r.Sp}, {"Sv", r.Sv}, {"Sz", r.Sz},
                                {"Sdq", r.Sdq}, {"Sdr", r.Sdr}};
    }
  }
}

} // namespace

std::string particle_json(const ParticleAnalysis& a, const ParticleAnalysisOptions& options,
                          const std::string& error_message) {
  Json entry;
  entry["source"] = a.source;
  entry["name"] = a.name;
  if (a.check) add_checks(entry, *a.check);
  if (a.form && a.form->from_vertices) {
    add_vertex_form(entry, a, options);
  } else if (a.form) {
    add_solid_form(entry, a, options);
  } else if (!a.form_error.empty()) {
    entry["form_error"] = a.form_error;
  } else if (a.mass) {
    entry["reoriented"] = a.reoriented;
    add_mass_properties(entry, *a.mass);
    if (a.hull) add_convex_hull(entry, *a.hull, a.mass->volume);
  }
  if (a.repair) entry["repair"] = repair_json(*a.repair);
  if (!a.ok()) entry["error"] = error_message.empty() ? a.error : error_message;
  return dump(entry);
}
} // namespace grainshape
