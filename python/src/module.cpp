// grainshape._grainshape: one submodule per C++ module (docs/python.md, "Modules"); the pure-Python
// package grainshape (python/grainshape/__init__.py) builds the pythonic calls on top.
#include "bindings.h"

namespace grainshape::python {

void bind_exceptions(py::module_& m) {
  // Python's hierarchy mirrors core/exceptions.h; InvalidInputError is also a ValueError and IOError an
  // OSError, so that callers catching the built-in types catch ours.
  auto make = [&m](const char* name, py::handle bases, const char* doc) {
    const std::string qualified = std::string("grainshape.") + name;
    PyObject* t = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
    if (!t) throw py::error_already_set();
    m.attr(name) = py::handle(t); // the module keeps the reference for the process's life
    return t;
  };
  static PyObject* error = make("Error", PyExc_Exception, "Base of every grainshape error (core/exceptions.h).");
  static PyObject* invalid = make("InvalidInputError", py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)),
                                  "Something unusable was passed (empty mesh, NaN coordinates, bad option value).");
  static PyObject* io = make("IOError", py::make_tuple(py::handle(error), py::handle(PyExc_OSError)),
                             "A file could not be read or written, or its content is malformed.");
  static PyObject* topology =
      make("TopologyError", error,
           "The mesh's connectivity does not allow the operation (open, non-manifold, inconsistently oriented).");
  static PyObject* solver =
      make("SolverError", error, "A numerical method failed (no convergence, degenerate configuration).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInputError& e) {
      PyErr_SetString(invalid, e.what());
    } catch (const IOError& e) {
      PyErr_SetString(io, e.what());
    } catch (const TopologyError& e) {
      PyErr_SetString(topology, e.what());
    } catch (const SolverError& e) {
      PyErr_SetString(solver, e.what());
    } catch (const Error& e) {
      PyErr_SetString(error, e.what());
    }
  });
}

} // namespace grainshape::python

PYBIND11_MODULE(_grainshape, m) {
  using namespace grainshape::python;
  m.doc() = "grainshape C++ bindings; use the grainshape package (docs/python.md)";
  bind_exceptions(m);
  py::module_ core = m.def_submodule("core", "core module: meshes, I/O, checks, mass properties, hull, repair");
  bind_core_mesh(core);
  bind_core(core);
  py::module_ form = m.def_submodule("form", "form module: boxes, ellipsoids, spheres, orientation tensor, indices");
  bind_form_results(form);
  bind_form(form);
  py::module_ roundness = m.def_submodule("roundness", "roundness module: curvature, roundness, angularity");
  bind_roundness(roundness);
  py::module_ roughness =
      m.def_submodule("roughness", "roughness module: ISO chain on height maps and profiles, particle roughness");
  bind_roughness(roughness);
  py::module_ clump = m.def_submodule("clump", "clump module: sphere clumps and their exact union properties");
  bind_clump(clump);
  py::module_ exp = m.def_submodule("export", "export module: DEM/FEM export targets");
  bind_export(exp);
  py::module_ imaging =
      m.def_submodule("imaging", "imaging module: any particle input (images, tet meshes, point clouds)");
  bind_imaging(imaging);
  py::module_ fidelity =
      m.def_submodule("fidelity", "fidelity module: decimation, Hausdorff distance, shape distributions");
  bind_fidelity(fidelity);
  py::module_ analysis = m.def_submodule("analysis", "analysis module: the per-particle pipeline and its JSON");
  bind_analysis(analysis);
  bind_sample(analysis, imaging);
}
