#include "grainshape/fidelity/fidelity_select.h"

#include <grainshape/core/exceptions.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

namespace grainshape {

std::vector<Tolerance> parse_tolerances(const std::string& spec, const std::vector<std::string>& names) {
  auto known = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  auto list = [&] {
    std::string s = "inertia";
    for (const std::string& n : names) s += ", " + n;
    return s;
  };
  std::vector<Tolerance> out;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw InvalidInputError("tolerance '" + item + "' is not name=value (e.g. volume=0.02 or volume=2%)");
    const std::string name = item.substr(0, eq);
    std::string value = item.substr(eq + 1);
    double scale = 1;
    if (value.back() == '%') {
      value.pop_back();
      scale = 0.01;
    }
    double v = 0;
    std::size_t used = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || !(v > 0) || !std::isfinite(v))
      throw InvalidInputError("tolerance '" + item + "': the value must be a positive number");
    v *= scale;
    if (name == "inertia") {
      for (const char* n : {"inertia.1", "inertia.2", "inertia.3"}) out.push_back({n, v});
    } else if (known(name)) {
      out.push_back({name, v});
    } else {
      throw InvalidInputError("tolerance '" + item + "': unknown metric '" + name + "' (known: " + list() + ")");
    }
  }
  if (out.empty()) throw InvalidInputError("no tolerance given (e.g. volume=0.02,inertia=0.05)");
  return out;
}

LevelCheck check_level(const FidelityLevel& level, const std::vector<Tolerance>& tolerances,
                       const std::vector<std::string>& names) {
  LevelCheck c;
  c.target = level.target;
  c.count = level.count;
  if (!level.ok()) {
    c.worst_metric = level.error;
    c.worst_ratio = std::numeric_limits<double>::infinity();
    return c;
  }
  c.passes = true;
  for (const Tolerance& t : tolerances) {
    const auto it = std::find(names.begin(), names.end(), t.metric);
    if (it == names.end()) throw InvalidInputError("check_level: unknown metric '" + t.metric + "'");
    const double e = level.errors[static_cast<std::size_t>(it - names.begin())];
    const double ratio = std::isfinite(e) ? std::abs(e) / t.max_error : std::numeric_limits<double>::infinity();
    if (c.worst_metric.empty() || ratio > c.worst_ratio) {
      c.worst_ratio = ratio;
      c.worst_metric = t.metric;
    }
    if (!(ratio <= 1)) c.passes = false;
  }
  return c;
}

namespace {

/// Smallest n in {lo, lo+step, …, hi} that passes, by bisection then a check of `neighbours` levels below
/// the choice (restarting below any that passes). `hi` is known to pass. Evaluations are memoised.
long search(long lo, long hi, long step, int neighbours, bool probe_coarser, const std::function<bool(long)>& passes) {
  long best = hi;
  long floor = lo - step; // virtual failing level below the range
  for (;;) {
    long fail = floor, pass = best;
    while (pass - fail > step) {
      long mid = fail + ((pass - fail) / step / 2) * step;
      if (mid <= fail) mid = fail + step;
      if (passes(mid)) pass = mid;
      else fail = mid;
    }
    best = pass;
    long lower = 0;
    for (int k = 1; k <= neighbours; ++k) {
      const long n = best - k * step;
      if (n < lo) break;
      if (passes(n)) {
        lower = n;
        break;
      }
    }
    for (long n = (best / 2 / step) * step; probe_coarser && lower == 0 && n >= lo; n = (n / 2 / step) * step) {
      if (n < best - neighbours * step && passes(n)) lower = n;
      if (n == 0) break;
    }
    if (lower == 0) return best;
    best = lower; // a coarser level passes: bisect below it
  }
}

/// `gallop`: the top of the range is not known to pass — try lo, 2·lo, 4·lo, … first (cheap models
/// first; a clump of max_spheres can cost minutes) and bisect between the last failure and the first pass.
Selection run_selection(const SelectionOptions& o, long lo, long hi, long step, bool gallop,
                        const std::function<FidelityLevel(long)>& make, const std::vector<std::string>& names) {
  std::map<long, FidelityLevel> levels;
  std::map<long, LevelCheck> checks;
  auto passes = [&](long n) {
    auto it = checks.find(n);
    if (it == checks.end()) {
      FidelityLevel l = make(n);
      it = checks.emplace(n, check_level(l, o.tolerances, names)).first;
      levels.emplace(n, std::move(l));
    }
    return it->second.passes;
  };
  Selection s;
  long top = hi;
  if (gallop) {
    long n = lo;
    while (!passes(n) && n < hi) n = std::min(hi, 2 * n);
    if (!passes(n)) n = hi + 1;
    top = n;
  }
  if (lo <= hi && top <= hi) {
    s.found = true;
    s.target = search(lo, top, step, o.neighbours, o.probe_coarser, passes);
    if (s.target + step <= hi) s.non_monotone = !passes(s.target + step);
    if (auto it = levels.find(s.target); it != levels.end()) s.level = it->second;
  }
  for (auto& [n, c] : checks) s.evaluations.push_back(c);
  return s;
}

} // namespace

Selection select_faces(const Mesh& mesh, const SelectionOptions& o, const std::vector<double>* given) {
  if (o.tolerances.empty()) throw InvalidInputError("select_faces: no tolerance given");
  const std::vector<std::string> names = fidelity_metric_names(o.fidelity);
  const std::vector<double> original = given ? *given : fidelity_metrics(mesh, o.fidelity);
  const long f0 = static_cast<long>(mesh.num_faces());
  const long lo = std::max<long>(4, o.min_faces + (o.min_faces % 2));
  const long hi = f0 - (f0 % 2);
  Selection s = run_selection(o, lo, hi, 2, false, [&](long n) {
    if (n >= f0) { // the original itself
      FidelityLevel l;
      l.kind = FidelityLevel::Kind::Original;
      l.method = "original";
      l.target = l.count = f0;
      l.values = original;
      l.errors.assign(original.size(), 0.0);
      l.mesh = mesh;
      return l;
    }
    return faces_level(mesh, n, original, o.fidelity);
  }, names);
  if (s.found && s.level.mesh.num_faces() == 0) { // the original was chosen without being evaluated
    s.level.kind = FidelityLevel::Kind::Original;
    s.level.method = "original";
    s.level.target = s.level.count = f0;
    s.level.values = original;
    s.level.errors.assign(original.size(), 0.0);
    s.level.mesh = mesh;
  }
  return s;
}

Selection select_spheres(const Mesh& mesh, ClumpMethod method, const SelectionOptions& o, const std::vector<double>* given) {
  if (o.tolerances.empty()) throw InvalidInputError("select_spheres: no tolerance given");
  const std::vector<std::string> names = fidelity_metric_names(o.fidelity);
  const std::vector<double> original = given ? *given : fidelity_metrics(mesh, o.fidelity);
  return run_selection(o, std::max(1, o.min_spheres), o.max_spheres, 1, true,
                       [&](long n) { return spheres_level(mesh, method, static_cast<int>(n), original, o.fidelity); }, names);
}

SelectionCost selection_cost(const std::vector<long>& selected_counts, long fixed_level) {
  if (fixed_level < 0) throw InvalidInputError("selection_cost: the fixed level must not be negative");
  SelectionCost c;
  c.fixed_level = fixed_level;
  for (long n : selected_counts) {
    if (n < 0) throw InvalidInputError("selection_cost: a selected count is negative");
    c.selected_total += n;
    c.uniform_level = std::max(c.uniform_level, n);
  }
  c.particles = static_cast<long>(selected_counts.size());
  c.fixed_total = fixed_level * c.particles;
  if (fixed_level > 0 && c.particles > 0)
    c.saved = 1.0 - static_cast<double>(c.selected_total) / static_cast<double>(c.fixed_total);
  c.uniform_total = c.uniform_level * c.particles;
  return c;
}

} // namespace grainshape
