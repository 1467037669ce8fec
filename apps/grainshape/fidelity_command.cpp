#include "fidelity_command.h"

#include "commands.h"
#include "svg_chart.h"

#include "grainshape/clump/clump.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#include "grainshape/fidelity/fidelity_select.h"
#include "grainshape/fidelity/fidelity_sweep.h"
#include "grainshape/fidelity/shape_distribution.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace grainshape::cli {
namespace {

using Json = nlohmann::ordered_json;


void write_file(const std::string& path, const std::string& text) {
  if (!write_text(path, text)) throw IOError(path + ": cannot write");
}

std::string g17(double v) {
  if (!std::isfinite(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// A file-name-safe stem: letters, digits, '-', '_' and '.' kept, the rest '_'.
std::string safe(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s;
}

Json level_json(const FidelityLevel& l, const std::vector<std::string>& names) {
  Json j;
  j["kind"] = to_string(l.kind);
  j["method"] = l.method;
  j["target"] = l.target;
  j["count"] = l.count;
  if (l.kind == FidelityLevel::Kind::Faces) {
    j["hausdorff"] = l.hausdorff >= 0 ? json_number(l.hausdorff) : Json(nullptr);
    j["volume_change"] = json_number(l.volume_change);
  }
  if (!l.ok()) {
    j["error"] = l.error;
    return j;
  }
  Json v = Json::object(), e = Json::object();
  for (std::size_t i = 0; i < names.size(); ++i) {
    v[names[i]] = json_number(l.values[i]);
    e[names[i]] = json_number(l.errors[i]);
  }
  j["values"] = v;
  j["errors"] = e;
  return j;
}

Json selection_json(const Selection& s) {
  Json j;
  j["found"] = s.found;
  if (s.found) {
    j["target"] = s.target;
    j["count"] = s.level.count;
    j["kind"] = to_string(s.level.kind);
    j["non_monotone"] = s.non_monotone;
  }
  Json ev = Json::array();
  for (const LevelCheck& c : s.evaluations)
    ev.push_back({{"target", c.target}, {"count", c.count}, {"passes", c.passes}, {"worst_metric", c.worst_metric},
                  {"worst_ratio", json_number(c.worst_ratio)}});
  j["evaluations"] = ev;
  return j;
}

/// A particle's sweep as the report holds it (its JSON row, from this run or restored from the log): the
/// charts and the distribution matching read it from there, so a resumed run's outputs equal an
/// uninterrupted one's.
struct ParticleResult {
  std::string file, name, stem;
  Json row;
  bool ok = false;
};

double json_value(const Json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

/// The value of metric `name` at a level's JSON (NaN when failed or null).
double level_value(const Json& level, const std::string& name) {
  if (!level.contains("values")) return std::nan("");
  const Json& v = level["values"];
  return v.contains(name) ? json_value(v[name]) : std::nan("");
}

/// The CSV rows of a particle's levels.
std::string csv_rows(const ParticleResult& r, const std::vector<std::string>& names) {
  std::ostringstream csv;
  for (const Json& l : r.row["levels"]) {
    const bool faces = l.value("kind", "") == to_string(FidelityLevel::Kind::Faces);
    const bool ok = !l.contains("error");
    csv << csv_field(r.file) << ',' << csv_field(r.name) << ',' << l.value("kind", "") << ','
        << csv_field(l.value("method", "")) << ',' << l["target"].dump() << ',' << l["count"].dump() << ','
        << (faces ? g17(json_value(l["hausdorff"])) : "") << ',' << (faces ? g17(json_value(l["volume_change"])) : "")
        << ',' << csv_field(l.value("error", ""));
    for (const std::string& n : names) csv << ',' << (ok ? g17(level_value(l, n)) : "");
    for (const std::string& n : names)
      csv << ',' << (ok && l.contains("errors") && l["errors"].contains(n) ? g17(json_value(l["errors"][n])) : "");
    csv << '\n';
  }
  return csv.str();
}

void write_charts(const std::vector<ParticleResult>& results, const std::vector<std::string>& names,
                  const std::vector<std::string>& methods, const std::string& dir) {
  std::filesystem::create_directories(dir);
  auto chart = [&](const std::string& metric, FidelityLevel::Kind kind, const std::string& method,
                   const std::string& x_label, const std::string& path) {
    LineChart c;
    c.title = metric + (kind == FidelityLevel::Kind::Faces ? " vs faces" : " vs spheres (" + method + ")");
    c.x_label = x_label;
    c.y_label = metric;
    c.log_x = true;
    for (const ParticleResult& r : results) {
      if (!r.ok) continue;
      ChartSeries s;
      s.label = r.stem;
      const Json& levels = r.row["levels"];
      s.reference = level_value(levels.front(), metric);
      s.has_reference = true;
      for (const Json& l : levels) {
        if (l.value("kind", "") != to_string(kind) ||
            (kind == FidelityLevel::Kind::Spheres && l.value("method", "") != method))
          continue;
        s.x.push_back(l["count"].get<double>());
        s.y.push_back(level_value(l, metric));
      }
      // ascending x for the polyline
      std::vector<std::size_t> order(s.x.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
      ChartSeries sorted = s;
      for (std::size_t i = 0; i < order.size(); ++i) {
        sorted.x[i] = s.x[order[i]];
        sorted.y[i] = s.y[order[i]];
      }
      c.series.push_back(sorted);
    }
    write_file(path, to_svg(c));
  };
  bool any_faces = false, any_spheres = false;
  for (const ParticleResult& r : results)
    if (r.ok)
      for (const Json& l : r.row["levels"]) {
        any_faces = any_faces || l.value("kind", "") == to_string(FidelityLevel::Kind::Faces);
        any_spheres = any_spheres || l.value("kind", "") == to_string(FidelityLevel::Kind::Spheres);
      }
  for (std::size_t mi = 0; mi < names.size(); ++mi) {
    const std::string stem = safe(names[mi]);
    if (any_faces) chart(names[mi], FidelityLevel::Kind::Faces, "", "faces", dir + "/" + stem + "_faces.svg");
    if (any_spheres)
      for (const std::string& m : methods)
        chart(names[mi], FidelityLevel::Kind::Spheres, m, "spheres", dir + "/" + stem + "_spheres_" + m + ".svg");
  }
}

} // namespace

CLI::App* add_fidelity_command(CLI::App& app, FidelityCommandOptions& o) {
  CLI::App* c = app.add_subcommand(
      "fidelity", "Characterise each particle, its hull and every simplification level (faces, spheres) with the errors; "
                  "--select finds the fewest faces/spheres within tolerances");
  c->add_option("files", o.files, "Mesh files, labelled images, tetrahedral meshes or point clouds")->required();
  c->add_option("--faces", o.faces, "Face counts of the decimation levels (default 500,250,125,50,25)")->delimiter(',');
  c->add_option("--spheres", o.spheres, "Sphere counts of the clump levels (default none)")->delimiter(',');
  c->add_option("--method", o.methods, "Clump methods: edt (default), favier, fm, optimised")->delimiter(',');
  c->add_option("--policy", o.policy, "Decimation: quadric_volume (default), garland_heckbert, probabilistic, lindstrom_turk");
  c->add_flag("--convex", o.convex, "Decimate the convex hull: convex models (YADE Polyhedra, Potential Blocks, LMGC90, 3DEC)");
  c->add_flag("--isochoric", o.isochoric, "Scale every decimated model back to the original volume");
  c->add_flag("--no-hausdorff", o.no_hausdorff, "Skip the Hausdorff distance of the face levels");
  c->add_flag("--roundness", o.roundness, "Also Wadell roundness (costly; meaningful on fine levels only)");
  c->add_option("--dims", o.dims, "Dimension sources of the form indices, the first unprefixed (default min_volume,ellipsoid_lsq)")
      ->delimiter(',');
  c->add_option("--json", o.json_path, "Write the JSON report here instead of stdout");
  c->add_option("--csv", o.csv_path, "Also write one CSV row per particle and level");
  c->add_option("--charts", o.charts_dir, "Write one SVG chart per descriptor (value vs level, a line per particle) here");
  c->add_flag("--select", o.select, "Find the fewest faces (and spheres per --method with --spheres or --select-spheres) within --tol");
  c->add_flag("--select-spheres", o.select_spheres, "With --select: also the fewest spheres per --method (implied by --spheres)");
  c->add_option("--tol", o.tolerances, "Tolerances of --select: name=relative error, e.g. volume=0.02,inertia=5%,angelidakis.flatness=0.02");
  c->add_option("--fixed-faces", o.fixed_faces, "Cost baseline of --select: this face count for every particle (default: the largest --faces)");
  c->add_option("--fixed-spheres", o.fixed_spheres, "Cost baseline of --select: this sphere count (default: the largest --spheres)");
  c->add_option("--max-spheres", o.max_spheres, "Largest clump tried by --select (default 200)");
  c->add_option("--out-dir", o.out_dir, "Write the selected models here (meshes in --format, clumps as x,y,z,r CSV)");
  c->add_option("--format", o.format, "Mesh format of --out-dir: stl (default), ply, obj")->check(CLI::IsMember({"stl", "ply", "obj"}));
  c->add_option("--match-distribution", o.match_level,
                "Select models of this --faces level whose Angelidakis 2022 ternary-bin frequencies match the originals' (thesis ch. 6)");
  c->add_option("--bins", o.bins, "--match-distribution: bins per side of the ternary diagram (default 5)");
  c->add_option("--sieves", o.sieves, "--match-distribution: ascending sieve limits; bins per size class (size = I)")->delimiter(',');
  c->add_option("--sample-size", o.sample_size, "--match-distribution: models to select (default: as many as particles)");
  c->add_flag("--no-replacement", o.no_replacement, "--match-distribution: each model at most once");
  c->add_option("--match-seed", o.match_seed, "--match-distribution: seed of the choice inside a bin (default 1)");
  c->add_option("--match-csv", o.match_csv, "--match-distribution: write the selection list here (CSV)");
  add_input_options(c, o.input);
  add_run_options(c, o.run);
  return c;
}

namespace {
std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
} // namespace

int run_fidelity(const FidelityCommandOptions& o) {
  FidelityOptions fo;
  std::vector<ClumpMethod> methods;
  std::vector<Tolerance> tolerances;
  try {
    fo.decimate.policy = decimate_policy_from_string(o.policy);
    fo.decimate.convex = o.convex;
    fo.decimate.isochoric = o.isochoric;
    fo.decimate.hausdorff = !o.no_hausdorff;
    fo.roundness = o.roundness;
    fo.dimension_sources.clear();
    for (const std::string& d : o.dims) fo.dimension_sources.push_back(dimension_source_from_string(d));
    for (const std::string& m : o.methods) methods.push_back(clump_method_from_string(m));
    for (long f : o.faces)
      if (f < 4) throw InvalidInputError("--faces: every level needs at least 4 faces (got " + std::to_string(f) + ")");
    for (int s : o.spheres)
      if (s < 1) throw InvalidInputError("--spheres: every level needs at least 1 sphere (got " + std::to_string(s) + ")");
    if (o.match_level > 0 && std::find(o.faces.begin(), o.faces.end(), o.match_level) == o.faces.end())
      throw InvalidInputError("--match-distribution " + std::to_string(o.match_level) + ": not one of the --faces levels");
    if (o.bins < 1 || o.bins > 100) throw InvalidInputError("--bins must be 1 to 100");
    if (o.sample_size < 0) throw InvalidInputError("--sample-size must be positive");
    // Each selected model costs ~1 KB of report (1e6: 1 GB, 13 s); 1e8 would exhaust the memory.
    if (o.sample_size > 10'000'000) throw InvalidInputError("--sample-size must be at most 10000000");
    // Checked here, not after the whole sweep: bad values are usage errors (exit 1).
    for (std::size_t i = 0; i < o.sieves.size(); ++i) {
      if (!std::isfinite(o.sieves[i]) || o.sieves[i] <= 0)
        throw InvalidInputError("--sieves: every limit must be a finite number > 0 (got " + number_text(o.sieves[i]) + ")");
      if (i > 0 && !(o.sieves[i] > o.sieves[i - 1])) throw InvalidInputError("--sieves must be strictly ascending");
    }
    if (o.fixed_faces < 0) throw InvalidInputError("--fixed-faces must be positive (0: the largest --faces)");
    if (o.fixed_spheres < 0) throw InvalidInputError("--fixed-spheres must be positive (0: the largest --spheres)");
    if (o.max_spheres < 1) throw InvalidInputError("--max-spheres must be at least 1");
    if (o.select) tolerances = parse_tolerances(o.tolerances, fidelity_metric_names(fo));
    else if (!o.tolerances.empty()) throw InvalidInputError("--tol needs --select");
  } catch (const Error& e) {
    std::cerr << "grainshape: " << e.what() << '\n';
    return exit_usage;
  }
  const std::vector<std::string> names = fidelity_metric_names(fo);
  const bool select_spheres_too = o.select && (!o.spheres.empty() || o.select_spheres);

  Json doc;
  doc["grainshape_version"] = version();
  doc["command"] = "fidelity";
  doc["metrics"] = names;
  if (o.select) {
    Json t = Json::object();
    for (const Tolerance& x : tolerances) t[x.metric] = x.max_error;
    doc["tolerances"] = t;
  }
  doc["particles"] = Json::array();
  bool failed = false;
  std::vector<ParticleResult> results;
  std::ostringstream csv;
  csv << "file,particle,kind,method,target,count,hausdorff,volume_change,error";
  for (const std::string& n : names) csv << ',' << csv_field(n);
  for (const std::string& n : names) csv << ",err_" << csv_field(n);
  csv << '\n';
  std::vector<long> selected_faces;                          // faces of each particle's selection found
  std::map<ClumpMethod, std::vector<long>> selected_spheres; // spheres of each, per method
  if (!o.out_dir.empty()) std::filesystem::create_directories(o.out_dir);

  if (o.run.resume && o.run.jsonl_path.empty()) {
    std::cerr << "grainshape: --resume needs --jsonl PATH (the log of the run to resume)\n";
    return exit_usage;
  }
  // One particle's sweep and selection (on the pool): its JSON row, and the selected models written.
  auto work = [&](RunItem& it) {
    const Particle& p = it.particle;
    const std::string file_stem = std::filesystem::path(it.source).stem().string();
    const std::string stem = safe(it.count > 1 ? file_stem + "_" + std::to_string(it.index) : file_stem);
    Json pj;
    pj["file"] = it.source;
    pj["particle"] = p.name;
    if (!it.info_key.empty()) pj[it.info_key] = it.info;
    try {
      const FidelityReport report =
          fidelity_sweep(p.mesh, o.faces, o.spheres, o.spheres.empty() ? std::vector<ClumpMethod>{} : methods, fo);
      Json levels = Json::array();
      for (const FidelityLevel& l : report.levels) levels.push_back(level_json(l, names));
      pj["levels"] = levels;
      if (o.select) {
        SelectionOptions so;
        so.tolerances = tolerances;
        so.max_spheres = o.max_spheres;
        so.fidelity = fo;
        Json sel;
        const std::vector<double>& original = report.levels.front().values; // the sweep's, same options
        const Selection fs = select_faces(p.mesh, so, &original);
        Json fj = selection_json(fs);
        if (fs.found && !o.out_dir.empty()) {
          const std::string path = o.out_dir + "/" + stem + "_faces" + std::to_string(fs.level.count) + "." + o.format;
          write_mesh(path, fs.level.mesh);
          fj["file"] = path;
        }
        sel["faces"] = fj;
        if (select_spheres_too) {
          Json sj = Json::object();
          for (ClumpMethod m : methods) {
            const Selection ss = select_spheres(p.mesh, m, so, &original);
            Json mj = selection_json(ss);
            if (ss.found && !o.out_dir.empty()) {
              const std::string path =
                  o.out_dir + "/" + stem + "_" + to_string(m) + "_spheres" + std::to_string(ss.level.count) + ".csv";
              write_clump_csv(ss.level.clump, path);
              mj["file"] = path;
            }
            sj[to_string(m)] = mj;
          }
          sel["spheres"] = sj;
        }
        pj["selection"] = sel;
      }
    } catch (const std::exception& e) {
      pj.erase("levels");
      pj.erase("selection");
      pj["error"] = with_source(it.source, std::string(p.name.empty() ? "" : p.name + ": ") + e.what());
    }
    it.rows = {pj};
  };
  std::size_t failures = 0, unread = 0;
  try {
    ParticleRun run(o.run, o.files.size());
    run.run(
        o.files, [&](const std::string& path) { return load_run_items(path, o.input); }, work,
        [&](RunItem& it) {
          if (!it.source_error.empty()) {
            failed = true;
            ++unread;
            doc["particles"].push_back({{"file", it.source}, {"error", it.source_error}});
            return;
          }
          const Json& pj = it.rows.front();
          ParticleResult r;
          r.file = it.source;
          r.name = pj.value("particle", "");
          const std::string file_stem = std::filesystem::path(it.source).stem().string();
          r.stem = safe(it.count > 1 ? file_stem + "_" + std::to_string(it.index) : file_stem);
          r.row = pj;
          r.ok = !pj.contains("error") && pj.contains("levels");
          if (!r.ok) {
            failed = true;
            ++failures;
            if (!it.restored) run.error(pj.value("error", ""));
          } else {
            csv << csv_rows(r, names);
            if (o.select) {
              const Json& sel = pj["selection"];
              if (sel["faces"].value("found", false)) selected_faces.push_back(sel["faces"]["count"].get<long>());
              if (select_spheres_too)
                for (ClumpMethod m : methods) {
                  const Json& mj = sel["spheres"][to_string(m)];
                  if (mj.value("found", false)) selected_spheres[m].push_back(mj["count"].get<long>());
                }
            }
            if (it.line && !it.restored) {
              std::size_t failed_levels = 0;
              for (const Json& l : pj["levels"]) failed_levels += l.contains("error") ? 1 : 0;
              run.progress().clear();
              std::fprintf(stderr, "%s: %s: %zu levels%s\n", it.source.c_str(), r.name.c_str(), pj["levels"].size(),
                           failed_levels ? (", " + std::to_string(failed_levels) + " failed (see the JSON)").c_str()
                                         : "");
            }
          }
          doc["particles"].push_back(pj);
          results.push_back(std::move(r));
        });
    run.finish("swept", results.size(), failures, unread);
  } catch (const IOError& e) {
    std::cerr << "grainshape: " << e.what() << '\n';
    return exit_input;
  }

  if (o.select) {
    auto cost_json = [](const SelectionCost& c) {
      Json j;
      j["particles"] = c.particles;
      j["selected_total"] = c.selected_total;
      j["fixed_level"] = c.fixed_level;
      j["fixed_total"] = c.fixed_total;
      j["saved"] = json_number(c.saved);
      j["uniform_level"] = c.uniform_level; // the cheapest single level sufficient for every particle
      j["uniform_total"] = c.uniform_total;
      return j;
    };
    Json cost;
    const long fixed_faces = o.fixed_faces > 0 ? o.fixed_faces : (o.faces.empty() ? 0 : *std::max_element(o.faces.begin(), o.faces.end()));
    cost["faces"] = cost_json(selection_cost(selected_faces, fixed_faces));
    if (select_spheres_too) {
      Json sc = Json::object();
      const int fixed_spheres = o.fixed_spheres > 0 ? o.fixed_spheres : (o.spheres.empty() ? 0 : *std::max_element(o.spheres.begin(), o.spheres.end()));
      for (ClumpMethod m : methods) sc[to_string(m)] = cost_json(selection_cost(selected_spheres[m], fixed_spheres));
      cost["spheres"] = sc;
    }
    doc["cost"] = cost;
  }

  if (o.match_level > 0) {
    // Originals and their models at one level, placed in the ternary diagram by the first dimension source.
    std::vector<ShapePoint> originals, candidates;
    std::vector<const ParticleResult*> owner;
    const int iS = fidelity_metric_index(FidelityMetric::S, fo), iI = fidelity_metric_index(FidelityMetric::I, fo),
              iL = fidelity_metric_index(FidelityMetric::L, fo);
    for (const ParticleResult& r : results) {
      if (!r.ok) continue;
      const Json& levels = r.row["levels"];
      const Json& orig = levels.front();
      const Json* level = nullptr;
      for (const Json& l : levels)
        if (l.value("kind", "") == to_string(FidelityLevel::Kind::Faces) && l["target"].get<long>() == o.match_level &&
            !l.contains("error"))
          level = &l;
      auto point = [&](const Json& l) {
        FormDimensions d;
        d.S = level_value(l, names[static_cast<std::size_t>(iS)]);
        d.I = level_value(l, names[static_cast<std::size_t>(iI)]);
        d.L = level_value(l, names[static_cast<std::size_t>(iL)]);
        return shape_point(d);
      };
      try {
        const ShapePoint po = point(orig);
        if (level) {
          const ShapePoint pc = point(*level);
          originals.push_back(po);
          candidates.push_back(pc);
          owner.push_back(&r);
        }
      } catch (const Error& e) {
        std::cerr << "grainshape: " << r.file << ": " << r.name << ": not in the shape distribution: " << e.what() << '\n';
      }
    }
    Json dj;
    dj["level"] = o.match_level;
    dj["particles"] = originals.size();
    try {
      MatchOptions mo;
      mo.binning.bins_per_side = o.bins;
      mo.binning.sieve_limits = o.sieves;
      mo.sample_size = o.sample_size;
      mo.replacement = !o.no_replacement;
      mo.seed = o.match_seed;
      const MatchResult m = match_distribution(originals, candidates, mo);
      auto dist = [](const DistributionDistance& d) {
        return Json{{"total_variation", json_number(d.total_variation)}, {"total_variation_shape", json_number(d.total_variation_shape)},
                    {"earth_movers", json_number(d.earth_movers)}};
      };
      dj["bins_per_side"] = m.bins_per_side;
      dj["size_classes"] = m.size_classes;
      dj["before"] = dist(m.before);
      dj["target"] = dist(m.target);
      dj["after"] = dist(m.after);
      Json sel = Json::array();
      std::ostringstream mcsv;
      mcsv << "index,file,particle,faces\n";
      for (long i : m.selection) {
        const ParticleResult& r = *owner[static_cast<std::size_t>(i)];
        sel.push_back({{"index", i}, {"file", r.file}, {"particle", r.name}});
        mcsv << i << ',' << csv_field(r.file) << ',' << csv_field(r.name) << ',' << o.match_level << '\n';
      }
      dj["selection"] = sel;
      Json subs = Json::array();
      for (const BinSubstitution& b : m.substitutions)
        subs.push_back({{"target_bin", b.target_bin}, {"source_bin", b.source_bin}, {"count", b.count}, {"distance", json_number(b.distance)}});
      dj["substitutions"] = subs;
      dj["original_counts"] = m.original_counts;
      dj["selected_counts"] = m.selected_counts;
      if (!o.match_csv.empty()) write_file(o.match_csv, mcsv.str());
      if (!o.run.quiet)
        std::fprintf(stderr, "shape distribution at %ld faces: total variation %.3f -> %.3f, EMD %.4f -> %.4f\n",
                     o.match_level, m.before.total_variation, m.after.total_variation, m.before.earth_movers,
                     m.after.earth_movers);
    } catch (const std::exception& e) {
      failed = true;
      std::cerr << "grainshape: --match-distribution: " << e.what() << '\n';
      dj["error"] = e.what();
    }
    doc["distribution"] = dj;
  }

  try {
    if (!o.csv_path.empty() && !write_text_atomic(o.csv_path, csv.str())) throw IOError(o.csv_path + ": cannot write");
    if (!o.charts_dir.empty()) write_charts(results, names, o.methods, o.charts_dir);
    const std::string text = doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
    if (o.json_path.empty()) std::cout << text;
    else if (!write_text_atomic(o.json_path, text)) throw IOError(o.json_path + ": cannot write");
  } catch (const std::exception& e) {
    std::cerr << "grainshape: " << e.what() << '\n';
    return exit_input;
  }
  return failed ? exit_input : exit_success;
}

} // namespace grainshape::cli
