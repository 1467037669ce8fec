// analysis: the per-particle pipeline and its JSON (analysis/analyse_particle.h, particle_json.h,
// docs/analysis.md).
#include "bindings.h"

#include <grainshape/analysis/analyse_particle.h>
#include <grainshape/analysis/particle_json.h>

namespace grainshape::python {

void bind_analysis(py::module_& m) {
  py::class_<RoundnessAnalysisOptions>(m, "RoundnessAnalysisOptions")
      .def(py::init<>())
      .def_readwrite("enabled", &RoundnessAnalysisOptions::enabled)
      .def_readwrite("curvature", &RoundnessAnalysisOptions::curvature)
      .def_readwrite("roundness", &RoundnessAnalysisOptions::roundness)
      .def_readwrite("angularity", &RoundnessAnalysisOptions::angularity);
  py::class_<ParticleAnalysisOptions>(m, "ParticleAnalysisOptions", "analysis/analyse_particle.h; C++ defaults")
      .def(py::init<>())
      .def_readwrite("check", &ParticleAnalysisOptions::check)
      .def_readwrite("mass", &ParticleAnalysisOptions::mass)
      .def_readwrite("strict", &ParticleAnalysisOptions::strict)
      .def_readwrite("form", &ParticleAnalysisOptions::form)
      .def_readwrite("roundness", &ParticleAnalysisOptions::roundness)
      .def_readwrite("roughness", &ParticleAnalysisOptions::roughness)
      .def_readwrite("keep_surface", &ParticleAnalysisOptions::keep_surface);

  py::class_<RoundnessAnalysis>(m, "RoundnessAnalysis")
      .def_readonly("curvature", &RoundnessAnalysis::curvature)
      .def_readonly("summary", &RoundnessAnalysis::summary)
      .def_readonly("skipped", &RoundnessAnalysis::skipped)
      .def_readonly("roundness", &RoundnessAnalysis::roundness)
      .def_readonly("angularity_kong_fonseca", &RoundnessAnalysis::angularity_kong_fonseca)
      .def_readonly("harkness_zervos", &RoundnessAnalysis::harkness_zervos);
  py::class_<ParticleAnalysis>(m, "ParticleAnalysis", "analyse_particle's result; fields absent are None")
      .def_readonly("source", &ParticleAnalysis::source)
      .def_readonly("name", &ParticleAnalysis::name)
      .def_readonly("check", &ParticleAnalysis::check)
      .def_readonly("repair", &ParticleAnalysis::repair)
      .def_readonly("reoriented", &ParticleAnalysis::reoriented)
      .def_readonly("mass", &ParticleAnalysis::mass)
      .def_readonly("hull", &ParticleAnalysis::hull)
      .def_readonly("form", &ParticleAnalysis::form)
      .def_readonly("form_error", &ParticleAnalysis::form_error)
      .def_readonly("roundness", &ParticleAnalysis::roundness)
      .def_readonly("roughness", &ParticleAnalysis::roughness)
      .def_readonly("surface", &ParticleAnalysis::surface)
      .def_readonly("error", &ParticleAnalysis::error)
      .def_property_readonly("ok", &ParticleAnalysis::ok)
      .def_property_readonly("label", &ParticleAnalysis::label);

  m.def("analyse_particle", &analyse_particle, py::arg("particle"), py::arg("options") = ParticleAnalysisOptions{},
        release_gil());
  m.def("analyse_repaired", &analyse_repaired, py::arg("particle"), py::arg("options") = ParticleAnalysisOptions{},
        py::arg("repair_options") = RepairOptions{}, release_gil());
  m.def("particle_json", &particle_json, py::arg("analysis"), py::arg("options"), py::arg("error_message") = "",
        release_gil(), "The particle's JSON object, as grainshape info/characterise write it (compact)");
  m.def("solid_problems", &solid_problems, py::arg("check"));
}

} // namespace grainshape::python
