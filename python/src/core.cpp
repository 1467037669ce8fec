// core: checks, mass properties, convex hull, repair, transforms and analytic solids (docs/core.md).
#include "bindings.h"

#include <grainshape/core/checks.h>
#include <grainshape/core/convex_hull.h>
#include <grainshape/core/mass_properties.h>
#include <grainshape/core/primitives.h>
#include <grainshape/core/repair.h>
#include <grainshape/core/transforms.h>

namespace grainshape::python {

void bind_core(py::module_& m) {
  py::class_<CheckOptions>(m, "CheckOptions")
      .def(py::init<>())
      .def_readwrite("self_intersections", &CheckOptions::self_intersections)
      .def_readwrite("duplicate_tolerance", &CheckOptions::duplicate_tolerance)
      .def_readwrite("degenerate_area_tolerance", &CheckOptions::degenerate_area_tolerance);
  py::class_<MeshCheck>(m, "MeshCheck", "check_mesh's counts and flags (core/checks.h)")
      .def_readonly("vertices", &MeshCheck::vertices)
      .def_readonly("faces", &MeshCheck::faces)
      .def_readonly("edges", &MeshCheck::edges)
      .def_readonly("boundary_edges", &MeshCheck::boundary_edges)
      .def_readonly("non_manifold_edges", &MeshCheck::non_manifold_edges)
      .def_readonly("non_manifold_vertices", &MeshCheck::non_manifold_vertices)
      .def_readonly("isolated_vertices", &MeshCheck::isolated_vertices)
      .def_readonly("inconsistent_edges", &MeshCheck::inconsistent_edges)
      .def_readonly("degenerate_faces", &MeshCheck::degenerate_faces)
      .def_readonly("duplicate_vertices", &MeshCheck::duplicate_vertices)
      .def_readonly("duplicate_faces", &MeshCheck::duplicate_faces)
      .def_readonly("components", &MeshCheck::components)
      .def_readonly("self_intersecting_face_pairs", &MeshCheck::self_intersecting_face_pairs)
      .def_readonly("closed", &MeshCheck::closed)
      .def_readonly("manifold", &MeshCheck::manifold)
      .def_readonly("oriented", &MeshCheck::oriented)
      .def_readonly("outward", &MeshCheck::outward)
      .def_readonly("euler_characteristic", &MeshCheck::euler_characteristic)
      .def_readonly("genus", &MeshCheck::genus)
      .def_readonly("signed_volume", &MeshCheck::signed_volume)
      .def_readonly("bbox_min", &MeshCheck::bbox_min)
      .def_readonly("bbox_max", &MeshCheck::bbox_max)
      .def_readonly("finite", &MeshCheck::finite)
      .def_readonly("indices_valid", &MeshCheck::indices_valid)
      .def_property_readonly("is_integrable", &MeshCheck::is_integrable)
      .def_property_readonly("is_valid_solid", &MeshCheck::is_valid_solid);
  m.def("check_mesh", &check_mesh, py::arg("mesh"), py::arg("options") = CheckOptions{}, release_gil());
  m.def("count_self_intersections", &count_self_intersections, py::arg("mesh"), release_gil());

  named_enum<Arithmetic>(m, "Arithmetic", {{"double", Arithmetic::Double}, {"exact", Arithmetic::Exact}});
  py::class_<MassPropertiesOptions>(m, "MassPropertiesOptions")
      .def(py::init<>())
      .def_readwrite("arithmetic", &MassPropertiesOptions::arithmetic)
      .def_readwrite("density", &MassPropertiesOptions::density)
      .def_readwrite("require_closed", &MassPropertiesOptions::require_closed);
  py::class_<MassProperties>(m, "MassProperties", "core/mass_properties.h: inertia about the centroid, J_xy = -ρ∫xy dV")
      .def_readonly("volume", &MassProperties::volume)
      .def_readonly("surface_area", &MassProperties::surface_area)
      .def_readonly("mass", &MassProperties::mass)
      .def_readonly("centroid", &MassProperties::centroid)
      .def_readonly("inertia", &MassProperties::inertia)
      .def_readonly("principal_moments", &MassProperties::principal_moments)
      .def_readonly("principal_axes", &MassProperties::principal_axes);
  m.def("mass_properties", &mass_properties, py::arg("mesh"), py::arg("options") = MassPropertiesOptions{},
        release_gil());
  m.def("surface_area", &surface_area, py::arg("mesh"), release_gil());
  m.def("signed_volume", &signed_volume, py::arg("mesh"), release_gil());

  named_enum<HullAlgorithm>(m, "HullAlgorithm",
                            {{"automatic", HullAlgorithm::automatic},
                             {"quickhull", HullAlgorithm::quickhull},
                             {"cgal", HullAlgorithm::cgal}});
  py::class_<ConvexHullOptions>(m, "ConvexHullOptions")
      .def(py::init<>())
      .def_readwrite("algorithm", &ConvexHullOptions::algorithm);
  py::class_<ConvexHull>(m, "ConvexHull")
      .def_readonly("mesh", &ConvexHull::mesh)
      .def_readonly("volume", &ConvexHull::volume)
      .def_readonly("surface_area", &ConvexHull::surface_area)
      .def_readonly("algorithm", &ConvexHull::algorithm);
  m.def("convex_hull", py::overload_cast<const Mesh&, const ConvexHullOptions&>(&convex_hull), py::arg("mesh"),
        py::arg("options") = ConvexHullOptions{}, release_gil());
  m.def(
      "convex_hull_of_points",
      [](const py::handle& points, const ConvexHullOptions& o) {
        const Vertices V = vertices_from_array(points, "points");
        py::gil_scoped_release release;
        return convex_hull(V, o);
      },
      py::arg("points"), py::arg("options") = ConvexHullOptions{});
  m.def("convexity", py::overload_cast<const Mesh&>(&convexity), py::arg("mesh"), release_gil());

  py::class_<RepairOptions>(m, "RepairOptions")
      .def(py::init<>())
      .def_readwrite("weld", &RepairOptions::weld)
      .def_readwrite("weld_tolerance", &RepairOptions::weld_tolerance)
      .def_readwrite("remove_degenerate_faces", &RepairOptions::remove_degenerate_faces)
      .def_readwrite("remove_duplicate_faces", &RepairOptions::remove_duplicate_faces)
      .def_readwrite("remove_isolated_vertices", &RepairOptions::remove_isolated_vertices)
      .def_readwrite("split_non_manifold", &RepairOptions::split_non_manifold)
      .def_readwrite("orient", &RepairOptions::orient)
      .def_readwrite("fill_holes", &RepairOptions::fill_holes)
      .def_readwrite("max_hole_edges", &RepairOptions::max_hole_edges)
      .def_readwrite("split_components", &RepairOptions::split_components)
      .def_readwrite("require_single_particle", &RepairOptions::require_single_particle)
      .def_readwrite("min_component_faces", &RepairOptions::min_component_faces)
      .def_readwrite("min_component_volume", &RepairOptions::min_component_volume);
  py::class_<RepairReport>(m, "RepairReport")
      .def_readonly("welded_vertices", &RepairReport::welded_vertices)
      .def_readonly("removed_degenerate_faces", &RepairReport::removed_degenerate_faces)
      .def_readonly("removed_duplicate_faces", &RepairReport::removed_duplicate_faces)
      .def_readonly("removed_isolated_vertices", &RepairReport::removed_isolated_vertices)
      .def_readonly("split_non_manifold_vertices", &RepairReport::split_non_manifold_vertices)
      .def_readonly("flipped_faces", &RepairReport::flipped_faces)
      .def_readonly("filled_holes", &RepairReport::filled_holes)
      .def_readonly("added_hole_faces", &RepairReport::added_hole_faces)
      .def_readonly("unfilled_holes", &RepairReport::unfilled_holes)
      .def_readonly("components", &RepairReport::components)
      .def_readonly("dropped_components", &RepairReport::dropped_components)
      .def_readonly("log", &RepairReport::log);
  py::class_<RepairResult>(m, "RepairResult")
      .def_readonly("meshes", &RepairResult::meshes)
      .def_readonly("report", &RepairResult::report);
  m.def("repair", &repair, py::arg("mesh"), py::arg("options") = RepairOptions{}, release_gil());

  m.def("transformed", &transformed, py::arg("mesh"), py::arg("R"), py::arg("t"), release_gil(), "x' = R x + t");
  m.def("translated", &translated, py::arg("mesh"), py::arg("t"), release_gil());
  m.def("scaled", &scaled, py::arg("mesh"), py::arg("s"), py::arg("c") = Eigen::Vector3d::Zero().eval(), release_gil());
  m.def("with_faces_reversed", &with_faces_reversed, py::arg("mesh"), release_gil());
  m.def("centred", &centred, py::arg("mesh"), release_gil());
  py::class_<PrincipalPose>(m, "PrincipalPose")
      .def_readonly("rotation", &PrincipalPose::rotation)
      .def_readonly("translation", &PrincipalPose::translation);
  m.def(
      "to_principal_axes",
      [](const Mesh& mesh) {
        PrincipalPose pose;
        Mesh out = to_principal_axes(mesh, &pose);
        return py::make_tuple(std::move(out), pose);
      },
      py::arg("mesh"), "(mesh in its principal frame at the origin, its PrincipalPose)");
  m.def("principal_pose", &principal_pose, py::arg("mesh"), release_gil());
  m.def("scaled_to_volume", &scaled_to_volume, py::arg("mesh"), py::arg("target_volume"), release_gil());

  m.def("icosphere", &icosphere, py::arg("radius") = 1.0, py::arg("subdivisions") = 3);
  m.def("uv_sphere", &uv_sphere, py::arg("radius") = 1.0, py::arg("n_lon") = 64, py::arg("n_lat") = 32);
  m.def("ellipsoid", &ellipsoid, py::arg("a"), py::arg("b"), py::arg("c"), py::arg("subdivisions") = 4);
  m.def("box", &box, py::arg("lx"), py::arg("ly"), py::arg("lz"), py::arg("n") = 1);
  m.def("cylinder", &cylinder, py::arg("r"), py::arg("h"), py::arg("n_around") = 64, py::arg("n_height") = 1);
  m.def("torus", &torus, py::arg("R"), py::arg("r"), py::arg("nu"), py::arg("nv"));
  m.def("rounded_box", &rounded_box, py::arg("lx"), py::arg("ly"), py::arg("lz"), py::arg("rho"), py::arg("n_arc") = 8);
  named_enum<Platonic>(m, "Platonic",
                       {{"tetrahedron", Platonic::Tetrahedron},
                        {"cube", Platonic::Cube},
                        {"octahedron", Platonic::Octahedron},
                        {"dodecahedron", Platonic::Dodecahedron},
                        {"icosahedron", Platonic::Icosahedron}});
  m.def("platonic", &platonic, py::arg("solid"));
}

} // namespace grainshape::python
