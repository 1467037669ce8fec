// core: Mesh and Particle with numpy V/F, and mesh I/O (core/mesh.h, core/io.h).
#include "bindings.h"

#include <grainshape/core/io.h>

namespace grainshape::python {

namespace {

Mesh mesh_from_arrays(const py::handle& V, const py::handle& F, const py::handle& N) {
  Mesh mesh;
  mesh.V = vertices_from_array(V, "V");
  mesh.F = triangles_from_array(F, mesh.V.rows(), "F");
  if (!N.is_none()) {
    mesh.N = vertices_from_array(N, "N");
    if (mesh.N.rows() != mesh.V.rows())
      throw InvalidInputError("N: expected one normal per vertex (" + std::to_string(mesh.V.rows()) + "), got " +
                              std::to_string(mesh.N.rows()));
  }
  return mesh;
}

std::string mesh_repr(const Mesh& m) {
  return "<grainshape.Mesh " + std::to_string(m.num_vertices()) + " vertices, " + std::to_string(m.num_faces()) +
         " faces>";
}

} // namespace

void bind_core_mesh(py::module_& m) {
  py::class_<Mesh>(
      m, "Mesh",
      "A triangle mesh: V (n×3 float64), F (m×3 int32, counter-clockwise from outside), N (optional normals)")
      .def(py::init(&mesh_from_arrays), py::arg("V"), py::arg("F"), py::arg("N") = py::none(),
           "Copy and check the arrays: V n×3 finite reals, F m×3 integers in [0, n), N None or n×3; "
           "InvalidInputError (a ValueError) otherwise.")
      .def(py::init<>())
      .def_property_readonly(
          "V", [](const py::object& self) { return readonly_view(self.cast<const Mesh&>().V, self); },
          "Vertices, n×3 float64 (a read-only view; copy() to modify)")
      .def_property_readonly(
          "F", [](const py::object& self) { return readonly_view(self.cast<const Mesh&>().F, self); },
          "Faces, m×3 int32 (read-only view)")
      .def_property_readonly(
          "N",
          [](const py::object& self) -> py::object {
            const Mesh& mesh = self.cast<const Mesh&>();
            if (!mesh.has_normals()) return py::none();
            return readonly_view(mesh.N, self);
          },
          "Per-vertex normals n×3, or None")
      .def_property_readonly("num_vertices", &Mesh::num_vertices)
      .def_property_readonly("num_faces", &Mesh::num_faces)
      .def("copy", [](const Mesh& mesh) { return Mesh(mesh); })
      .def("__repr__", &mesh_repr);

  py::class_<Particle>(m, "Particle", "A surface and where it came from (core/mesh.h)")
      .def(py::init([](Mesh mesh, std::string name, std::string source) {
             return Particle{std::move(source), std::move(name), std::move(mesh)};
           }),
           py::arg("mesh"), py::arg("name") = "", py::arg("source") = "")
      .def_readwrite("source", &Particle::source)
      .def_readwrite("name", &Particle::name)
      .def_readwrite("mesh", &Particle::mesh)
      .def("__repr__", [](const Particle& p) {
        return "<grainshape.Particle source='" + p.source + "' name='" + p.name + "' " +
               std::to_string(p.mesh.num_vertices()) + " vertices, " + std::to_string(p.mesh.num_faces()) + " faces>";
      });

  named_enum<Encoding>(m, "Encoding",
                       {{"default", Encoding::Default}, {"ascii", Encoding::Ascii}, {"binary", Encoding::Binary}});

  m.def(
      "read_mesh",
      [](const std::string& path, bool weld_identical, bool keep_normals, bool isolate_assimp) {
        ReadOptions o;
        o.weld_identical = weld_identical;
        o.keep_normals = keep_normals;
        o.isolate_assimp = isolate_assimp;
        return read_mesh(path, o);
      },
      py::arg("path"), py::arg("weld_identical") = true, py::arg("keep_normals") = false,
      py::arg("isolate_assimp") = true, release_gil(),
      "read_mesh (core/io.h): one mesh of any supported format; IOError naming the file");
  m.def(
      "read_particles",
      [](const std::string& path, bool weld_identical, bool isolate_assimp) {
        ReadOptions o;
        o.weld_identical = weld_identical;
        o.isolate_assimp = isolate_assimp;
        return read_particles(path, o);
      },
      py::arg("path"), py::arg("weld_identical") = true, py::arg("isolate_assimp") = true, release_gil(),
      "read_particles (core/io.h): every mesh of a surface file");
  m.def(
      "write_mesh",
      [](const std::string& path, const Mesh& mesh, Encoding encoding, bool write_normals) {
        WriteOptions o;
        o.encoding = encoding;
        o.write_normals = write_normals;
        write_mesh(path, mesh, o);
      },
      py::arg("path"), py::arg("mesh"), py::arg("encoding") = Encoding::Default, py::arg("write_normals") = true,
      release_gil(), "write_mesh (core/io.h): the format from the extension");

  py::class_<FileFormat>(m, "FileFormat")
      .def_readonly("extension", &FileFormat::extension)
      .def_readonly("description", &FileFormat::description)
      .def_readonly("readable", &FileFormat::readable)
      .def_readonly("writable", &FileFormat::writable)
      .def_readonly("double_precision", &FileFormat::double_precision)
      .def_readonly("backend", &FileFormat::backend);
  m.def("supported_formats", &supported_formats);
}

} // namespace grainshape::python
