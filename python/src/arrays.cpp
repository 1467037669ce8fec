// numpy arrays in: checked here, so that a wrong shape, dtype, layout or value is a ValueError naming
// the array, never undefined behaviour in the library (docs/python.md, "Arrays").
#include "bindings.h"

#include <cmath>
#include <limits>
#include <string>

namespace grainshape::python {

namespace {

py::array as_array(const py::handle& h, const std::string& what) {
  // Lists and tuples are fine too: numpy makes them arrays (C-contiguous).
  py::array a = py::array::ensure(h);
  if (!a || std::string("biufc").find(a.dtype().kind()) == std::string::npos)
    throw InvalidInputError(what + ": expected a numeric array, got " +
                            std::string(py::str(py::type::of(h).attr("__name__"))));
  return a;
}

void require_shape(const py::array& a, int ndim, py::ssize_t cols, const std::string& what, const char* rows = "n") {
  if (a.ndim() != ndim || (cols > 0 && a.shape(ndim - 1) != cols)) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
    shape += a.ndim() == 1 ? ",)" : ")";
    throw InvalidInputError(
        what + ": expected shape " +
        (ndim == 2 ? "(" + std::string(rows) + ", " + std::to_string(cols) + ")" : "(" + std::string(rows) + ",)") +
        ", got " + shape);
  }
  if (!(a.flags() & py::array::c_style))
    throw InvalidInputError(
        what + ": array is not C-contiguous (a transposed or sliced view); pass numpy.ascontiguousarray(" + what + ")");
}

char dtype_kind(const py::array& a) { return a.dtype().kind(); }

} // namespace

Vertices vertices_from_array(const py::handle& h, const std::string& what) {
  const py::array a = as_array(h, what);
  require_shape(a, 2, 3, what);
  const char k = dtype_kind(a);
  if (k != 'f' && k != 'i' && k != 'u')
    throw InvalidInputError(what + ": expected real numbers (float64), got dtype " + std::string(py::str(a.dtype())));
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  Vertices V(d.shape(0), 3);
  const double* p = d.data();
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    for (int j = 0; j < 3; ++j) {
      const double x = p[3 * i + j];
      if (!std::isfinite(x))
        throw InvalidInputError(what + ": row " + std::to_string(i) + " holds a non-finite value (" +
                                std::to_string(x) + ")");
      V(i, j) = x;
    }
  return V;
}

Triangles triangles_from_array(const py::handle& h, Eigen::Index vertices, const std::string& what) {
  const py::array a = as_array(h, what);
  require_shape(a, 2, 3, what, "m");
  const char k = dtype_kind(a);
  if (k != 'i' && k != 'u')
    throw InvalidInputError(what + ": expected integer vertex indices (int32 or int64), got dtype " +
                            std::string(py::str(a.dtype())));
  const auto d = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  if (k == 'u' && a.itemsize() == 8) {
    // uint64 values above INT64_MAX would wrap in the cast; compare as unsigned first.
    const auto u = py::array_t<unsigned long long, py::array::c_style>::ensure(a);
    for (py::ssize_t i = 0; i < u.size(); ++i)
      if (u.data()[i] >= static_cast<unsigned long long>(vertices))
        throw InvalidInputError(what + ": face " + std::to_string(i / 3) + " has vertex index " +
                                std::to_string(u.data()[i]) + ", outside [0, " + std::to_string(vertices) + ")");
  }
  Triangles F(d.shape(0), 3);
  const long long* p = d.data();
  for (Eigen::Index i = 0; i < F.rows(); ++i)
    for (int j = 0; j < 3; ++j) {
      const long long v = p[3 * i + j];
      if (v < 0 || v >= vertices)
        throw InvalidInputError(what + ": face " + std::to_string(i) + " has vertex index " + std::to_string(v) +
                                ", outside [0, " + std::to_string(vertices) + ")");
      F(i, j) = static_cast<int>(v);
    }
  return F;
}

Eigen::VectorXd vector_from_array(const py::handle& h, Eigen::Index rows, const std::string& what) {
  const py::array a = as_array(h, what);
  require_shape(a, 1, 0, what);
  const char k = dtype_kind(a);
  if (k != 'f' && k != 'i' && k != 'u')
    throw InvalidInputError(what + ": expected real numbers (float64), got dtype " + std::string(py::str(a.dtype())));
  if (rows >= 0 && a.shape(0) != rows)
    throw InvalidInputError(what + ": expected " + std::to_string(rows) + " values, got " + std::to_string(a.shape(0)));
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  Eigen::VectorXd v(d.shape(0));
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    v(i) = d.data()[i];
    if (!std::isfinite(v(i)))
      throw InvalidInputError(what + ": value " + std::to_string(i) + " is not finite (" + std::to_string(v(i)) + ")");
  }
  return v;
}

} // namespace grainshape::python
