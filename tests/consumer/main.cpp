// Links one grainshape module from an installed package (tests/consumer/CMakeLists.txt) and checks
// analytic values of a 2×3×4 box: its volume is 24 and its largest orientation-tensor eigenvalue
// ab/(ab+bc+ca) = 12/26 (form); the export registry lists its targets (export); its analysis
// has the same volume and a minimal box of 2×3×4 (analysis).
#include <grainshape/core/mass_properties.h>
#include <grainshape/core/primitives.h>

#if defined(CONSUMER_FORM)
#include <grainshape/form/orientation_tensor.h>
#elif defined(CONSUMER_EXPORT)
#include <grainshape/export/targets.h>
#elif defined(CONSUMER_ANALYSIS)
#include <grainshape/analysis/analyse_particle.h>
#endif

#include <cmath>
#include <cstdio>

int main() {
  const grainshape::Mesh box = grainshape::box(2.0, 3.0, 4.0, 2);
  const auto props = grainshape::mass_properties(box);
  bool ok = std::abs(props.volume - 24.0) < 1e-12;
#if defined(CONSUMER_FORM)
  const auto tensor = grainshape::surface_orientation_tensor(box);
  std::printf("volume %.15g, f1 %.15g\n", props.volume, tensor.eigenvalues(0));
  ok = ok && std::abs(tensor.eigenvalues(0) - 12.0 / 26.0) < 1e-12;
#elif defined(CONSUMER_EXPORT)
  std::printf("volume %.15g, export targets %zu\n", props.volume, grainshape::export_targets().size());
  ok = ok && !grainshape::export_targets().empty();
#elif defined(CONSUMER_ANALYSIS)
  grainshape::ParticleAnalysisOptions o;
  o.form = grainshape::CharacteriseOptions{};
  o.roundness.enabled = false;
  const grainshape::ParticleAnalysis a = grainshape::analyse_particle({"", "box", box}, o);
  const auto* b = a.form ? a.form->find(grainshape::ObbMethod::MinVolume) : nullptr;
  std::printf("volume %.15g, box %.15g\n", a.mass ? a.mass->volume : 0.0, b && b->ok() ? b->value->extents[2] : 0.0);
  ok = ok && a.ok() && a.mass && std::abs(a.mass->volume - 24.0) < 1e-12 && b && b->ok() &&
       std::abs(b->value->extents[2] - 4.0) < 1e-9;
#endif
  return ok ? 0 : 1;
}
