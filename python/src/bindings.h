#pragma once
/// \file bindings.h
/// Shared pieces of the pybind11 bindings (docs/python.md): one bind_<module> function per C++ module,
/// each in its own translation unit, the numpy conversions of meshes and clumps, and the helpers that
/// give every enum its library name (ObbMethod "min_volume") and a constructor from that string.

#include <grainshape/core/exceptions.h>
#include <grainshape/core/mesh.h>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <initializer_list>
#include <string>

namespace grainshape::python {

namespace py = pybind11;

/// Heavy calls run without the GIL, so that threads over particles run in parallel (docs/python.md,
/// "Threads"). Arguments are converted before and results after, with the GIL held.
using release_gil = py::call_guard<py::gil_scoped_release>;

void bind_exceptions(py::module_& m);
void bind_core(py::module_& m);
void bind_core_mesh(py::module_& m);
void bind_form(py::module_& m);
void bind_form_results(py::module_& m);
void bind_roundness(py::module_& m);
void bind_roughness(py::module_& m);
void bind_clump(py::module_& m);
void bind_export(py::module_& m);
void bind_imaging(py::module_& m);
void bind_fidelity(py::module_& m);
void bind_analysis(py::module_& m);
void bind_sample(py::module_& analysis, py::module_& imaging);

/// An n×3 array of finite reals (any real dtype, converted to float64), C-contiguous.
/// \throw InvalidInputError (a ValueError in Python) naming `what`: wrong rank or shape, not a real dtype,
///        not contiguous, a non-finite value (its row).
Vertices vertices_from_array(const py::handle& array, const std::string& what);
/// An m×3 array of integer indices in [0, vertices), C-contiguous. \throw InvalidInputError as above.
Triangles triangles_from_array(const py::handle& array, Eigen::Index vertices, const std::string& what);
/// A 1-D or 2-D float64 array of `rows` values (for radii, heights): finite unless allow_nan.
Eigen::VectorXd vector_from_array(const py::handle& array, Eigen::Index rows, const std::string& what);

/// A read-only numpy view of a row-major matrix owned by `owner` (kept alive by the view).
template <class Matrix>
py::array readonly_view(const Matrix& m, const py::handle& owner) {
  using Scalar = typename Matrix::Scalar;
  py::array_t<Scalar> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())},
                        {static_cast<py::ssize_t>(sizeof(Scalar) * m.cols()), static_cast<py::ssize_t>(sizeof(Scalar))},
                        m.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// py::enum_ with the library's value names, a constructor from such a name (so an option field also
/// takes "min_volume"; InvalidInputError listing the names otherwise); `.name` is that name.
template <class E>
py::enum_<E> named_enum(py::handle scope, const char* name, std::initializer_list<std::pair<const char*, E>> values,
                        const char* doc = "") {
  py::enum_<E> e(scope, name, doc);
  std::string known;
  for (const auto& [n, v] : values) {
    e.value(n, v);
    known += (known.empty() ? "" : ", ") + std::string(n);
  }
  const std::string type_name = name;
  e.def(py::init([type_name, known](const std::string& s) {
          const py::dict members = py::type::of<E>().attr("__members__");
          if (!members.contains(s))
            throw InvalidInputError(type_name + ": unknown name '" + s + "' (known: " + known + ")");
          return members[py::str(s)].template cast<E>();
        }),
        py::arg("name"));
  py::implicitly_convertible<py::str, E>();
  return e;
}

/// MethodResult<T> (form/characterise.h): `value` (None on failure), `error`, `ok`.
template <class R>
py::class_<R> method_result(py::handle scope, const char* name) {
  py::class_<R> c(scope, name);
  c.def_readonly("value", &R::value)
      .def_readonly("error", &R::error)
      .def_property_readonly("ok", &R::ok)
      .def("__bool__", &R::ok);
  return c;
}

} // namespace grainshape::python
