// `grainshape info` and `grainshape characterise`: the particle pipeline of the library (analysis module)
// run over every input, rendered as JSON, CSV, summary lines and curvature files (docs/cli.md).
#include "commands.h"

#include "inputs.h"
#include "sample_run.h"

#include "grainshape/core/checks.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/repair.h"
#include "grainshape/analysis/analyse_particle.h"
#include "grainshape/analysis/analyse_sample.h"
#include "grainshape/analysis/particle_json.h"
#include "grainshape/form/characterise.h"
#include "grainshape/roundness/curvature_io.h"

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

namespace grainshape::cli {

using Json = nlohmann::ordered_json;

namespace {

/// The dump never throws on invalid UTF-8 in file or group names: such bytes become U+FFFD.
std::string dump(const Json& j) { return j.dump(2, ' ', false, Json::error_handler_t::replace); }

/// Runs the library's particle pipeline (analysis/analyse_particle.h) on every particle of every input
/// and renders the results: the JSON document (docs/cli.md), one summary line per particle on stderr,
/// warnings, and the per-vertex curvature files.
class InfoReport {
public:
  /// With `characterise`, every particle with a positive enclosed volume is also characterised.
  /// With `roundness`, characterised particles also get "curvature" and "roundness".
  explicit InfoReport(const InfoOptions& options, const CharacteriseOptions* characterise = nullptr,
                      const RoundnessCommandOptions* roundness = nullptr)
      : options_(options), roundness_(roundness) {
    analysis_.check.self_intersections = options.self_intersections;
    analysis_.mass.arithmetic = options.exact ? Arithmetic::Exact : Arithmetic::Double;
    analysis_.mass.density = options.density;
    analysis_.strict = options.strict;
    if (characterise) analysis_.form = *characterise;
    analysis_.roundness.enabled = characterise && roundness && roundness->enabled;
    if (analysis_.roundness.enabled) {
      analysis_.roundness.curvature.estimator = curvature_estimator_from_string(roundness->estimator);
      analysis_.roundness.angularity.ellipsoid.method = ellipsoid_method_from_string(roundness->angularity_ellipsoid);
      analysis_.keep_surface = !roundness->curvature_out.empty();
    }
    doc_["grainshape_version"] = version();
    doc_["particles"] = Json::array();
    doc_["errors"] = Json::array();
  }

  /// Characterised particles also get "roughness": particle_roughness over tiles of radius `patch`.
  void set_roughness(double patch, double cutoff) {
    if (!(patch > 0)) return;
    roughness::ParticleRoughnessOptions ro;
    ro.patch_radius = patch;
    ro.cutoff = cutoff > 0 ? cutoff : patch;
    analysis_.roughness = ro;
  }

  /// --jsonl / --resume, --jobs, --quiet / --verbose and the progress bar (sample_run.h).
  void start_run() {
    if (!options_.jsonl_path.empty()) log_.emplace(options_.jsonl_path, options_.resume);
    progress_.emplace(!options_.quiet);
  }

  void add_file(const std::string& path) {
    // A source that failed to load in an earlier run is restored, not read again.
    const std::string source_key = JsonlLog::key_string(path, "", "");
    if (log_)
      if (const auto* records = log_->done(source_key)) {
        for (const Json& r : *records) {
          doc_["errors"].push_back(Json{{"source", path}, {"message", r.value("source_error", "")}});
          failed_ = true;
          ++unread_;
        }
        return;
      }
    LoadedInput input; // images, tetrahedral meshes and point clouds carry a per-particle info entry
    try {
      InputOptions in = options_.input;
      in.drop_isolated_vertices = false; // reported by the checks; the pipeline analyses the surface without them
      input = load_input(path, in);
    } catch (const std::exception& e) {
      const std::string message = with_source(path, e.what());
      if (log_) log_->append(Json{{"source", path}, {"name", ""}, {"hash", ""}}, {Json{{"source_error", message}}});
      progress_->clear();
      fail_source(path, message);
      ++unread_;
      return;
    }
    const std::size_t n = input.particles.size();
    // Per-particle lines for a few particles, or with --verbose; otherwise the bar and one summary line.
    lines_ = !options_.quiet && (options_.verbose || (n <= few_ && options_.files.size() <= few_));
    if (!lines_) suppressed_ = true;
    progress_->add_total(n);
    std::vector<Json> keys(n);
    for (std::size_t i = 0; i < n; ++i)
      keys[i] = Json{{"source", input.particles[i].source}, {"name", input.particles[i].name},
                     {"hash", geometry_hash(input.particles[i].mesh)}};
    std::vector<std::vector<Json>> entries(n);
    SampleRunOptions run;
    run.jobs = options_.jobs;
    run.repair = options_.repair;
    if (log_)
      run.skip = [&](std::size_t i) {
        const auto* records = log_->done(JsonlLog::key_string(keys[i]["source"], keys[i]["name"], keys[i]["hash"]));
        if (!records) return false;
        entries[i] = *records;
        progress_->tick(path);
        return true;
      };
    analyse_sample(input.particles, analysis_, run, [&](std::size_t i, std::vector<ParticleAnalysis>&& results) {
      for (ParticleAnalysis& a : results) {
        Json entry = render(a);
        if (i < input.info.size()) entry[input.info_key] = input.info[i];
        entries[i].push_back(std::move(entry));
      }
      if (log_) log_->append(keys[i], entries[i]);
      progress_->tick(path);
    });
    // In input order, restored and new alike, so a resumed run's report equals an uninterrupted one's.
    for (std::vector<Json>& list : entries)
      for (Json& entry : list) {
        ++particles_;
        if (entry.contains("error")) {
          doc_["errors"].push_back(Json{{"source", entry["source"]}, {"message", entry["error"]}});
          failed_ = true;
          ++failures_;
        }
        doc_["particles"].push_back(std::move(entry));
      }
  }

  /// The one summary line of a run whose per-particle lines were not shown.
  void finish_run(const char* verb) {
    if (!progress_) return;
    progress_->clear();
    if (options_.quiet || !suppressed_) return;
    std::ostringstream s;
    s << "grainshape: " << verb << ' ' << particles_ << (particles_ == 1 ? " particle" : " particles") << " from "
      << options_.files.size() << (options_.files.size() == 1 ? " input" : " inputs") << " in "
      << number(progress_->elapsed()) << " s";
    if (log_ && log_->resumed() > 0) s << " (" << log_->resumed() << " resumed from " << options_.jsonl_path << ")";
    s << ": " << (particles_ - failures_) << " ok, " << failures_ << " failed";
    if (unread_ > 0) s << "; " << unread_ << (unread_ == 1 ? " input" : " inputs") << " could not be read";
    s << '\n';
    std::cerr << s.str();
  }

  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] const Json& document() const { return doc_; }

private:
  void fail_source(const std::string& source, const std::string& message) {
    doc_["errors"].push_back(Json{{"source", source}, {"message", message}});
    report_error(message);
    failed_ = true;
  }

  /// One particle's JSON object (particle_json.h); prints its warning, summary line or error, and writes
  /// its curvature file.
  Json render(const ParticleAnalysis& a) {
    const std::string message = a.ok() ? std::string() : with_source(a.label(), a.error);
    Json entry = Json::parse(particle_json(a, analysis_, message));
    if (a.check && a.reoriented && (a.mass || a.form)) {
      progress_->clear();
      warn_reoriented(a);
    }
    std::string note;
    if (a.form && a.form->from_vertices) {
      note = ", form from the vertices only (hull V=" + number(a.form->hull.volume) + ")" + form_summary(*a.form);
      if (a.roundness) write_curvature_file(entry, a);
    } else if (a.form) {
      note = form_summary(*a.form);
      if (a.roundness) note += roundness_note(entry, a);
      if (a.roughness)
        note += a.roughness->ok() ? ", roughness Sq " + number(a.roughness->value->area_weighted.Sq) : ", roughness failed";
    } else if (!a.form_error.empty()) {
      note = ", form not characterised (" + a.form_error + ")";
    } else if (a.mass && analysis_.form) {
      note = ", form not characterised (the enclosed volume is not positive; --strict)";
    }
    if (!a.ok()) {
      progress_->clear();
      report_error(message);
    } else if (lines_) {
      std::cerr << summary(a) << note << '\n';
    }
    return entry;
  }

  static void warn_reoriented(const ParticleAnalysis& a) {
    std::cerr << "grainshape: warning: " << a.label() << ": closed surface wound inward (signed volume "
              << number(a.check->signed_volume)
              << "): measured as the solid it encloses, faces reversed (--strict refuses)\n";
  }

  /// The summary-line note of "curvature" and "roundness"; writes the curvature file first.
  std::string roundness_note(Json& entry, const ParticleAnalysis& a) {
    const RoundnessAnalysis& ra = *a.roundness;
    if (!ra.curvature.ok()) return ", curvature failed (see the JSON)";
    write_curvature_file(entry, a);
    if (!ra.skipped.empty()) return ", roundness skipped";
    if (!ra.roundness->ok()) return ", roundness failed (see the JSON)";
    return ", roundness " + number(ra.roundness->value->wadell) + " (Wadell)";
  }

  /// --curvature-out: particle k > 1 of the run goes to FILE_k.ext; "file" or "file_error" in "curvature".
  void write_curvature_file(Json& entry, const ParticleAnalysis& a) {
    if (roundness_->curvature_out.empty() || !a.roundness->curvature.ok()) return;
    std::string path = roundness_->curvature_out;
    if (curvature_files_ > 0) {
      const auto dot = path.find_last_of('.');
      const std::string suffix = "_" + std::to_string(curvature_files_ + 1);
      path = dot == std::string::npos ? path + suffix : path.substr(0, dot) + suffix + path.substr(dot);
    }
    ++curvature_files_;
    try {
      write_curvature(path, a.surface, *a.roundness->curvature.value);
      entry["curvature"]["file"] = path;
    } catch (const std::exception& e) {
      entry["curvature"]["file_error"] = e.what();
      progress_->clear();
      report_error(e.what()); // a requested output that could not be written fails the run
      failed_ = true;
    }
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

  static std::string summary(const ParticleAnalysis& a) {
    const MeshCheck& c = *a.check;
    const MassProperties* mp = a.form && !a.form->from_vertices ? &a.form->mass : a.mass ? &*a.mass : nullptr;
    std::ostringstream s;
    s << a.label() << ": " << c.vertices << " V, " << c.faces << " F, "
      << (c.closed ? "closed" : c.boundary_edges > 0 ? "open" : "not closed");
    if (c.genus >= 0) s << ", genus " << c.genus;
    if (mp && a.hull) {
      s << ", V=" << number(mp->volume) << " A=" << number(mp->surface_area) << " convexity "
        << number(mp->volume / a.hull->volume);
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
      if (!a.repair) s << " (try --repair)";
    }
    if (c.isolated_vertices > 0 && mp)
      s << " (" << c.isolated_vertices << (c.isolated_vertices == 1 ? " isolated vertex" : " isolated vertices")
        << " ignored)";
    if (a.repair && !a.repair->log.empty()) {
      const std::size_t steps = a.repair->log.size();
      s << ", repaired (" << steps << (steps == 1 ? " step)" : " steps)");
    }
    return s.str();
  }

  const InfoOptions& options_;
  const RoundnessCommandOptions* roundness_;
  ParticleAnalysisOptions analysis_;
  static constexpr std::size_t few_ = 20; ///< up to this many particles (and inputs), a line per particle
  std::optional<JsonlLog> log_;
  std::optional<Progress> progress_;
  bool lines_ = true, suppressed_ = false;
  std::size_t particles_ = 0, failures_ = 0, unread_ = 0; ///< particles, failed particles, unreadable inputs
  int curvature_files_ = 0;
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
  } else if (!write_text_atomic(path, text)) {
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
    add("inscribed_sphere.upper_bound", "/inscribed_sphere/upper_bound");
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

/// The particles of every input through `report` (JSONL log, jobs, progress); false when the run could
/// not start or its log could not be written (reported).
bool run_all(InfoReport& report, const InfoOptions& options, const char* verb) {
  try {
    report.start_run();
    for (const std::string& path : options.files) report.add_file(path);
  } catch (const IOError& e) {
    report_error(e.what());
    return false;
  }
  report.finish_run(verb);
  return true;
}

/// --resume needs --jsonl.
bool check_run_options(const InfoOptions& options) {
  if (options.resume && options.jsonl_path.empty()) {
    report_error("--resume needs --jsonl PATH (the log of the run to resume)");
    return false;
  }
  return true;
}

int run_info(const InfoOptions& options) {
  if (!check_run_options(options)) return exit_usage;
  InfoReport report(options);
  if (!run_all(report, options, "checked")) return exit_input;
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

  if (!check_run_options(options.info)) return exit_usage;
  InfoReport report(options.info, &co, &options.roundness);
  report.set_roughness(options.roughness_patch, options.roughness_cutoff);
  if (!run_all(report, options.info, "characterised")) return exit_input;
  bool ok = write_json(report.document(), options.info.json_path);
  if (!options.csv_path.empty() && !write_text_atomic(options.csv_path, csv_text(report.document(), csv_columns(co, options.roundness.enabled)))) {
    report_error(options.csv_path + ": cannot write the CSV table: " + std::strerror(errno));
    ok = false;
  }
  if (!ok) return exit_input;
  return report.failed() ? exit_input : exit_success;
}

} // namespace grainshape::cli
