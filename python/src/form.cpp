// form: options and functions (docs/form.md).
#include "bindings.h"

#include <grainshape/form/characterise.h>

namespace grainshape::python {

void bind_form(py::module_& m) {
  py::class_<ObbOptions>(m, "ObbOptions")
      .def(py::init<>())
      .def_readwrite("method", &ObbOptions::method)
      .def_readwrite("seed", &ObbOptions::seed)
      .def_readwrite("relative_tolerance", &ObbOptions::relative_tolerance)
      .def_readwrite("work_budget", &ObbOptions::work_budget);
  py::class_<EllipsoidOptions>(m, "EllipsoidOptions")
      .def(py::init<>())
      .def_readwrite("method", &EllipsoidOptions::method)
      .def_readwrite("mvee_tolerance", &EllipsoidOptions::mvee_tolerance)
      .def_readwrite("max_iterations", &EllipsoidOptions::max_iterations);
  py::class_<InscribedOptions>(m, "InscribedOptions")
      .def(py::init<>())
      .def_readwrite("method", &InscribedOptions::method)
      .def_readwrite("voxels_along_longest", &InscribedOptions::voxels_along_longest)
      .def_readwrite("relative_gap", &InscribedOptions::relative_gap)
      .def_readwrite("max_samples", &InscribedOptions::max_samples);
  py::class_<CharacteriseOptions>(m, "CharacteriseOptions", "form/characterise.h; defaults as in C++")
      .def(py::init<>())
      .def_readwrite("obb_methods", &CharacteriseOptions::obb_methods)
      .def_readwrite("ellipsoid_methods", &CharacteriseOptions::ellipsoid_methods)
      .def_readwrite("dimension_sources", &CharacteriseOptions::dimension_sources)
      .def_readwrite("bounding_sphere", &CharacteriseOptions::bounding_sphere)
      .def_readwrite("inscribed_sphere", &CharacteriseOptions::inscribed_sphere)
      .def_readwrite("orientation_tensor", &CharacteriseOptions::orientation_tensor)
      .def_readwrite("mass", &CharacteriseOptions::mass)
      .def_readwrite("obb", &CharacteriseOptions::obb)
      .def_readwrite("ellipsoid", &CharacteriseOptions::ellipsoid)
      .def_readwrite("inscribed", &CharacteriseOptions::inscribed)
      .def_readwrite("reorient_inward", &CharacteriseOptions::reorient_inward)
      .def_readwrite("from_vertices", &CharacteriseOptions::from_vertices);

  m.def("characterise", py::overload_cast<const Mesh&, const CharacteriseOptions&>(&characterise), py::arg("mesh"),
        py::arg("options") = CharacteriseOptions{}, release_gil());
  m.def("oriented_bounding_box", &oriented_bounding_box, py::arg("mesh"), py::arg("options") = ObbOptions{},
        release_gil());
  m.def("fit_ellipsoid", &fit_ellipsoid, py::arg("mesh"), py::arg("options") = EllipsoidOptions{}, release_gil());
  m.def("minimal_bounding_sphere", py::overload_cast<const Mesh&>(&minimal_bounding_sphere), py::arg("mesh"),
        release_gil());
  m.def("maximal_inscribed_sphere", &maximal_inscribed_sphere, py::arg("mesh"), py::arg("options") = InscribedOptions{},
        release_gil());
  m.def("surface_orientation_tensor", &surface_orientation_tensor, py::arg("mesh"), release_gil());
  m.def(
      "form_indices",
      [](double S, double I, double L) {
        return form_indices(FormDimensions{S, I, L});
      },
      py::arg("S"), py::arg("I"), py::arg("L"),
      "Every index of S ≤ I ≤ L; InvalidInputError for unsorted or non-positive dimensions");
  m.def("wadell_sphericity", &wadell_sphericity, py::arg("volume"), py::arg("area"));
}

} // namespace grainshape::python
