// fidelity: decimation, Hausdorff distance, the fidelity sweep and shape points (docs/fidelity.md).
#include "bindings.h"

#include <grainshape/fidelity/decimate.h>
#include <grainshape/fidelity/fidelity_select.h>
#include <grainshape/fidelity/fidelity_sweep.h>
#include <grainshape/fidelity/hausdorff.h>
#include <grainshape/fidelity/shape_distribution.h>

#include <optional>

namespace grainshape::python {

void bind_fidelity(py::module_& m) {
  named_enum<DecimatePolicy>(m, "DecimatePolicy",
                             {{"garland_heckbert", DecimatePolicy::GarlandHeckbert},
                              {"probabilistic", DecimatePolicy::ProbabilisticGarlandHeckbert},
                              {"lindstrom_turk", DecimatePolicy::LindstromTurk},
                              {"quadric_volume", DecimatePolicy::GarlandHeckbertVolume}});
  py::class_<DecimateOptions>(m, "DecimateOptions")
      .def(py::init<>())
      .def_readwrite("target_faces", &DecimateOptions::target_faces)
      .def_readwrite("max_error", &DecimateOptions::max_error)
      .def_readwrite("convex", &DecimateOptions::convex)
      .def_readwrite("isochoric", &DecimateOptions::isochoric)
      .def_readwrite("policy", &DecimateOptions::policy)
      .def_readwrite("hausdorff", &DecimateOptions::hausdorff)
      .def_readwrite("hausdorff_relative_error", &DecimateOptions::hausdorff_relative_error);
  py::class_<DecimateResult>(m, "DecimateResult")
      .def_readonly("mesh", &DecimateResult::mesh)
      .def_readonly("faces_before", &DecimateResult::faces_before)
      .def_readonly("faces", &DecimateResult::faces)
      .def_readonly("target_reached", &DecimateResult::target_reached)
      .def_readonly("collapses", &DecimateResult::collapses)
      .def_readonly("volume_before", &DecimateResult::volume_before)
      .def_readonly("volume_simplified", &DecimateResult::volume_simplified)
      .def_readonly("volume", &DecimateResult::volume)
      .def_readonly("volume_change", &DecimateResult::volume_change)
      .def_readonly("area_before", &DecimateResult::area_before)
      .def_readonly("area", &DecimateResult::area)
      .def_readonly("scale", &DecimateResult::scale)
      .def_readonly("hausdorff", &DecimateResult::hausdorff)
      .def_readonly("hausdorff_to_input", &DecimateResult::hausdorff_to_input)
      .def_readonly("hausdorff_from_input", &DecimateResult::hausdorff_from_input);
  m.def("decimate", &decimate, py::arg("mesh"), py::arg("options"), release_gil());

  py::class_<HausdorffDistance>(m, "HausdorffDistance")
      .def_readonly("symmetric", &HausdorffDistance::symmetric)
      .def_readonly("a_to_b", &HausdorffDistance::a_to_b)
      .def_readonly("b_to_a", &HausdorffDistance::b_to_a)
      .def_readonly("error_bound", &HausdorffDistance::error_bound);
  m.def("hausdorff_distance", &hausdorff_distance, py::arg("a"), py::arg("b"), py::arg("relative_error") = 1e-4,
        release_gil());

  py::class_<FidelityOptions>(m, "FidelityOptions")
      .def(py::init<>())
      .def_readwrite("dimension_sources", &FidelityOptions::dimension_sources)
      .def_readwrite("roundness", &FidelityOptions::roundness)
      .def_readwrite("decimate", &FidelityOptions::decimate)
      .def_readwrite("clump_surface_resolution", &FidelityOptions::clump_surface_resolution);
  py::class_<FidelityLevel> level(m, "FidelityLevel");
  named_enum<FidelityLevel::Kind>(level, "Kind",
                                  {{"original", FidelityLevel::Kind::Original},
                                   {"hull", FidelityLevel::Kind::ConvexHull},
                                   {"faces", FidelityLevel::Kind::Faces},
                                   {"spheres", FidelityLevel::Kind::Spheres}});
  level.def_readonly("kind", &FidelityLevel::kind)
      .def_readonly("method", &FidelityLevel::method)
      .def_readonly("target", &FidelityLevel::target)
      .def_readonly("count", &FidelityLevel::count)
      .def_readonly("values", &FidelityLevel::values)
      .def_readonly("errors", &FidelityLevel::errors)
      .def_readonly("hausdorff", &FidelityLevel::hausdorff)
      .def_readonly("volume_change", &FidelityLevel::volume_change)
      .def_readonly("mesh", &FidelityLevel::mesh)
      .def_readonly("clump", &FidelityLevel::clump)
      .def_readonly("error", &FidelityLevel::error)
      .def_property_readonly("ok", &FidelityLevel::ok);
  py::class_<FidelityReport>(m, "FidelityReport")
      .def_readonly("metric_names", &FidelityReport::metric_names)
      .def_readonly("levels", &FidelityReport::levels)
      .def("metric_index", &FidelityReport::metric_index, py::arg("name"));
  m.def("fidelity_sweep", &fidelity_sweep, py::arg("mesh"), py::arg("faces"), py::arg("spheres"), py::arg("methods"),
        py::arg("options") = FidelityOptions{}, release_gil());
  m.def("fidelity_metric_names", &fidelity_metric_names, py::arg("options") = FidelityOptions{});

  py::class_<ShapePoint>(m, "ShapePoint")
      .def(py::init([](double F, double E, double C, double size) {
             return ShapePoint{F, E, C, size};
           }),
           py::arg("flatness"), py::arg("elongation"), py::arg("compactness"), py::arg("size") = 0.0)
      .def_readonly("flatness", &ShapePoint::flatness)
      .def_readonly("elongation", &ShapePoint::elongation)
      .def_readonly("compactness", &ShapePoint::compactness)
      .def_readonly("size", &ShapePoint::size);
  m.def(
      "shape_point",
      [](double S, double I, double L) {
        return shape_point(FormDimensions{S, I, L});
      },
      py::arg("S"), py::arg("I"), py::arg("L"));
  m.def("ternary_bin", &ternary_bin, py::arg("flatness"), py::arg("elongation"), py::arg("compactness"),
        py::arg("bins_per_side"));
  m.def("ternary_emd", &ternary_emd, py::arg("p"), py::arg("q"), py::arg("bins_per_side"), release_gil());
  py::class_<Tolerance>(m, "Tolerance", "|error| of metric must not exceed max_error (fidelity/fidelity_select.h)")
      .def(py::init([](std::string metric, double max_error) { return Tolerance{std::move(metric), max_error}; }),
           py::arg("metric"), py::arg("max_error"))
      .def_readwrite("metric", &Tolerance::metric)
      .def_readwrite("max_error", &Tolerance::max_error)
      .def("__repr__", [](const Tolerance& t) {
        return "<grainshape.fidelity.Tolerance " + t.metric + "=" + std::to_string(t.max_error) + ">";
      });
  m.def("parse_tolerances", &parse_tolerances, py::arg("spec"), py::arg("metric_names"),
        "'volume=0.02,inertia=5%,angelidakis.flatness=0.02' → [Tolerance] (the CLI's --tol)");
  py::class_<LevelCheck>(m, "LevelCheck")
      .def_readonly("target", &LevelCheck::target)
      .def_readonly("count", &LevelCheck::count)
      .def_readonly("passes", &LevelCheck::passes)
      .def_readonly("worst_metric", &LevelCheck::worst_metric)
      .def_readonly("worst_ratio", &LevelCheck::worst_ratio);
  m.def("check_level", &check_level, py::arg("level"), py::arg("tolerances"), py::arg("metric_names"));
  py::class_<SelectionOptions>(m, "SelectionOptions")
      .def(py::init<>())
      .def_readwrite("tolerances", &SelectionOptions::tolerances)
      .def_readwrite("min_faces", &SelectionOptions::min_faces)
      .def_readwrite("min_spheres", &SelectionOptions::min_spheres)
      .def_readwrite("max_spheres", &SelectionOptions::max_spheres)
      .def_readwrite("neighbours", &SelectionOptions::neighbours)
      .def_readwrite("probe_coarser", &SelectionOptions::probe_coarser)
      .def_readwrite("fidelity", &SelectionOptions::fidelity);
  py::class_<Selection>(m, "Selection", "The fewest faces or spheres within the tolerances")
      .def_readonly("found", &Selection::found)
      .def_readonly("target", &Selection::target)
      .def_readonly("level", &Selection::level)
      .def_readonly("evaluations", &Selection::evaluations)
      .def_readonly("non_monotone", &Selection::non_monotone);
  // `original`: the input's fidelity_metrics for options.fidelity (e.g. a sweep's original level), or None.
  m.def(
      "select_faces",
      [](const Mesh& mesh, const SelectionOptions& o, const std::optional<std::vector<double>>& original) {
        return select_faces(mesh, o, original ? &*original : nullptr);
      },
      py::arg("mesh"), py::arg("options"), py::arg("original") = py::none(), release_gil());
  m.def(
      "select_spheres",
      [](const Mesh& mesh, ClumpMethod method, const SelectionOptions& o,
         const std::optional<std::vector<double>>& original) {
        return select_spheres(mesh, method, o, original ? &*original : nullptr);
      },
      py::arg("mesh"), py::arg("method"), py::arg("options"), py::arg("original") = py::none(), release_gil());
  py::class_<SelectionCost>(m, "SelectionCost")
      .def_readonly("particles", &SelectionCost::particles)
      .def_readonly("selected_total", &SelectionCost::selected_total)
      .def_readonly("fixed_level", &SelectionCost::fixed_level)
      .def_readonly("fixed_total", &SelectionCost::fixed_total)
      .def_readonly("saved", &SelectionCost::saved)
      .def_readonly("uniform_level", &SelectionCost::uniform_level)
      .def_readonly("uniform_total", &SelectionCost::uniform_total);
  m.def("selection_cost", &selection_cost, py::arg("selected_counts"), py::arg("fixed_level"));
  m.def("fidelity_metrics", py::overload_cast<const Mesh&, const FidelityOptions&>(&fidelity_metrics), py::arg("mesh"),
        py::arg("options") = FidelityOptions{}, release_gil());
}

} // namespace grainshape::python
