// FidelityMetric (fidelity_sweep.h): metrics addressed by identity. The index of each metric, of each
// dimension source, names the metric of that name in fidelity_metric_names and in a sweep's report.
#include <grainshape/core/primitives.h>
#include <grainshape/fidelity/fidelity_sweep.h>

#include <catch2/catch.hpp>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
std::vector<FidelityMetric> all_metrics() {
  std::vector<FidelityMetric> m;
  for (int k = 0; k <= static_cast<int>(FidelityMetric::RoundnessWadell); ++k) m.push_back(static_cast<FidelityMetric>(k));
  return m;
}
} // namespace

TEST_CASE("fidelity metrics: names and positions of every metric and dimension source", "[fidelity][metric]") {
  REQUIRE(all_metrics().size() == 24);
  CHECK(to_string(FidelityMetric::Volume) == "volume");
  CHECK(to_string(FidelityMetric::Inertia3) == "inertia.3");
  CHECK(to_string(FidelityMetric::S) == "S");
  CHECK(to_string(FidelityMetric::KongFonsecaElongation) == "kong_fonseca.elongation");
  CHECK(to_string(FidelityMetric::EffectiveForm) == "effective_form");
  CHECK(to_string(FidelityMetric::RoundnessWadell) == "roundness.wadell");
  CHECK_FALSE(is_per_dimension_source(FidelityMetric::Inertia3));
  CHECK(is_per_dimension_source(FidelityMetric::S));
  CHECK(is_per_dimension_source(FidelityMetric::EffectiveForm));
  CHECK_FALSE(is_per_dimension_source(FidelityMetric::RoundnessWadell));

  FidelityOptions o; // two dimension sources: min_volume, ellipsoid_lsq
  o.roundness = GENERATE(false, true);
  const std::vector<std::string> names = fidelity_metric_names(o);
  std::vector<bool> hit(names.size(), false);
  for (FidelityMetric m : all_metrics()) {
    for (std::size_t s = 0; s < 3; ++s) {
      const int i = fidelity_metric_index(m, o, s);
      INFO(to_string(m) << " source " << s);
      if (m == FidelityMetric::RoundnessWadell) {
        CHECK(i == (o.roundness ? static_cast<int>(names.size()) - 1 : -1));
      } else if (!is_per_dimension_source(m)) {
        CHECK(i == static_cast<int>(m)); // one value, whatever the source
      } else if (s >= o.dimension_sources.size()) {
        CHECK(i == -1);
        continue;
      }
      if (i < 0) continue;
      const std::string expected = is_per_dimension_source(m) && s > 0 ? to_string(o.dimension_sources[s]) + ":" + to_string(m) : to_string(m);
      CHECK(names[static_cast<std::size_t>(i)] == expected);
      hit[static_cast<std::size_t>(i)] = true;
    }
  }
  for (std::size_t i = 0; i < names.size(); ++i) CHECK(hit[i]); // every name is reachable by identity
}

TEST_CASE("fidelity report: values by metric of a 1x2x3 box", "[fidelity][metric]") {
  const Mesh m = box(1, 2, 3);
  FidelityOptions o;
  o.decimate.hausdorff = false;
  const FidelityReport r = fidelity_sweep(m, {}, {}, {}, o);
  REQUIRE(r.dimension_sources == 2);
  CHECK_FALSE(r.roundness);
  for (FidelityMetric k : all_metrics())
    for (std::size_t s = 0; s < 2; ++s)
      if (r.index(k, s) >= 0) CHECK(r.index(k, s) == fidelity_metric_index(k, o, s));
  CHECK(r.index(FidelityMetric::RoundnessWadell) == -1);
  const std::vector<double>& v = r.levels.front().values;
  auto at = [&](FidelityMetric k, std::size_t s = 0) { return v[static_cast<std::size_t>(r.index(k, s))]; };
  CHECK(r.index(FidelityMetric::L) == r.metric_index("L"));
  CHECK(r.index(FidelityMetric::L, 1) == r.metric_index("ellipsoid_lsq:L"));
  CHECK_THAT(at(FidelityMetric::Volume), WithinRel(6.0, 1e-12));
  CHECK_THAT(at(FidelityMetric::Area), WithinRel(22.0, 1e-12));
  CHECK_THAT(at(FidelityMetric::Convexity), WithinAbs(1.0, 1e-12));
  CHECK_THAT(at(FidelityMetric::Inertia1), WithinRel(6.0 * (1 + 4) / 12, 1e-12)); // about the 3-long axis
  CHECK_THAT(at(FidelityMetric::Inertia3), WithinRel(6.0 * (4 + 9) / 12, 1e-12));
  CHECK_THAT(at(FidelityMetric::S), WithinRel(1.0, 1e-9)); // the minimal-volume box is the box
  CHECK_THAT(at(FidelityMetric::I), WithinRel(2.0, 1e-9));
  CHECK_THAT(at(FidelityMetric::L), WithinRel(3.0, 1e-9));
  CHECK_THAT(at(FidelityMetric::ZinggFlatness), WithinRel(0.5, 1e-9));        // S/I
  CHECK_THAT(at(FidelityMetric::ZinggElongation), WithinRel(2.0 / 3.0, 1e-9)); // I/L
}
