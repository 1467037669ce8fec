#include "commands.h"

#include "inputs.h"
#include "json_report.h"

#include "grainshape/core/combine.h"
#include "grainshape/core/checks.h"
#include "grainshape/core/convex_hull.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/remove_unreferenced.h"
#include "grainshape/core/repair.h"
#include "grainshape/core/transforms.h"
#include "grainshape/form/characterise.h"
#ifdef GRAINSHAPE_HAVE_ROUNDNESS // roundness module
#include "grainshape/roundness/curvature_io.h"
#endif
#ifdef GRAINSHAPE_HAVE_ROUGHNESS // roughness module
#include "grainshape/roughness/particle_roughness.h"
#include "roughness_command.h"
#endif

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#ifndef GRAINSHAPE_VERSION
#define GRAINSHAPE_VERSION "unknown"
#endif

namespace grainshape::cli {

const char* version() { return GRAINSHAPE_VERSION; }

std::string with_source(const std::string& source, const std::string& message) {
  if (source.empty() || message.find(source) != std::string::npos) return message;
  return source + ": " + message;
}

bool write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return false;
  out << text;
  out.flush();
  return static_cast<bool>(out);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

namespace {

void report_error(const std::string& message) { std::cerr << "grainshape: " << message << '\n'; }

std::string label(const Particle& p) { return p.name.empty() ? p.source : p.source + " [" + p.name + "]"; }

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

/// The dump never throws on invalid UTF-8 in file or group names: such bytes become U+FFFD.
std::string dump(const Json& j) { return j.dump(2, ' ', false, Json::error_handler_t::replace); }

class InfoReport {
public:
  /// With `characterise`, every particle with a positive enclosed volume is also characterised.
  /// With `roundness` (and the roundness module built), characterised particles also get "curvature"
  /// and "roundness".
  explicit InfoReport(const InfoOptions& options, const CharacteriseOptions* characterise = nullptr,
                      const RoundnessCommandOptions* roundness = nullptr)
      : options_(options), characterise_(characterise), roundness_(roundness) {
    check_options_.self_intersections = options.self_intersections;
    mass_options_.arithmetic = options.exact ? Arithmetic::Exact : Arithmetic::Double;
    mass_options_.density = options.density;
    doc_["grainshape_version"] = version();
    doc_["particles"] = Json::array();
    doc_["errors"] = Json::array();
  }

  void add_file(const std::string& path) {
    LoadedInput input; // images, tetrahedral meshes and point clouds carry a per-particle info entry
    try {
      InputOptions in = options_.input;
      in.drop_isolated_vertices = false; // reported by the checks; add_particle analyses the surface without them
      input = load_input(path, in);
    } catch (const std::exception& e) {
      fail_source(path, with_source(path, e.what()));
      return;
    }
    for (std::size_t i = 0; i < input.particles.size(); ++i) {
      Particle& p = input.particles[i];
      const std::size_t before = doc_["particles"].size();
      if (options_.repair)
        add_repaired(p);
      else
        add_particle(p, nullptr);
      if (i < input.info.size())
        for (std::size_t j = before; j < doc_["particles"].size(); ++j)
          doc_["particles"][j][input.info_key] = input.info[i];
    }
  }

  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] const Json& document() const { return doc_; }

private:
  void fail_source(const std::string& source, const std::string& message) {
    doc_["errors"].push_back(error_json(source, message));
    report_error(message);
    failed_ = true;
  }

  void add_repaired(const Particle& p) {
    RepairResult repaired;
    try {
      repaired = repair(p.mesh, repair_options_);
      if (repaired.meshes.empty())
        throw TopologyError("repair left no component (" + std::to_string(repaired.report.dropped_components) +
                            " dropped as debris)");
    } catch (const std::exception& e) {
      // Report what the unrepaired particle looks like, so that the error can be understood.
      Json entry;
      add_identity(entry, p);
      add_checks(entry, check_mesh(p.mesh, check_options_));
      if (!repaired.report.log.empty() || repaired.report.components > 0)
        entry["repair"] = repair_json(repaired.report);
      fail_particle(entry, p, e.what());
      return;
    }
    const Json report = repair_json(repaired.report);
    const std::size_t n = repaired.meshes.size();
    for (std::size_t k = 0; k < n; ++k) {
      Particle component{p.source, p.name, std::move(repaired.meshes[k])};
      if (n > 1) component.name = (p.name.empty() ? "" : p.name + " ") + "component " + std::to_string(k + 1);
      add_particle(component, &report);
    }
  }

  void add_particle(const Particle& p, const Json* repair_report) {
    Json entry;
    add_identity(entry, p);
    try {
      const MeshCheck check = check_mesh(p.mesh, check_options_);
      add_checks(entry, check);
      // Vertices in no face are counted (isolated_vertices) but are not part of the solid: a stray one
      // would enter the hull, the boxes and the volume's rounding threshold.
      Mesh surface_only;
      if (check.isolated_vertices > 0) {
        surface_only = p.mesh;
        remove_unreferenced(surface_only);
      }
      const Mesh& solid = check.isolated_vertices > 0 ? surface_only : p.mesh;
      std::optional<MassProperties> mp;
      std::optional<ConvexHull> hull;
      std::string form_note;
      const bool strict = options_.strict;
      // A closed, consistently oriented surface wound inward still bounds one solid: that of its reversal
      // (docs/form.md, "Surfaces that bound no solid as given").
      const bool inward = check.is_integrable() && check.signed_volume < 0;
      if (characterise_ && check.finite && check.indices_valid && (check.outward || !strict)) {
        CharacteriseOptions co = *characterise_;
        co.mass = mass_options_;
        co.reorient_inward = co.from_vertices = true;
        std::optional<FormReport> form;
        if (check.is_integrable()) {
          form = characterise(solid, co); // a solid: its errors are the particle's
        } else {
          try {
            form = characterise(solid, co);
          } catch (const std::exception& e) {
            // Too few or coplanar vertices: nothing is defined, which is not an error of the run.
            entry["form_error"] = e.what();
            form_note = std::string(", form not characterised (") + e.what() + ")";
          }
        }
        if (form && form->from_vertices)
          form_note = add_vertex_form(entry, solid, *form);
        else if (form)
          form_note = add_solid_form(entry, p, check, solid, *form, mp, hull);
      } else if (check.is_integrable()) {
        const bool reorient = inward && !strict;
        mp = mass_properties(reorient ? with_faces_reversed(solid) : solid, mass_options_);
        if (reorient) warn_reoriented(p, check);
        entry["reoriented"] = reorient;
        add_mass_properties(entry, *mp);
        hull = convex_hull(solid);
        add_convex_hull(entry, *hull, mp->volume);
        if (characterise_) form_note = ", form not characterised (the enclosed volume is not positive; --strict)";
      }
      if (repair_report) entry["repair"] = *repair_report;
      std::cerr << summary(p, check, mp, hull, repair_report) << form_note << '\n';
      doc_["particles"].push_back(std::move(entry));
    } catch (const std::exception& e) {
      if (repair_report && !entry.contains("repair")) entry["repair"] = *repair_report;
      fail_particle(entry, p, e.what());
    }
  }

  static void warn_reoriented(const Particle& p, const MeshCheck& check) {
    std::cerr << "grainshape: warning: " << label(p) << ": closed surface wound inward (signed volume "
              << number(check.signed_volume)
              << "): measured as the solid it encloses, faces reversed (--strict refuses)\n";
  }

  /// A closed surface's form (reversed first when wound inward): the mass-property keys, the hull, then
  /// characterise's keys, roundness and roughness. Returns the summary-line note.
  std::string add_solid_form(Json& entry, const Particle& p, const MeshCheck& check, const Mesh& solid,
                             const FormReport& form, std::optional<MassProperties>& mp,
                             std::optional<ConvexHull>& hull) {
    if (form.reoriented) warn_reoriented(p, check);
    // Curvature and roughness need the outward normals, so they see the reversed faces too.
    const Mesh reversed = form.reoriented ? with_faces_reversed(solid) : Mesh{};
    const Mesh& oriented = form.reoriented ? reversed : solid;
    mp = form.mass;
    hull = form.hull;
    entry["reoriented"] = form.reoriented;
    add_mass_properties(entry, *mp);
    add_convex_hull(entry, *hull, mp->volume);
    entry["from_vertices"] = false;
    add_characterisation(entry, form);
    std::string note = form_summary(form);
#ifdef GRAINSHAPE_HAVE_ROUNDNESS // roundness module
    if (roundness_ && roundness_->enabled) note += add_roundness(entry, oriented, form);
#endif
#ifdef GRAINSHAPE_HAVE_ROUGHNESS // roughness module
    if (roughness_patch_ > 0) note += add_roughness(entry, oriented);
#endif
    return note;
  }

  /// A surface that bounds no solid: the hull of its vertices and what characterise computed from the
  /// vertices and faces, "skipped" listing the rest (docs/cli.md). Returns the summary-line note.
  std::string add_vertex_form(Json& entry, const Mesh& solid, const FormReport& form) {
    entry["from_vertices"] = true;
    entry["hull_volume"] = form.hull.volume;
    entry["hull_area"] = form.hull.surface_area;
    add_characterisation(entry, form);
    Json skipped = Json::array();
    for (const SkippedQuantity& s : form.skipped) skipped.push_back(Json{{"quantity", s.quantity}, {"reason", s.reason}});
    const std::string reason = form.skipped.empty() ? std::string() : form.skipped.front().reason;
#ifdef GRAINSHAPE_HAVE_ROUNDNESS // roundness module
    if (roundness_ && roundness_->enabled) {
      add_roundness(entry, solid, form);
      skipped.push_back(Json{{"quantity", "roundness"}, {"reason", reason}});
    }
#endif
#ifdef GRAINSHAPE_HAVE_ROUGHNESS // roughness module
    if (roughness_patch_ > 0) skipped.push_back(Json{{"quantity", "roughness"}, {"reason", reason}});
#endif
    entry["skipped"] = std::move(skipped);
    return ", form from the vertices only (hull V=" + number(form.hull.volume) + ")" + form_summary(form);
  }

#ifdef GRAINSHAPE_HAVE_ROUNDNESS // roundness module
  /// "curvature" and "roundness" (docs/cli.md); each failure becomes {"error": ...} in its key. Returns
  /// the summary-line note.
  std::string add_roundness(Json& entry, const Mesh& mesh, const FormReport& form) {
    const RoundnessCommandOptions& ro = *roundness_;
    std::string note;
    std::optional<Curvature> curvature;
    try {
      CurvatureOptions co;
      co.estimator = curvature_estimator_from_string(ro.estimator);
      curvature = compute_curvature(mesh, co);
      entry["curvature"] = curvature_json(summarise(*curvature));
    } catch (const std::exception& e) {
      entry["curvature"] = Json{{"error", e.what()}};
      return ", curvature failed (see the JSON)";
    }
    if (!ro.curvature_out.empty()) {
      // Particle k > 1 of the run goes to FILE_k.ext.
      std::string path = ro.curvature_out;
      if (curvature_files_ > 0) {
        const auto dot = path.find_last_of('.');
        const std::string suffix = "_" + std::to_string(curvature_files_ + 1);
        path = dot == std::string::npos ? path + suffix : path.substr(0, dot) + suffix + path.substr(dot);
      }
      ++curvature_files_;
      try {
        write_curvature(path, mesh, *curvature);
        entry["curvature"]["file"] = path;
      } catch (const std::exception& e) {
        entry["curvature"]["file_error"] = e.what();
        report_error(e.what()); // a requested output that could not be written fails the run
        failed_ = true;
      }
    }
    Json r;
    // Wadell and Wentworth roundness and the corners are measured against the maximal inscribed sphere
    // (roundness.h: Wadell 1932, Angelidakis 2021 ch. 2), and so is the Kong-Fonseca angularity: they use
    // characterise's sphere, never a second computation of it, and are skipped without it.
    std::string skipped;
    if (form.from_vertices)
      skipped = "roundness and angularity need the inscribed sphere and the enclosed solid; " +
                (form.skipped.empty() ? std::string("the surface bounds no solid") : form.skipped.front().reason);
    else if (!form.inscribed_sphere)
      skipped = "Wadell and Wentworth roundness, the corners and the Kong-Fonseca angularity are measured against "
                "the maximal inscribed sphere, which --no-inscribed-sphere skipped";
    if (!skipped.empty()) {
      r["skipped"] = skipped;
      note += ", roundness skipped";
    } else if (!form.inscribed_sphere->ok()) {
      r["error"] = "the maximal inscribed sphere failed: " + form.inscribed_sphere->error;
      note += ", roundness failed (see the JSON)";
    } else {
      try {
        RoundnessOptions opt;
        opt.inscribed_radius = form.inscribed_sphere->value->sphere.radius;
        const Roundness round = roundness(mesh, *curvature, opt);
        r = roundness_json(round);
        r["angularity_kong_fonseca"] =
            kong_fonseca_angularity(mesh, *curvature, round.inscribed_radius, opt.corner_tolerance);
        note += ", roundness " + number(round.wadell) + " (Wadell)";
      } catch (const std::exception& e) {
        r["error"] = e.what();
        note += ", roundness failed (see the JSON)";
      }
    }
    if (form.from_vertices) { // the ellipsoid overlap is a volume: it needs the solid too
      entry["roundness"] = std::move(r);
      return note;
    }
    try {
      HarknessZervosOptions ho;
      ho.ellipsoid.method = ellipsoid_method_from_string(ro.angularity_ellipsoid);
      const HarknessZervosAngularity h = harkness_zervos_angularity(mesh, ho);
      r["angularity_harkness_zervos"] = h.angularity;
      r["harkness_zervos"] = harkness_zervos_json(h);
    } catch (const std::exception& e) {
      r["angularity_harkness_zervos"] = nullptr;
      r["harkness_zervos"] = Json{{"error", e.what()}};
    }
    entry["roundness"] = std::move(r);
    return note;
  }
#endif

  void fail_particle(Json& entry, const Particle& p, const std::string& what) {
    const std::string message = with_source(label(p), what);
    entry["error"] = message;
    doc_["particles"].push_back(std::move(entry));
    fail_source(p.source, message);
  }

  /// ", sphericity 0.806, min_volume: angelidakis compact, zingg spheroid" plus the failed methods.
  static std::string form_summary(const FormReport& f) {
    std::ostringstream s;
    if (!f.from_vertices) s << ", sphericity " << number(f.sphericity_wadell);
    std::vector<std::string> failed;
    for (const ObbResult& b : f.obbs)
      if (!b.ok()) failed.push_back("obb " + to_string(b.method));
    for (const EllipsoidResult& e : f.ellipsoids)
      if (!e.ok()) failed.push_back("ellipsoid " + to_string(e.method));
    if (f.bounding_sphere && !f.bounding_sphere->ok()) failed.emplace_back("bounding sphere");
    if (f.inscribed_sphere && !f.inscribed_sphere->ok()) failed.emplace_back("inscribed sphere");
    if (f.orientation_tensor && !f.orientation_tensor->ok()) failed.emplace_back("orientation tensor");
    for (const FormSourceResult& r : f.forms)
      if (r.ok()) {
        s << ", " << r.name << ": " << to_string(r.value->angelidakis.shape_class) << " (Angelidakis), "
          << to_string(r.value->zingg.shape_class) << " (Zingg), " << to_string(r.value->sneed_folk_class)
          << " (Sneed & Folk)";
        break;
      }
    if (!failed.empty()) {
      s << " (failed: ";
      for (std::size_t i = 0; i < failed.size(); ++i) s << (i ? ", " : "") << failed[i];
      s << "; see the JSON)";
    }
    return s.str();
  }

  static std::string summary(const Particle& p, const MeshCheck& c, const std::optional<MassProperties>& mp,
                             const std::optional<ConvexHull>& hull, const Json* repair_report) {
    std::ostringstream s;
    s << label(p) << ": " << c.vertices << " V, " << c.faces << " F, "
      << (c.closed ? "closed" : c.boundary_edges > 0 ? "open" : "not closed");
    if (c.genus >= 0) s << ", genus " << c.genus;
    if (mp && hull) {
      s << ", V=" << number(mp->volume) << " A=" << number(mp->surface_area) << " convexity "
        << number(mp->volume / hull->volume);
      if (!c.is_valid_solid()) {
        const auto problems = solid_problems(c);
        s << " (warning: ";
        for (std::size_t i = 0; i < problems.size(); ++i) s << (i ? "; " : "") << problems[i];
        s << ")";
      }
    } else {
      const auto problems = solid_problems(c);
      s << ", not a valid solid (";
      for (std::size_t i = 0; i < problems.size(); ++i) s << (i ? "; " : "") << problems[i];
      s << "): mass properties skipped";
      if (!repair_report) s << " (try --repair)";
    }
    if (c.isolated_vertices > 0 && mp)
      s << " (" << c.isolated_vertices << (c.isolated_vertices == 1 ? " isolated vertex" : " isolated vertices")
        << " ignored)";
    if (repair_report && !(*repair_report)["log"].empty()) {
      const std::size_t steps = (*repair_report)["log"].size();
      s << ", repaired (" << steps << (steps == 1 ? " step)" : " steps)");
    }
    return s.str();
  }

#ifdef GRAINSHAPE_HAVE_ROUGHNESS // roughness module
public:
  /// Characterised particles also get "roughness": particle_roughness over tiles of radius `patch`.
  void set_roughness(double patch, double cutoff) {
    roughness_patch_ = patch;
    roughness_cutoff_ = cutoff > 0 ? cutoff : patch;
  }

private:
  /// "roughness" (docs/cli.md): the area-weighted patch parameters; a failure becomes {"error": ...}.
  std::string add_roughness(Json& entry, const Mesh& mesh) {
    try {
      roughness::ParticleRoughnessOptions ro;
      ro.cutoff = roughness_cutoff_;
      ro.patch_radius = roughness_patch_;
      const roughness::ParticleRoughness r = roughness::particle_roughness(mesh, ro);
      const roughness::PatchRoughness& a = r.area_weighted;
      entry["roughness"] = Json{{"lambda_c", roughness_cutoff_}, {"patch_radius", roughness_patch_},
                                {"patches", r.patches.size()}, {"Sa", a.Sa}, {"Sq", a.Sq}, {"Ssk", a.Ssk},
                                {"Sku", a.Sku}, {"Sp", a.Sp}, {"Sv", a.Sv}, {"Sz", a.Sz}, {"Sdq", a.Sdq},
                                {"Sdr", a.Sdr}};
      return ", roughness Sq " + number(a.Sq);
    } catch (const std::exception& e) {
      entry["roughness"] = Json{{"error", e.what()}};
      return ", roughness failed";
    }
  }
  double roughness_patch_ = 0, roughness_cutoff_ = 0;
#endif

  const InfoOptions& options_;
  const CharacteriseOptions* characterise_;
  const RoundnessCommandOptions* roundness_;
  int curvature_files_ = 0;
  CheckOptions check_options_;
  MassPropertiesOptions mass_options_;
  RepairOptions repair_options_;
  Json doc_;
  bool failed_ = false;
};



/// stdout when path is empty. False (and the error reported) when it could not be written.
bool write_json(const Json& doc, const std::string& path) {
  const std::string text = dump(doc) + '\n';
  if (path.empty()) {
    std::cout << text << std::flush;
    if (!std::cout) {
      report_error("cannot write the JSON report to stdout");
      return false;
    }
  } else if (!write_text(path, text)) {
    report_error(path + ": cannot write the JSON report: " + std::strerror(errno));
    return false;
  }
  return true;
}

// ------------------------------------------------------------------------------------- CSV output

struct CsvColumn {
  std::string name;
  Json::json_pointer pointer; ///< where the value is in a particle's JSON object
};


std::string csv_cell(const Json& particle, const Json::json_pointer& at) {
  if (!particle.contains(at)) return {};
  const Json& v = particle.at(at);
  if (v.is_string()) return csv_field(v.get<std::string>());
  if (v.is_null()) return {};
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

/// The columns follow from the options alone, so every row of one run has the same columns in the same
/// order: identity and checks, mass properties, each box, each ellipsoid, the spheres, the orientation
/// tensor, then every index of each dimension source, and the particle's error.
std::vector<CsvColumn> csv_columns(const CharacteriseOptions& o, bool roundness) {
  std::vector<CsvColumn> cols;
  auto add = [&](const std::string& name, const std::string& pointer) {
    cols.push_back({name, Json::json_pointer(pointer)});
  };
  for (const char* k : {"source", "name", "vertices", "faces", "valid_solid", "reoriented", "from_vertices",
                        "volume", "surface_area", "hull_volume", "convexity", "sphericity_wadell"})
    add(k, std::string("/") + k);
  std::vector<ObbMethod> boxes;
  std::vector<EllipsoidMethod> ellipsoids;
  for (const ObbMethod m : o.obb_methods)
    if (std::find(boxes.begin(), boxes.end(), m) == boxes.end()) boxes.push_back(m);
  for (const EllipsoidMethod m : o.ellipsoid_methods)
    if (std::find(ellipsoids.begin(), ellipsoids.end(), m) == ellipsoids.end()) ellipsoids.push_back(m);
  for (const DimensionSource& d : o.dimension_sources) {
    if (d.kind == DimensionSource::Kind::Box && std::find(boxes.begin(), boxes.end(), d.box) == boxes.end())
      boxes.push_back(d.box);
    if (d.kind == DimensionSource::Kind::Ellipsoid &&
        std::find(ellipsoids.begin(), ellipsoids.end(), d.ellipsoid) == ellipsoids.end())
      ellipsoids.push_back(d.ellipsoid);
  }
  const char* sil[] = {"S", "I", "L"};
  for (const ObbMethod m : boxes) {
    const std::string base = "obb." + to_string(m), ptr = "/obb/" + to_string(m);
    for (int i = 0; i < 3; ++i) add(base + "." + sil[i], ptr + "/dimensions/" + std::to_string(i));
    add(base + ".volume", ptr + "/volume");
    if (m == ObbMethod::MinVolume || m == ObbMethod::MinArea || m == ObbMethod::MinEdgeSum)
      add(base + ".optimality_gap", ptr + "/optimality_gap");
    add(base + ".error", ptr + "/error");
  }
  for (const EllipsoidMethod m : ellipsoids) {
    const std::string base = "ellipsoid." + to_string(m), ptr = "/ellipsoid/" + to_string(m);
    for (int i = 0; i < 3; ++i) add(base + "." + sil[i], ptr + "/dimensions/" + std::to_string(i));
    add(base + ".residual", ptr + "/residual");
    add(base + ".error", ptr + "/error");
  }
  if (o.bounding_sphere) {
    add("bounding_sphere.radius", "/bounding_sphere/radius");
    add("bounding_sphere.error", "/bounding_sphere/error");
  }
  if (o.inscribed_sphere) {
    add("inscribed_sphere.radius", "/inscribed_sphere/radius");
    add("inscribed_sphere.method", "/inscribed_sphere/method");
    add("inscribed_sphere.error", "/inscribed_sphere/error");
  }
  if (o.orientation_tensor) {
    for (int i = 0; i < 3; ++i)
      add("orientation_tensor.f" + std::to_string(i + 1), "/orientation_tensor/eigenvalues/" + std::to_string(i));
    for (const char* k : {"compactness", "flatness", "elongation"})
      add(std::string("orientation_tensor.") + k, std::string("/orientation_tensor/") + k);
    add("orientation_tensor.error", "/orientation_tensor/error");
  }
  for (const DimensionSource& d : o.dimension_sources) {
    const std::string name = to_string(d);
    const std::string base = "form." + name, ptr = "/form/" + name;
    for (const char* k : {"zingg/flatness", "zingg/elongation", "zingg/class", "kong_fonseca/flatness",
                          "kong_fonseca/elongation", "potticary/flatness", "potticary/elongation",
                          "potticary/compactness", "angelidakis/flatness", "angelidakis/elongation",
                          "angelidakis/compactness", "angelidakis/class", "krumbein_sphericity",
                          "max_projection_sphericity", "effective_form", "sneed_folk_class", "error"}) {
      std::string dotted = k;
      std::replace(dotted.begin(), dotted.end(), '/', '.');
      add(base + "." + dotted, ptr + "/" + k);
    }
  }
  if (roundness) {
    for (const char* k : {"estimator", "mean_H", "mean_K", "total_K", "max_k1", "min_k2", "error"})
      add(std::string("curvature.") + k, std::string("/curvature/") + k);
    for (const char* k : {"inscribed_radius", "wadell", "wentworth", "corners", "angularity_kong_fonseca",
                          "angularity_harkness_zervos", "skipped", "error"})
      add(std::string("roundness.") + k, std::string("/roundness/") + k);
  }
  add("error", "/error");
  return cols;
}

std::string csv_text(const Json& doc, const std::vector<CsvColumn>& cols) {
  std::string out;
  for (std::size_t c = 0; c < cols.size(); ++c) out += (c ? "," : "") + csv_field(cols[c].name);
  out += "\n";
  for (const Json& p : doc["particles"]) {
    for (std::size_t c = 0; c < cols.size(); ++c) out += (c ? "," : "") + csv_cell(p, cols[c].pointer);
    out += "\n";
  }
  return out;
}

/// Splits "a,b" items (CLI11 already splits on the delimiter; this also accepts "all").
template <class Method>
bool parse_methods(const std::vector<std::string>& names, const char* option, Method (*from_string)(const std::string&),
                   const std::vector<Method>& all, std::vector<Method>& out) {
  for (const std::string& n : names) {
    if (n == "all") {
      out.insert(out.end(), all.begin(), all.end());
      continue;
    }
    try {
      out.push_back(from_string(n));
    } catch (const std::exception& e) {
      report_error(std::string(option) + ": " + e.what());
      return false;
    }
  }
  return true;
}

} // namespace

int run_info(const InfoOptions& options) {
  InfoReport report(options);
  for (const std::string& path : options.files) report.add_file(path);
  if (!write_json(report.document(), options.json_path)) return exit_input;
  return report.failed() ? exit_input : exit_success;
}

int run_characterise(const CharacteriseCommandOptions& options) {
  CharacteriseOptions co;
  co.obb_methods.clear();
  co.dimension_sources.clear();
  co.bounding_sphere = options.bounding_sphere;
  co.inscribed_sphere = options.inscribed_sphere;
  co.orientation_tensor = options.orientation_tensor;
  co.obb.work_budget = options.obb_work_budget;
  co.obb.relative_tolerance = options.obb_tolerance;
  const std::vector<ObbMethod> all_boxes = {ObbMethod::Aabb,      ObbMethod::Pca,     ObbMethod::Inertia,
                                            ObbMethod::Cgal,      ObbMethod::MinVolume, ObbMethod::MinArea,
                                            ObbMethod::MinEdgeSum};
  const std::vector<EllipsoidMethod> all_ellipsoids = {EllipsoidMethod::Lsq, EllipsoidMethod::Inertia,
                                                       EllipsoidMethod::Mvee};
  if (!parse_methods(options.obb_methods, "--obb", &obb_method_from_string, all_boxes, co.obb_methods) ||
      !parse_methods(options.ellipsoid_methods, "--ellipsoid", &ellipsoid_method_from_string, all_ellipsoids,
                     co.ellipsoid_methods))
    return exit_usage;
  for (const std::string& d : options.dims.empty() ? std::vector<std::string>{"min_volume"} : options.dims) {
    try {
      co.dimension_sources.push_back(dimension_source_from_string(d));
    } catch (const std::exception& e) {
      report_error(std::string("--dims: ") + e.what());
      return exit_usage;
    }
  }

  InfoReport report(options.info, &co, &options.roundness);
#ifdef GRAINSHAPE_HAVE_ROUGHNESS // roughness module
  report.set_roughness(options.roughness_patch, options.roughness_cutoff);
#endif
  for (const std::string& path : options.info.files) report.add_file(path);
  bool ok = write_json(report.document(), options.info.json_path);
  if (!options.csv_path.empty() && !write_text(options.csv_path, csv_text(report.document(), csv_columns(co, options.roundness.enabled)))) {
    report_error(options.csv_path + ": cannot write the CSV table: " + std::strerror(errno));
    ok = false;
  }
  if (!ok) return exit_input;
  return report.failed() ? exit_input : exit_success;
}

namespace {
/// STL and the assimp formats hold 32-bit floats: a mesh far from the origin for its size (a scan in
/// survey coordinates) loses its shape silently. Warn when rounding moves a vertex by more than 1e-6 of
/// the bounding-box diagonal (float's own resolution near the origin is ~6e-8 of the coordinates).
void warn_float_rounding(const std::string& path, const Mesh& mesh) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext.empty() || mesh.V.rows() == 0) return;
  ext = ext.substr(1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::vector<FileFormat> formats = supported_formats();
  const auto f = std::find_if(formats.begin(), formats.end(), [&](const FileFormat& x) { return x.extension == ext; });
  if (f == formats.end() || f->double_precision) return;
  double moved = 0;
  for (Eigen::Index i = 0; i < mesh.V.size(); ++i) {
    const double x = mesh.V.data()[i];
    moved = std::max(moved, std::abs(static_cast<double>(static_cast<float>(x)) - x));
  }
  const double diag = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
  if (!(moved > 1e-6 * diag)) return;
  std::cerr << "grainshape: warning: " << path << ": 32-bit float coordinates move vertices by up to " << number(moved)
            << " (" << number(diag > 0 ? moved / diag : 0) << " of the bounding-box diagonal): the mesh lies far "
            << "from the origin for its size; write .ply, .obj or .off (doubles) or move it first\n";
}
} // namespace

int run_convert(const ConvertOptions& options) {
#ifdef GRAINSHAPE_HAVE_ROUGHNESS // roughness module: height data to X3P
  if (is_height_data(options.input) || !options.channel.empty()) {
    std::string ext = std::filesystem::path(options.output).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".x3p") {
      report_error(with_source(options.input, "height data converts to X3P only: name the output <name>.x3p"));
      return exit_usage;
    }
    return run_convert_surface(options.input, options.output, options.channel);
  }
#endif
  if (input_kind(options.input) != InputKind::Mesh) return run_convert_particles(options);
  Mesh mesh;
  std::string note;
  try {
    if (options.repair) {
      std::vector<Mesh> pieces;
      int changes = 0;
      std::vector<std::string> warnings;
      ReadOptions read_options;
      read_options.warnings = &warnings;
      const ParticleSet particles = read_particles(options.input, read_options);
      print_read_warnings(warnings);
      for (const Particle& p : particles) {
        RepairResult r = repair(p.mesh);
        changes += static_cast<int>(r.report.log.size());
        for (Mesh& m : r.meshes) pieces.push_back(std::move(m));
      }
      if (pieces.empty()) throw TopologyError("repair left no component to write");
      mesh = combine(pieces);
      note = ", " + std::to_string(pieces.size()) + " component" + (pieces.size() == 1 ? "" : "s") +
             " after repair (" + std::to_string(changes) + " repair steps)";
    } else {
      std::vector<std::string> warnings;
      ReadOptions read_options;
      read_options.keep_normals = true;
      read_options.warnings = &warnings;
      mesh = read_mesh(options.input, read_options);
      print_read_warnings(warnings);
    }
  } catch (const std::exception& e) {
    report_error(with_source(options.input, e.what()));
    return exit_input;
  }
  try {
    WriteOptions write_options;
    write_options.encoding = options.encoding;
    write_mesh(options.output, mesh, write_options);
  } catch (const std::exception& e) {
    report_error(with_source(options.output, e.what()));
    return exit_input;
  }
  std::cerr << options.input << " -> " << options.output << ": " << mesh.num_vertices() << " V, "
            << mesh.num_faces() << " F" << note << '\n';
  warn_float_rounding(options.output, mesh);
  return exit_success;
}

int run_formats() {
  const std::vector<FileFormat> formats = supported_formats();
  const std::vector<std::string> header = {"extension", "read", "write", "double", "backend", "description"};
  std::vector<std::vector<std::string>> rows;
  auto yes_no = [](bool b) { return std::string(b ? "yes" : "no"); };
  for (const FileFormat& f : formats)
    rows.push_back({f.extension, yes_no(f.readable), yes_no(f.writable), yes_no(f.double_precision), f.backend,
                    f.description});
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& r : rows) width[c] = std::max(width[c], r[c].size());
  }
  auto print = [&](const std::vector<std::string>& r) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) {
      line += r[c];
      if (c + 1 < r.size()) line += std::string(width[c] - r[c].size() + 2, ' ');
    }
    std::cout << line << '\n';
  };
  print(header);
  for (const auto& r : rows) print(r);
  std::cout << std::flush;
#ifdef GRAINSHAPE_HAVE_ROUGHNESS // roughness module
  print_surface_formats();
#endif
  return exit_success;
}

} // namespace grainshape::cli
