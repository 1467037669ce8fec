// Simplification fidelity (Angelidakis 2021 thesis §3.3, Table 3.3 and figures 3.5–3.8).
// Usage: fidelity_sweep OUT_DIR [shared_data_dir] [--quick] [--selection-only] [--real-only]
// Writes into OUT_DIR:
//   decimation_accuracy.csv  every decimation policy at several face counts on the ellipsoid 3×2×1
//                            (20,480 faces, built here), a torus and the stone flake of ../shared: time,
//                            volume change and two-sided Hausdorff distance / equivalent diameter;
//   fidelity_sweep.csv       the thesis's levels (500, 250, 125, 50, 25 faces) on the 60 synthetic sand
//                            grains and 20 crushed-rock polytopes of ../shared: the relative error of every
//                            form index with OBB (min_volume) and ellipsoid (least-squares) dimensions;
//   fidelity_selection.csv   per grain and tolerance set ("loose": volume 2 %, inertia 5 %, Angelidakis
//                            flatness and elongation ±0.05; "strict": 1 %, 2 %, ±0.02, and convexity and
//                            sphericity ±0.02; OBB dimensions), the fewest faces found by select_faces, and
//                            whether the thesis's fixed levels would have met the same tolerances;
//   fidelity_sweep_real.csv, fidelity_selection_real.csv  the same for the real scans (stone flake, femur)
//                            and reference meshes (SHAPE's ellipsoid and torus, CLUMP's ellipsoid).
#include <grainshape/core/io.h>
#include <grainshape/core/mass_properties.h>
#include <grainshape/core/primitives.h>
#include <grainshape/fidelity/decimate.h>
#include <grainshape/fidelity/fidelity_select.h>
#include <grainshape/fidelity/fidelity_sweep.h>
#include <grainshape/fidelity/hausdorff.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace grainshape;
using Clock = std::chrono::steady_clock;

namespace {

struct Named {
  std::string set, name;
  Mesh mesh;
};

std::FILE* open_csv(const std::string& path, const char* header) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(2);
  }
  std::fprintf(f, "%s\n", header);
  return f;
}

void decimation_accuracy(const std::string& out, const std::vector<Named>& shapes, bool quick) {
  std::FILE* f = open_csv(out + "/decimation_accuracy.csv", "shape,input_faces,policy,target,faces,seconds,volume_change,hausdorff_rel");
  for (const Named& s : shapes) {
    const double d_eq = std::cbrt(6 * mass_properties(s.mesh).volume / M_PI);
    for (DecimatePolicy p : {DecimatePolicy::GarlandHeckbertVolume, DecimatePolicy::GarlandHeckbert,
                             DecimatePolicy::ProbabilisticGarlandHeckbert, DecimatePolicy::LindstromTurk}) {
      for (long target : {2000L, 1000L, 500L, 250L, 100L, 50L}) {
        if (quick && target != 1000) continue;
        DecimateOptions o;
        o.target_faces = target;
        o.policy = p;
        o.hausdorff = false;
        const auto t0 = Clock::now();
        const DecimateResult r = decimate(s.mesh, o);
        const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        const double h = hausdorff_distance(s.mesh, r.mesh, 1e-3).symmetric;
        std::fprintf(f, "%s,%lld,%s,%ld,%ld,%.6g,%.6g,%.6g\n", s.name.c_str(), static_cast<long long>(s.mesh.num_faces()),
                     to_string(p).c_str(), target, r.faces, seconds, r.volume_change, h / d_eq);
        std::fflush(f);
      }
    }
  }
  std::fclose(f);
}

void sweep(const std::string& out, const std::vector<Named>& grains, const std::string& suffix) {
  std::FILE* f = open_csv(out + "/fidelity_sweep" + suffix + ".csv", "set,particle,faces,metric,source,value,original,error");
  FidelityOptions o;
  o.decimate.hausdorff = false;
  const std::vector<std::string> indices = {"zingg.flatness", "zingg.elongation", "angelidakis.flatness", "angelidakis.elongation",
                                            "angelidakis.compactness", "krumbein_sphericity", "kong_fonseca.flatness",
                                            "kong_fonseca.elongation"};
  const std::vector<std::string> global = {"volume", "area", "sphericity", "convexity", "inertia.1", "inertia.3"};
  for (const Named& g : grains) {
    const FidelityReport r = fidelity_sweep(g.mesh, {500, 250, 125, 50, 25}, {}, {}, o);
    for (std::size_t k = 1; k < r.levels.size(); ++k) {
      const FidelityLevel& l = r.levels[k];
      if (!l.ok()) {
        std::fprintf(stderr, "%s: level %ld: %s\n", g.name.c_str(), l.target, l.error.c_str());
        continue;
      }
      const long faces = l.kind == FidelityLevel::Kind::ConvexHull ? -1 : l.count; // −1 = convex hull
      auto put = [&](const std::string& metric, const std::string& source, const std::string& name) {
        const int i = r.metric_index(name);
        std::fprintf(f, "%s,%s,%ld,%s,%s,%.9g,%.9g,%.6g\n", g.set.c_str(), g.name.c_str(), faces, metric.c_str(), source.c_str(),
                     l.values[static_cast<std::size_t>(i)], r.levels[0].values[static_cast<std::size_t>(i)],
                     l.errors[static_cast<std::size_t>(i)]);
      };
      for (const std::string& m : global) put(m, "mesh", m);
      for (const std::string& m : indices) {
        put(m, "obb", m);
        put(m, "ellipsoid", "ellipsoid_lsq:" + m);
      }
    }
    std::fflush(f);
  }
  std::fclose(f);
}

void selection(const std::string& out, const std::vector<Named>& grains, const std::string& suffix) {
  std::FILE* f = open_csv(out + "/fidelity_selection" + suffix + ".csv",
                          "tolerances,set,particle,input_faces,selected_faces,evaluations,non_monotone,seconds,passes_500,"
                          "passes_250,passes_125,passes_50");
  // Two tolerance sets: dimensional errors relative, index errors absolute (fidelity_errors).
  const std::pair<const char*, const char*> sets[] = {
      {"loose", "volume=0.02,inertia=0.05,angelidakis.flatness=0.05,angelidakis.elongation=0.05"},
      {"strict", "volume=0.01,inertia=0.02,angelidakis.flatness=0.02,angelidakis.elongation=0.02,convexity=0.02,sphericity=0.02"}};
  for (const auto& [set_name, spec] : sets) {
    SelectionOptions so;
    so.fidelity.decimate.hausdorff = false;
    so.fidelity.dimension_sources.resize(1); // OBB dimensions
    const auto names = fidelity_metric_names(so.fidelity);
    so.tolerances = parse_tolerances(spec, names);
    for (const Named& g : grains) {
      const auto t0 = Clock::now();
      const Selection s = select_faces(g.mesh, so);
      const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      const std::vector<double> original = fidelity_metrics(g.mesh, so.fidelity);
      int pass[4];
      const long fixed[4] = {500, 250, 125, 50};
      for (int k = 0; k < 4; ++k) pass[k] = check_level(faces_level(g.mesh, fixed[k], original, so.fidelity), so.tolerances, names).passes;
      std::fprintf(f, "%s,%s,%s,%lld,%ld,%zu,%d,%.4g,%d,%d,%d,%d\n", set_name, g.set.c_str(), g.name.c_str(),
                   static_cast<long long>(g.mesh.num_faces()), s.found ? s.level.count : -1, s.evaluations.size(),
                   s.non_monotone ? 1 : 0, seconds, pass[0], pass[1], pass[2], pass[3]);
      std::fflush(f);
    }
  }
  std::fclose(f);
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fidelity_sweep OUT_DIR [shared_data_dir] [--quick]\n");
    return 1;
  }
  const std::string out = argv[1];
  std::string shared;
  bool quick = false, selection_only = false, real_only = false;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--selection-only") == 0) selection_only = true;
    else if (std::strcmp(argv[i], "--real-only") == 0) real_only = true;
    else shared = argv[i];
  }
  std::filesystem::create_directories(out);
  std::vector<Named> shapes = {{"analytic", "ellipsoid_3x2x1", ellipsoid(3, 2, 1, 5)}, {"analytic", "torus_3_1", torus(3, 1, 160, 64)}};
  std::vector<Named> grains;
  if (!shared.empty() && std::filesystem::exists(shared + "/grains/stone_flake_1.ply"))
    shapes.push_back({"real", "stone_flake_1", read_mesh(shared + "/grains/stone_flake_1.ply")});
  if (!shared.empty()) {
    for (int i = 0; i < (quick ? 4 : 60); ++i) {
      char name[64];
      std::snprintf(name, sizeof name, "sh_grain_%03d", i);
      const std::string p = shared + "/synthetic_grains/" + name + ".ply";
      if (std::filesystem::exists(p)) grains.push_back({"sand", name, read_mesh(p)});
    }
    for (int i = 0; i < (quick ? 2 : 20); ++i) {
      char name[64];
      std::snprintf(name, sizeof name, "rock_%03d", i);
      const std::string p = shared + "/synthetic_grains/" + name + ".ply";
      if (std::filesystem::exists(p)) grains.push_back({"rock", name, read_mesh(p)});
    }
  }
  // The real scans and the reference shapes of ../shared go to files of their own (*_real.csv): they take
  // most of the time (the flake has 151,930 faces) and can be rerun alone with --real-only.
  std::vector<Named> real;
  for (const auto& [set, rel] : std::vector<std::pair<std::string, std::string>>{
           {"real", "grains/stone_flake_1.ply"}, {"real", "clump/Human_femur.stl"}, {"reference", "shape/Ellipsoid_R_1_2_3.stl"},
           {"reference", "shape/Torus_14400.stl"}, {"reference", "clump/Ellipsoid_R_2.0_1.0_0.5.stl"}}) {
    const std::string p = shared + "/" + rel;
    if (!shared.empty() && std::filesystem::exists(p)) real.push_back({set, std::filesystem::path(rel).stem().string(), read_mesh(p)});
  }
  if (!real_only) {
    if (!selection_only) {
      decimation_accuracy(out, shapes, quick);
      std::fprintf(stderr, "decimation_accuracy done\n");
      sweep(out, grains, "");
      std::fprintf(stderr, "fidelity_sweep done (%zu grains)\n", grains.size());
    }
    selection(out, grains, "");
    std::fprintf(stderr, "fidelity_selection done\n");
  }
  if (!quick) {
    sweep(out, real, "_real");
    selection(out, real, "_real");
    std::fprintf(stderr, "real and reference shapes done (%zu)\n", real.size());
  }
  return 0;
}
