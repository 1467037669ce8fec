// export: the target registry and write_export, plus the readers used for round trips (docs/export.md).
#include "bindings.h"

#include <grainshape/export/abaqus.h>
#include <grainshape/export/targets.h>
#include <grainshape/export/tetrahedral_mesh.h>
#include <grainshape/export/vtk.h>
#include <grainshape/export/yade.h>

#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace grainshape::python {

namespace {

/// An n×4 array of integer node indices in [0, nodes), C-contiguous (the layout of Tetrahedra).
Tetrahedra tetrahedra_from_array(const py::handle& h, Eigen::Index nodes) {
  const py::array a = py::array::ensure(h);
  if (!a || (a.dtype().kind() != 'i' && a.dtype().kind() != 'u'))
    throw InvalidInputError("T: expected an integer array of node indices (int32 or int64)");
  if (a.ndim() != 2 || a.shape(1) != 4)
    throw InvalidInputError("T: expected shape (n, 4), got a " + std::to_string(a.ndim()) + "-D array" +
                            (a.ndim() == 2 ? " with " + std::to_string(a.shape(1)) + " columns" : std::string()));
  if (!(a.flags() & py::array::c_style))
    throw InvalidInputError("T: array is not C-contiguous; pass numpy.ascontiguousarray(T)");
  if (a.dtype().kind() == 'u' && a.itemsize() == 8) {
    const auto u = py::array_t<unsigned long long, py::array::c_style>::ensure(a);
    for (py::ssize_t i = 0; i < u.size(); ++i)
      if (u.data()[i] >= static_cast<unsigned long long>(nodes))
        throw InvalidInputError("T: element " + std::to_string(i / 4) + " has node index " +
                                std::to_string(u.data()[i]) + ", outside [0, " + std::to_string(nodes) + ")");
  }
  const auto d = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  Tetrahedra T(d.shape(0), 4);
  for (Eigen::Index i = 0; i < T.rows(); ++i)
    for (int j = 0; j < 4; ++j) {
      const long long v = d.data()[4 * i + j];
      if (v < 0 || v >= nodes)
        throw InvalidInputError("T: element " + std::to_string(i) + " has node index " + std::to_string(v) +
                                ", outside [0, " + std::to_string(nodes) + ")");
      T(i, j) = static_cast<int>(v);
    }
  return T;
}

/// The potential shapes exactly as write_yade_potential_particles (or _blocks) derives them — hull, principal
/// frame, merged planes, r, R, k — without a file on disk: the script goes to an anonymous in-memory file
/// (memfd_create) and is read back by read_yade_potential_script, whose %.17g numbers round-trip exactly.
/// Each shape comes with its report entry (pose back, volume, mass, principal moments); then the warnings
/// (a non-convex particle replaced by its hull).
using PotentialShapes = std::pair<std::vector<std::pair<PotentialShape, ExportedParticle>>, std::vector<std::string>>;
PotentialShapes potential_shapes(const ParticleSet& particles, const ExportOptions& options,
                                 const PotentialShapeOptions& shape, bool block) {
  const int fd = memfd_create("grainshape_potential", MFD_CLOEXEC);
  if (fd < 0) throw IOError(std::string("potential shapes: memfd_create failed: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  const ExportReport r = block ? write_yade_potential_blocks(particles, path, options, shape)
                               : write_yade_potential_particles(particles, path, options, shape);
  std::vector<PotentialShape> shapes = read_yade_potential_script(path);
  if (shapes.size() != r.particles.size())
    throw SolverError("potential shapes: " + std::to_string(shapes.size()) + " shapes read back for " +
                      std::to_string(r.particles.size()) + " particles");
  PotentialShapes out;
  for (std::size_t i = 0; i < shapes.size(); ++i) out.first.emplace_back(std::move(shapes[i]), r.particles[i]);
  out.second = r.warnings;
  return out;
}

} // namespace

void bind_export(py::module_& m) {
  named_enum<LengthUnit>(m, "LengthUnit", {{"m", LengthUnit::Metre}, {"mm", LengthUnit::Millimetre}});
  m.def("parse_length_unit", &parse_length_unit, py::arg("text"), "'m', 'metre', 'mm', ... → LengthUnit, or None");
  py::class_<ExportOptions>(m, "ExportOptions", "export/export_options.h: input_unit and density are required")
      .def(py::init<>())
      .def_readwrite("input_unit", &ExportOptions::input_unit)
      .def_readwrite("output_unit", &ExportOptions::output_unit)
      .def_readwrite("density", &ExportOptions::density)
      .def_readwrite("original_pose", &ExportOptions::original_pose)
      .def_readwrite("name", &ExportOptions::name);
  named_enum<AbaqusElement>(m, "AbaqusElement", {{"C3D4", AbaqusElement::C3D4}, {"C3D10", AbaqusElement::C3D10}});
  py::class_<AbaqusOptions>(m, "AbaqusOptions")
      .def(py::init<>())
      .def_readwrite("element", &AbaqusOptions::element)
      .def_readwrite("young_modulus", &AbaqusOptions::young_modulus)
      .def_readwrite("poisson_ratio", &AbaqusOptions::poisson_ratio);
  py::class_<TetrahedralMeshOptions>(m, "TetrahedralMeshOptions")
      .def(py::init<>())
      .def_readwrite("element_size", &TetrahedralMeshOptions::element_size)
      .def_readwrite("facet_distance", &TetrahedralMeshOptions::facet_distance)
      .def_readwrite("radius_edge_ratio", &TetrahedralMeshOptions::radius_edge_ratio)
      .def_readwrite("lloyd", &TetrahedralMeshOptions::lloyd)
      .def_readwrite("seed", &TetrahedralMeshOptions::seed)
      .def_readwrite("max_elements", &TetrahedralMeshOptions::max_elements);
  py::class_<PotentialShapeOptions>(m, "PotentialShapeOptions")
      .def(py::init<>())
      .def_readwrite("r_fraction", &PotentialShapeOptions::r_fraction)
      .def_readwrite("R_factor", &PotentialShapeOptions::R_factor)
      .def_readwrite("k", &PotentialShapeOptions::k);
  py::class_<LammpsOptions>(m, "LammpsOptions").def(py::init<>()).def_readwrite("atom_type", &LammpsOptions::atom_type);
  py::class_<LiggghtsOptions>(m, "LiggghtsOptions")
      .def(py::init<>())
      .def_readwrite("exact", &LiggghtsOptions::exact)
      .def_readwrite("ntry", &LiggghtsOptions::ntry)
      .def_readwrite("atom_type", &LiggghtsOptions::atom_type)
      .def_readwrite("seed", &LiggghtsOptions::seed);
  py::class_<ExportTargetOptions>(m, "ExportTargetOptions")
      .def(py::init<>())
      .def_readwrite("abaqus", &ExportTargetOptions::abaqus)
      .def_readwrite("tetrahedra", &ExportTargetOptions::tetrahedra)
      .def_readwrite("potential", &ExportTargetOptions::potential)
      .def_readwrite("lammps", &ExportTargetOptions::lammps)
      .def_readwrite("liggghts", &ExportTargetOptions::liggghts);

  py::class_<ExportPose>(m, "ExportPose", "x_original = rotation · x_written + translation (output units)")
      .def_readonly("rotation", &ExportPose::rotation)
      .def_readonly("translation", &ExportPose::translation);
  py::class_<ExportedParticle>(m, "ExportedParticle")
      .def_readonly("name", &ExportedParticle::name)
      .def_readonly("pose", &ExportedParticle::pose)
      .def_readonly("volume", &ExportedParticle::volume)
      .def_readonly("mass", &ExportedParticle::mass)
      .def_readonly("centroid", &ExportedParticle::centroid)
      .def_readonly("principal_moments", &ExportedParticle::principal_moments)
      .def_readonly("elements", &ExportedParticle::elements);
  py::class_<ExportReport>(m, "ExportReport")
      .def_readonly("particles", &ExportReport::particles)
      .def_readonly("files", &ExportReport::files)
      .def_readonly("warnings", &ExportReport::warnings);
  py::class_<ExportTarget>(m, "ExportTarget")
      .def_readonly("name", &ExportTarget::name)
      .def_readonly("takes_meshes", &ExportTarget::takes_meshes)
      .def_readonly("takes_clumps", &ExportTarget::takes_clumps)
      .def_readonly("suffix", &ExportTarget::suffix)
      .def_readonly("description", &ExportTarget::description)
      .def("__repr__", [](const ExportTarget& t) { return "<grainshape.ExportTarget '" + t.name + "'>"; });
  m.def("export_targets", &export_targets, py::return_value_policy::reference);
  m.def("export_target", &export_target, py::arg("name"), py::return_value_policy::reference);
  m.def("export_clumps_path", &export_clumps_path, py::arg("path"));
  m.def("write_export", &write_export, py::arg("target"), py::arg("particles"), py::arg("clumps"), py::arg("path"),
        py::arg("options"), py::arg("target_options") = ExportTargetOptions{}, release_gil());

  m.def("read_yade_text_clumps", &read_yade_text_clumps, py::arg("path"), release_gil());
  m.def("read_yade_polyhedra", &read_yade_polyhedra, py::arg("path"), release_gil());
  m.def("read_vtk_polydata", &read_vtk_polydata, py::arg("path"), release_gil());
  m.def("read_liggghts_spheres", &read_liggghts_spheres, py::arg("path"), release_gil());
  py::class_<TetrahedralMesh>(m, "TetrahedralMesh",
                              "Nodes V (n×3) and positively oriented elements T (m×4) (export/tetrahedral_mesh.h)")
      .def(py::init([](const py::handle& V, const py::handle& T) {
             TetrahedralMesh t;
             t.V = vertices_from_array(V, "V");
             t.T = tetrahedra_from_array(T, t.V.rows());
             return t;
           }),
           py::arg("V"), py::arg("T"))
      .def_property_readonly(
          "V", [](const py::object& self) { return readonly_view(self.cast<const TetrahedralMesh&>().V, self); })
      .def_property_readonly(
          "T", [](const py::object& self) { return readonly_view(self.cast<const TetrahedralMesh&>().T, self); })
      .def_property_readonly("num_nodes", [](const TetrahedralMesh& t) { return t.V.rows(); })
      .def_property_readonly("num_elements", [](const TetrahedralMesh& t) { return t.T.rows(); })
      .def("__repr__", [](const TetrahedralMesh& t) {
        return "<grainshape.TetrahedralMesh " + std::to_string(t.V.rows()) + " nodes, " + std::to_string(t.T.rows()) +
               " tetrahedra>";
      });
  m.def("tetrahedralise", &tetrahedralise, py::arg("surface"), py::arg("options") = TetrahedralMeshOptions{},
        release_gil(), "Mesh_3 tetrahedra of a closed, outward surface (export/tetrahedral_mesh.h)");
  m.def("tetrahedra_volume", &tetrahedra_volume, py::arg("mesh"), release_gil());
  m.def("tetrahedra_mass_properties", &tetrahedra_mass_properties, py::arg("mesh"), py::arg("density") = 1.0,
        release_gil());
  m.def(
      "to_quadratic",
      [](const TetrahedralMesh& t) {
        const QuadraticTetrahedralMesh q = to_quadratic(t);
        return py::make_tuple(q.V, q.T);
      },
      py::arg("mesh"), "C3D10 nodes and connectivity: (V, T) with T m×10 (corners, then midside nodes)");
  m.def("read_abaqus_inp", &read_abaqus_inp, py::arg("path"), release_gil());

  py::class_<PotentialShape>(m, "PotentialShape",
                             "Planes a·x + b·y + c·z = d + r of a convex particle in its principal frame, with r, R, "
                             "k (export/yade.h)")
      .def_readonly("name", &PotentialShape::name)
      .def_readonly("a", &PotentialShape::a)
      .def_readonly("b", &PotentialShape::b)
      .def_readonly("c", &PotentialShape::c)
      .def_readonly("d", &PotentialShape::d)
      .def_readonly("r", &PotentialShape::r)
      .def_readonly("R", &PotentialShape::R)
      .def_readonly("k", &PotentialShape::k)
      .def_readonly("volume", &PotentialShape::volume)
      .def_readonly("mass", &PotentialShape::mass)
      .def_readonly("principal_moments", &PotentialShape::principal_moments);
  m.def("read_yade_potential_script", &read_yade_potential_script, py::arg("path"), release_gil());
  m.def("potential_shapes", &potential_shapes, py::arg("particles"), py::arg("options"),
        py::arg("shape") = PotentialShapeOptions{}, py::arg("block") = false, release_gil(),
        "([(PotentialShape, ExportedParticle)], warnings): the shapes the yade-potential-particle (block=True: "
        "-potential-block) export writes, derived by the export module, without a file");
}

} // namespace grainshape::python
