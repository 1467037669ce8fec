#include "report_command.h"

#include "commands.h"
#include "inputs.h"
#include "report_html.h"
#include "sample_plots.h"
#include "sample_run.h"
#include "svg_chart.h"

#include "grainshape/analysis/sample_statistics.h"
#include "grainshape/fidelity/decimate.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace grainshape::cli {

namespace {

using Json = nlohmann::ordered_json;

struct Series {
  std::string name, source;
  std::vector<Json> particles; ///< without errors
  std::size_t errors = 0;
  bool clumps = false; ///< `grainshape clump` results: not a series, the clumps of the other series' particles
};

/// Subtrees that hold no per-particle index (positions, frames, tensors, provenance, lists).
bool skipped_key(const std::string& k) {
  static const char* const skip[] = {"bbox", "centroid", "inertia_tensor", "principal_inertia", "principal_axes",
                                     "repair", "image", "tet_mesh", "point_cloud", "corner_list", "center", "axes",
                                     "eigenvectors", "skipped", "key", "H", "K", "k1", "k2"};
  for (const char* s : skip)
    if (k == s) return true;
  return false;
}

/// Every finite number of a particle's JSON by dotted path (arrays are left out except [S, I, L]).
void flatten(const Json& j, const std::string& prefix, std::map<std::string, double>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (skipped_key(it.key())) continue;
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    const Json& v = it.value();
    if (v.is_object()) {
      flatten(v, path, out);
    } else if (v.is_number() && !v.is_boolean()) {
      out[path] = v.get<double>();
    } else if (it.key() == "dimensions" && v.is_array() && v.size() == 3) {
      out[path + ".S"] = v[0].get<double>();
      out[path + ".I"] = v[1].get<double>();
      out[path + ".L"] = v[2].get<double>();
    }
  }
}

/// Check counts, flags and bookkeeping that are not shape indices.
bool index_path(const std::string& p) {
  static const char* const not_indices[] = {"vertices", "faces", "edges", "components", "genus", "euler_characteristic",
                                            "boundary_edges", "non_manifold_edges", "non_manifold_vertices",
                                            "inconsistent_edges", "isolated_vertices", "degenerate_faces",
                                            "duplicate_vertices", "duplicate_faces", "self_intersections"};
  for (const char* s : not_indices)
    if (p == s) return false;
  return p.find(".iterations") == std::string::npos && p.find("corners") != 0;
}

Series read_series(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the results");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Series s;
  s.source = path;
  s.name = std::filesystem::path(path).stem().string();
  auto add = [&](Json p) {
    if (p.contains("source_error")) {
      ++s.errors;
      return;
    }
    p.erase("key");
    if (p.contains("error")) {
      ++s.errors;
      return;
    }
    s.particles.push_back(std::move(p));
  };
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  Json doc;
  bool whole = false;
  try {
    doc = Json::parse(text);
    whole = doc.is_object() && doc.contains("particles");
  } catch (const std::exception&) {
  }
  if (whole) {
    for (const Json& p : doc["particles"]) add(p);
  } else if (doc.is_object() && doc.contains("clump") && doc.contains("file")) { // `clump --json` of one particle
    doc.erase("grainshape_version");
    add(doc);
  } else if (first != std::string::npos && text[first] == '{') { // JSONL: one record per line
    std::istringstream lines(text);
    std::string line;
    std::size_t number = 0;
    while (std::getline(lines, line)) {
      ++number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        add(Json::parse(line));
      } catch (const std::exception& e) {
        throw std::runtime_error(path + ": line " + std::to_string(number) + " is not JSON (" + e.what() + ")");
      }
    }
  } else {
    throw std::runtime_error(path + ": not a characterise or clump JSON report or JSONL log");
  }
  for (const Json& p : s.particles)
    if (!(p.contains("clump") && p.contains("file") && !p.contains("source"))) return s;
  s.clumps = !s.particles.empty() || s.errors > 0;
  return s;
}

/// The spheres [[x, y, z, r], ...] of a particle's clump: its own "clump" entry, else the clump results
/// of the same source and particle name (`grainshape clump` rows: "file", "particle", "clump").
const Json* clump_spheres(const Json& p, const std::map<std::pair<std::string, std::string>, const Json*>& clumps) {
  if (p.contains("clump") && p["clump"].is_object() && p["clump"].contains("xyzr")) return &p["clump"]["xyzr"];
  const auto it = clumps.find({p.value("source", ""), p.value("name", "")});
  return it == clumps.end() ? nullptr : it->second;
}

/// The PNG copy of every SVG chart (rsvg-convert of Debian's librsvg2-bin, at the SVG's own size) for
/// documents. The program is looked up on PATH; none found: the message says the PNGs were skipped.
/// Returns the number written; false in `ok` when rsvg-convert failed on one.
std::size_t png_copies(const std::filesystem::path& dir, const std::vector<std::string>& svgs, bool& ok) {
  std::string exe;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(d.empty() ? "." : d) / "rsvg-convert";
    if (::access(candidate.c_str(), X_OK) == 0) {
      exe = candidate.string();
      break;
    }
  }
  if (exe.empty()) {
    std::cerr << "grainshape: PNG copies of the charts skipped: rsvg-convert not found (Debian package librsvg2-bin); "
                 "the SVGs are written\n";
    return 0;
  }
  std::size_t written = 0;
  for (const std::string& svg : svgs) {
    const std::string in = (dir / svg).string();
    const std::string png = (dir / std::filesystem::path(svg).replace_extension(".png")).string();
    const std::string tmp = png + ".tmp" + std::to_string(::getpid());
    std::vector<std::string> args = {exe, "--format=png", "--output=" + tmp, in};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    int status = 0;
    if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0 ||
        waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      std::cerr << "grainshape: " << png << ": rsvg-convert failed\n";
      ok = false;
      continue;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, png, ec);
    if (ec) {
      std::cerr << "grainshape: " << png << ": cannot write the PNG copy: " << ec.message() << '\n';
      ok = false;
      continue;
    }
    ++written;
  }
  return written;
}

Json summary_json(const ValueSummary& v) {
  auto num = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  return Json{{"count", v.count}, {"mean", num(v.mean)}, {"sd", num(v.sd)}, {"min", num(v.min)},
              {"p05", num(v.p05)}, {"p10", num(v.p10)}, {"p25", num(v.p25)}, {"p50", num(v.p50)},
              {"p75", num(v.p75)}, {"p90", num(v.p90)}, {"p95", num(v.p95)}, {"max", num(v.max)}};
}

std::string csv_number(const Json& v) { return v.is_null() ? std::string() : v.dump(); }

/// particles.js: window.GRAINSHAPE_PARTICLES = [ {o: offset, V: [...], F: [...]} or null per table row ].
/// Each surface is re-read from its source (default reading options) and used only when it has the
/// vertex count the results report (the same surface); it is decimated to at most 1,000 faces for
/// display (quadric edge collapse, fidelity/decimate.h) and its coordinates, relative to its centroid,
/// are written with 5 significant digits.
/// A relative source is looked for from the working directory, then beside the results file it came from.
std::string particle_meshes(const std::vector<ReportParticle>& rows, const std::map<std::string, std::string>& results_dir) {
  std::map<std::string, std::map<std::string, Mesh>> sources;
  for (const ReportParticle& r : rows) {
    const std::string src = r.particle->value("source", "");
    if (sources.count(src)) continue;
    auto& meshes = sources[src];
    try {
      InputOptions in;
      in.drop_isolated_vertices = false;
      std::string path = src;
      std::error_code ec;
      if (std::filesystem::path(src).is_relative() && !std::filesystem::exists(src, ec) && results_dir.count(r.series)) {
        const std::filesystem::path beside = std::filesystem::path(results_dir.at(r.series)) / src;
        if (std::filesystem::exists(beside, ec)) path = beside.string();
      }
      LoadedInput input = load_input(path, in);
      for (Particle& p : input.particles) meshes[p.name] = std::move(p.mesh);
    } catch (const std::exception& e) {
      std::cerr << "grainshape: warning: " << src << ": no 3-D surfaces in the report (" << e.what() << ")\n";
    }
  }
  std::string out = "window.GRAINSHAPE_PARTICLES = [\n";
  char b[96]; // three %.17g numbers
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Json& p = *rows[i].particle;
    const auto& meshes = sources[p.value("source", "")];
    const auto it = meshes.find(p.value("name", ""));
    std::string entry = "null";
    if (it != meshes.end() && p.contains("vertices") && it->second.num_vertices() == p["vertices"].get<long>()) {
      Mesh m = it->second;
      if (m.num_faces() > 1000) {
        try {
          DecimateOptions d;
          d.target_faces = 1000;
          d.hausdorff = false;
          m = decimate(m, d).mesh;
        } catch (const std::exception&) {
          // keep the full surface
        }
      }
      const Eigen::RowVector3d o = m.V.colwise().mean();
      std::string v, f;
      for (Eigen::Index r = 0; r < m.V.rows(); ++r)
        for (int k = 0; k < 3; ++k) {
          std::snprintf(b, sizeof b, "%.5g", m.V(r, k) - o(k));
          v += (v.empty() ? "" : ",") + std::string(b);
        }
      for (Eigen::Index r = 0; r < m.F.rows(); ++r)
        for (int k = 0; k < 3; ++k) f += (f.empty() ? "" : ",") + std::to_string(m.F(r, k));
      std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g", o(0), o(1), o(2));
      entry = std::string("{\"o\":[") + b + "],\"V\":[" + v + "],\"F\":[" + f + "]}";
    }
    out += entry + (i + 1 < rows.size() ? ",\n" : "\n");
  }
  return out + "];\n";
}

} // namespace

int run_report(const ReportOptions& o) {
  std::vector<Series> series, clump_results;
  try {
    for (const std::string& p : o.inputs) {
      Series s = read_series(p);
      (s.clumps ? clump_results : series).push_back(std::move(s));
    }
  } catch (const std::exception& e) {
    std::cerr << "grainshape: " << e.what() << '\n';
    return exit_input;
  }
  if (series.empty()) {
    std::cerr << "grainshape: no characterise results among the inputs (clump results are shown with the particles "
                 "they belong to)\n";
    return exit_input;
  }
  std::map<std::pair<std::string, std::string>, const Json*> clumps; // (source, particle name) -> spheres
  for (const Series& c : clump_results)
    for (const Json& r : c.particles)
      if (r["clump"].contains("xyzr")) clumps[{r.value("file", ""), r.value("particle", "")}] = &r["clump"]["xyzr"];
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::cerr << "grainshape: " << o.out_dir << ": cannot create the report folder: " << ec.message() << '\n';
    return exit_input;
  }
  Json doc;
  doc["grainshape_version"] = version();
  doc["series"] = Json::array();
  std::string csv = "series,quantity,count,mean,sd,min,p05,p10,p25,p50,p75,p90,p95,max\n";
  std::vector<PointSeries> zingg, angelidakis, sneed_folk, sphericity, convexity, wadell, angularity;
  // Box plots per class: sphericity, convexity and roundness by the Zingg and the Angelidakis class.
  const char* const box_indices[3] = {"sphericity_wadell", "convexity", "roundness.wadell"};
  std::vector<ClassSeries> by_zingg[3], by_angelidakis[3];
  LineChart grading{"Grading curve (mass passing)", "sieve size", "percent passing", true, {}};
  for (const Series& s : series) {
    // The dimension source: --dims, else the first "form" entry of the first particle.
    std::string source = o.dims;
    if (source.empty())
      for (const Json& p : s.particles)
        if (p.contains("form") && !p["form"].empty()) {
          source = p["form"].begin().key();
          break;
        }
    std::map<std::string, std::vector<double>> values;
    std::map<std::string, std::map<std::string, std::size_t>> classes;
    std::vector<double> sizes, masses;
    PointSeries z{s.name, {}, {}}, a{s.name, {}, {}}, sf{s.name, {}, {}}, sp{s.name, {}, {}}, cv{s.name, {}, {}},
        wd{s.name, {}, {}}, an{s.name, {}, {}};
    ClassSeries bz[3], ba[3];
    for (int k = 0; k < 3; ++k) bz[k].label = ba[k].label = s.name;
    for (const Json& p : s.particles) {
      std::map<std::string, double> flat;
      flatten(p, "", flat);
      if (flat.count("volume") && flat["volume"] > 0) flat["d_eq"] = std::cbrt(6 * flat["volume"] / std::numbers::pi);
      if (p.contains("form"))
        for (auto it = p["form"].begin(); it != p["form"].end(); ++it) {
          const Json& f = it.value();
          if (!f.contains("dimensions")) continue;
          const double S = f["dimensions"][0].get<double>(), I = f["dimensions"][1].get<double>(),
                       L = f["dimensions"][2].get<double>();
          const std::string base = "form." + it.key();
          try {
            flat[base + ".sieve_size"] = sieve_size(S, I);
          } catch (const std::exception&) {
          }
          for (const char* c : {"zingg", "angelidakis"})
            if (f.contains(c) && f[c].contains("class")) ++classes[base + "." + c][f[c]["class"].get<std::string>()];
          if (f.contains("sneed_folk_class")) ++classes[base + ".sneed_folk"][f["sneed_folk_class"].get<std::string>()];
          const Json& ag = f["angelidakis"];
          const RefinedFormClass rc = refined_form_class(ag["flatness"].get<double>(), ag["elongation"].get<double>(),
                                                         ag["compactness"].get<double>());
          ++classes[base + ".refined"][to_string(rc)];
          if (it.key() == source) {
            for (int k = 0; k < 3; ++k) {
              const double v = flat.count(box_indices[k]) ? flat[box_indices[k]] : NAN;
              if (f.contains("zingg") && f["zingg"].contains("class")) {
                bz[k].classes.push_back(f["zingg"]["class"].get<std::string>());
                bz[k].values.push_back(v);
              }
              if (ag.contains("class")) {
                ba[k].classes.push_back(ag["class"].get<std::string>());
                ba[k].values.push_back(v);
              }
            }
            z.x.push_back(I / L);
            z.y.push_back(S / I);
            a.x.push_back(ag["flatness"].get<double>());
            a.y.push_back(ag["elongation"].get<double>());
            const double r = L > S ? (L - I) / (L - S) : 0.5;
            sf.y.push_back(S / L);
            sf.x.push_back(r * (1 - S / L));
            if (flat.count(base + ".sieve_size")) {
              sizes.push_back(flat[base + ".sieve_size"]);
              masses.push_back(flat.count("mass") ? flat["mass"] : flat.count("volume") ? flat["volume"] : NAN);
            }
          }
        }
      for (const auto& [k, v] : flat)
        if (index_path(k)) values[k].push_back(v);
      auto get = [&](const char* k) { return flat.count(k) ? flat[k] : NAN; };
      sp.x.push_back(get("sphericity_wadell"));
      cv.x.push_back(get("convexity"));
      wd.x.push_back(get("roundness.wadell"));
      an.x.push_back(get("roundness.angularity_kong_fonseca"));
    }
    Json js;
    js["name"] = s.name;
    js["source"] = s.source;
    js["particles"] = s.particles.size();
    js["errors"] = s.errors;
    js["dimension_source"] = source;
    Json indices = Json::object();
    for (const auto& [k, v] : values) {
      const ValueSummary vs = summarise_values(v);
      indices[k] = summary_json(vs);
      csv += csv_field(s.name) + "," + csv_field(k);
      for (auto it = indices[k].begin(); it != indices[k].end(); ++it) csv += "," + csv_number(it.value());
      csv += "\n";
    }
    js["indices"] = std::move(indices);
    Json cls = Json::object();
    for (const auto& [system, counts] : classes) {
      std::size_t total = 0;
      for (const auto& [name, n] : counts) total += n;
      Json c = Json::object();
      for (const auto& [name, n] : counts)
        c[name] = Json{{"count", n}, {"fraction", static_cast<double>(n) / static_cast<double>(total)}};
      cls[system] = std::move(c);
    }
    js["classes"] = std::move(cls);
    std::vector<double> gs, gm;
    for (std::size_t i = 0; i < sizes.size(); ++i)
      if (std::isfinite(sizes[i]) && sizes[i] > 0 && std::isfinite(masses[i]) && masses[i] > 0) {
        gs.push_back(sizes[i]);
        gm.push_back(masses[i]);
      }
    if (!gs.empty()) {
      const GradingCurve g = grading_curve(gs, gm);
      auto num = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
      js["grading"] = Json{{"size", g.size}, {"passing", g.passing}, {"D10", num(g.D10)}, {"D30", num(g.D30)},
                           {"D50", num(g.D50)}, {"D60", num(g.D60)}, {"Cu", num(g.Cu)}, {"Cc", num(g.Cc)}};
      grading.series.push_back({s.name, g.size, g.passing, 0, false});
    }
    doc["series"].push_back(std::move(js));
    zingg.push_back(std::move(z));
    angelidakis.push_back(std::move(a));
    sneed_folk.push_back(std::move(sf));
    sphericity.push_back(std::move(sp));
    convexity.push_back(std::move(cv));
    wadell.push_back(std::move(wd));
    angularity.push_back(std::move(an));
    for (int k = 0; k < 3; ++k) {
      by_zingg[k].push_back(std::move(bz[k]));
      by_angelidakis[k].push_back(std::move(ba[k]));
    }
  }
  const std::filesystem::path dir(o.out_dir);
  std::vector<std::pair<std::string, std::string>> files = {
      {"summary.json", doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"},
      {"summary.csv", csv},
      {"zingg.svg", zingg_svg(zingg, "Zingg diagram")},
      {"angelidakis_ternary.svg",
       ternary_svg(angelidakis, "Angelidakis et al. (2022) form", {"flat", "elongated", "compact"}, "angelidakis")},
      {"sneed_folk_ternary.svg",
       ternary_svg(sneed_folk, "Sneed & Folk (1958) form", {"elongate", "compact", "platy"}, "sneed_folk")},
      {"sphericity.svg", histogram_svg(sphericity, "Wadell sphericity", "sphericity", 0, 1, 20)},
      {"convexity.svg", histogram_svg(convexity, "Convexity", "V / V_hull", 0, 1, 20)},
      {"roundness.svg", histogram_svg(wadell, "Wadell roundness", "roundness", 0, 1, 20)},
      {"angularity.svg", histogram_svg(angularity, "Kong-Fonseca angularity", "angularity", 0, 1, 20)},
      {"grading.svg", to_svg(grading)}};
  const char* const box_names[3] = {"sphericity", "convexity", "roundness"};
  const char* const box_titles[3] = {"Wadell sphericity", "Convexity", "Wadell roundness"};
  for (int k = 0; k < 3; ++k)
    files.emplace_back(std::string(box_names[k]) + "_by_zingg.svg",
                       box_plot_svg(by_zingg[k], std::string(box_titles[k]) + " per Zingg class", box_names[k], 0, 1));
  for (int k = 0; k < 3; ++k)
    files.emplace_back(
        std::string(box_names[k]) + "_by_angelidakis.svg",
        box_plot_svg(by_angelidakis[k], std::string(box_titles[k]) + " per Angelidakis class", box_names[k], 0, 1));
  // The HTML page: the charts inline, the particle table, the 3-D view (report_html.h).
  std::vector<ReportParticle> rows;
  std::size_t with_clump = 0;
  for (const Series& s : series)
    for (const Json& p : s.particles) {
      rows.push_back({s.name, &p, clump_spheres(p, clumps)});
      with_clump += rows.back().clump != nullptr;
    }
  std::vector<std::pair<std::string, std::string>> charts(files.begin() + 2, files.end());
  std::string first_source = o.dims;
  for (const Json& js : doc["series"])
    if (first_source.empty()) first_source = js.value("dimension_source", "");
  files.emplace_back("index.html", report_html(doc, rows, charts, first_source));
  std::map<std::string, std::string> results_dir;
  for (const Series& s : series) results_dir[s.name] = std::filesystem::path(s.source).parent_path().string();
  files.emplace_back("particles.js", o.meshes ? particle_meshes(rows, results_dir) : "window.GRAINSHAPE_PARTICLES = null;\n");
  const std::filesystem::path three = "/usr/share/javascript/three/three.min.js"; // Debian libjs-three
  std::filesystem::copy_file(three, dir / "three.min.js", std::filesystem::copy_options::overwrite_existing, ec);
  if (ec)
    std::cerr << "grainshape: warning: " << three.string() << " could not be copied beside the page (" << ec.message()
              << "): index.html has no 3-D view; install Debian's libjs-three\n";
  std::vector<std::string> svgs;
  for (const auto& [name, text] : files) {
    if (!write_text_atomic((dir / name).string(), text)) {
      std::cerr << "grainshape: " << (dir / name).string() << ": cannot write the report\n";
      return exit_input;
    }
    if (std::filesystem::path(name).extension() == ".svg") svgs.push_back(name);
  }
  bool png_ok = true;
  const std::size_t pngs = o.png ? png_copies(dir, svgs, png_ok) : 0;
  std::size_t n = 0;
  for (const Series& s : series) n += s.particles.size();
  std::size_t clump_records = 0;
  for (const Series& c : clump_results) clump_records += c.particles.size();
  std::cerr << "grainshape: report of " << n << " particles in " << series.size() << " series";
  if (!clump_results.empty()) std::cerr << ", " << with_clump << " with a clump";
  std::cerr << " -> " << o.out_dir << " (index.html, summary.json, summary.csv, " << charts.size() << " charts";
  if (pngs > 0) std::cerr << " as SVG and PNG";
  std::cerr << "): open " << (dir / "index.html").string() << " in a browser\n";
  if (clump_records > clumps.size() || with_clump < clumps.size())
    std::cerr << "grainshape: warning: " << (clump_records - std::min(clump_records, with_clump))
              << " clump results match no particle (matched by source path and particle name)\n";
  return png_ok ? exit_success : exit_input;
}

} // namespace grainshape::cli
