// export: the target registry and write_export, plus the readers used for round trips (docs/export.md).
#include "bindings.h"

#include <grainshape/export/targets.h>
#include <grainshape/export/vtk.h>

namespace grainshape::python {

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
}

} // namespace grainshape::python
