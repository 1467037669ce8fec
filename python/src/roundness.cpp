// roundness: curvature, Wadell/Wentworth roundness, Kong–Fonseca and Harkness–Zervos angularity
// (docs/roundness.md).
#include "bindings.h"

#include <grainshape/form/characterise.h>
#include <grainshape/roundness/angularity.h>
#include <grainshape/roundness/curvature.h>
#include <grainshape/roundness/roundness.h>

namespace grainshape::python {

void bind_roundness(py::module_& m) {
  named_enum<OverlapMethod>(m, "OverlapMethod",
                            {{"cones", OverlapMethod::Cones}, {"corefinement", OverlapMethod::Corefinement}});
  named_enum<CurvatureEstimator>(m, "CurvatureEstimator",
                                 {{"meyer", CurvatureEstimator::Meyer}, {"jet", CurvatureEstimator::Jet}});
  py::class_<CurvatureOptions>(m, "CurvatureOptions")
      .def(py::init<>())
      .def_readwrite("estimator", &CurvatureOptions::estimator)
      .def_readwrite("jet_degree", &CurvatureOptions::jet_degree)
      .def_readwrite("jet_rings", &CurvatureOptions::jet_rings)
      .def_readwrite("jet_radius", &CurvatureOptions::jet_radius);
  py::class_<Curvature>(m, "Curvature", "Per-vertex and per-face curvatures (roundness/curvature.h)")
      .def_readonly("estimator", &Curvature::estimator)
      .def_readonly("H", &Curvature::H)
      .def_readonly("K", &Curvature::K)
      .def_readonly("k1", &Curvature::k1)
      .def_readonly("k2", &Curvature::k2)
      .def_readonly("normal", &Curvature::normal)
      .def_readonly("d1", &Curvature::d1)
      .def_readonly("d2", &Curvature::d2)
      .def_readonly("vertex_area", &Curvature::vertex_area)
      .def_readonly("face_H", &Curvature::face_H)
      .def_readonly("face_K", &Curvature::face_K)
      .def_readonly("face_k1", &Curvature::face_k1)
      .def_readonly("face_k2", &Curvature::face_k2);
  py::class_<CurvatureStats>(m, "CurvatureStats")
      .def_readonly("mean", &CurvatureStats::mean)
      .def_readonly("min", &CurvatureStats::min)
      .def_readonly("p05", &CurvatureStats::p05)
      .def_readonly("p50", &CurvatureStats::p50)
      .def_readonly("p95", &CurvatureStats::p95)
      .def_readonly("max", &CurvatureStats::max);
  py::class_<CurvatureSummary>(m, "CurvatureSummary")
      .def_readonly("estimator", &CurvatureSummary::estimator)
      .def_readonly("H", &CurvatureSummary::H)
      .def_readonly("K", &CurvatureSummary::K)
      .def_readonly("k1", &CurvatureSummary::k1)
      .def_readonly("k2", &CurvatureSummary::k2)
      .def_readonly("total_K", &CurvatureSummary::total_K)
      .def_readonly("total_H", &CurvatureSummary::total_H)
      .def_readonly("area", &CurvatureSummary::area);
  m.def("compute_curvature", &compute_curvature, py::arg("mesh"), py::arg("options") = CurvatureOptions{},
        release_gil());
  m.def("summarise", &summarise, py::arg("curvature"), release_gil());

  py::class_<RoundnessOptions>(m, "RoundnessOptions")
      .def(py::init<>())
      .def_readwrite("inscribed_radius", &RoundnessOptions::inscribed_radius)
      .def_readwrite("inscribed", &RoundnessOptions::inscribed)
      .def_readwrite("corner_tolerance", &RoundnessOptions::corner_tolerance)
      .def_readwrite("min_corner_vertices", &RoundnessOptions::min_corner_vertices);
  py::class_<Corner>(m, "Corner")
      .def_readonly("vertices", &Corner::vertices)
      .def_readonly("area", &Corner::area)
      .def_readonly("radius", &Corner::radius)
      .def_readonly("max_k1", &Corner::max_k1)
      .def_readonly("centroid", &Corner::centroid);
  py::class_<Roundness>(m, "Roundness")
      .def_readonly("inscribed_radius", &Roundness::inscribed_radius)
      .def_readonly("corners", &Roundness::corners)
      .def_readonly("wadell", &Roundness::wadell)
      .def_readonly("wentworth", &Roundness::wentworth);
  m.def("roundness", &roundness, py::arg("mesh"), py::arg("curvature"), py::arg("options") = RoundnessOptions{},
        release_gil());
  m.def("kong_fonseca_angularity", &kong_fonseca_angularity, py::arg("mesh"), py::arg("curvature"),
        py::arg("inscribed_radius"), py::arg("tolerance") = 0.05, release_gil());

  py::class_<HarknessZervosOptions>(m, "HarknessZervosOptions")
      .def(py::init<>())
      .def_readwrite("ellipsoid", &HarknessZervosOptions::ellipsoid)
      .def_readwrite("ellipsoid_subdivisions", &HarknessZervosOptions::ellipsoid_subdivisions)
      .def_readwrite("method", &HarknessZervosOptions::method);
  py::class_<HarknessZervosAngularity>(m, "HarknessZervosAngularity")
      .def_readonly("angularity", &HarknessZervosAngularity::angularity)
      .def_readonly("overlap_ratio", &HarknessZervosAngularity::overlap_ratio)
      .def_readonly("overlap_volume", &HarknessZervosAngularity::overlap_volume)
      .def_readonly("ellipsoid_volume", &HarknessZervosAngularity::ellipsoid_volume)
      .def_readonly("ellipsoid", &HarknessZervosAngularity::ellipsoid)
      .def_readonly("method", &HarknessZervosAngularity::method);
  m.def("harkness_zervos_angularity", &harkness_zervos_angularity, py::arg("mesh"),
        py::arg("options") = HarknessZervosOptions{}, release_gil());
  m.def("intersection_volume", &intersection_volume, py::arg("a"), py::arg("b"), release_gil());

  method_result<MethodResult<Curvature>>(m, "CurvatureResult");
  method_result<MethodResult<Roundness>>(m, "RoundnessResult");
  method_result<MethodResult<HarknessZervosAngularity>>(m, "HarknessZervosResult");
}

} // namespace grainshape::python
