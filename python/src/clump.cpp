// clump: sphere clumps with numpy centres/radii, the generators by method and the exact union
// properties (docs/clump.md).
#include "bindings.h"

#include <grainshape/clump/clump_quality.h>
#include <grainshape/clump/clump_surface.h>
#include <grainshape/clump/generate_clump.h>
#include <grainshape/clump/union_properties.h>

namespace grainshape::python {

namespace {

Clump clump_from_arrays(const py::handle& centres, const py::handle& radii, std::string method,
                        std::string parameters) {
  Clump c;
  c.centres = vertices_from_array(centres, "centres");
  c.radii = vector_from_array(radii, c.centres.rows(), "radii");
  c.method = std::move(method);
  c.parameters = std::move(parameters);
  validate_clump(c, "clump");
  return c;
}

} // namespace

void bind_clump(py::module_& m) {
  py::class_<Clump>(m, "Clump", "Spheres centres (n×3) and radii (n) of one particle (clump/clump.h)")
      .def(py::init(&clump_from_arrays), py::arg("centres"), py::arg("radii"), py::arg("method") = "",
           py::arg("parameters") = "")
      .def_property_readonly(
          "centres", [](const py::object& self) { return readonly_view(self.cast<const Clump&>().centres, self); })
      .def_property_readonly("radii",
                             [](const py::object& self) {
                               const Clump& c = self.cast<const Clump&>();
                               py::array_t<double> a({static_cast<py::ssize_t>(c.radii.size())},
                                                     {static_cast<py::ssize_t>(sizeof(double))}, c.radii.data(), self);
                               py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
                               return a;
                             })
      .def_readonly("method", &Clump::method)
      .def_readonly("parameters", &Clump::parameters)
      .def("__len__", &Clump::size)
      .def("__repr__", [](const Clump& c) {
        return "<grainshape.Clump " + std::to_string(c.size()) + " spheres, method '" + c.method + "'>";
      });
  m.def("read_clump_csv", &read_clump_csv, py::arg("path"), release_gil());
  m.def("write_clump_csv", &write_clump_csv, py::arg("clump"), py::arg("path"), release_gil());
  m.def("non_redundant_spheres", &non_redundant_spheres, py::arg("clump"));

  named_enum<ClumpMethod>(m, "ClumpMethod",
                          {{"favier", ClumpMethod::Favier},
                           {"fm", ClumpMethod::FerellecMcDowell},
                           {"edt", ClumpMethod::Edt},
                           {"optimised", ClumpMethod::Optimised}});
  named_enum<FavierDistance>(
      m, "FavierDistance",
      {{"min", FavierDistance::Min}, {"mean", FavierDistance::Mean}, {"max", FavierDistance::Max}});
  py::class_<FavierOptions>(m, "FavierOptions")
      .def(py::init<>())
      .def_readwrite("spheres", &FavierOptions::spheres)
      .def_readwrite("distance", &FavierOptions::distance);
  py::class_<FerellecMcDowellOptions>(m, "FerellecMcDowellOptions")
      .def(py::init<>())
      .def_readwrite("dmin", &FerellecMcDowellOptions::dmin)
      .def_readwrite("rmin", &FerellecMcDowellOptions::rmin)
      .def_readwrite("rstep", &FerellecMcDowellOptions::rstep)
      .def_readwrite("pmax", &FerellecMcDowellOptions::pmax)
      .def_readwrite("max_spheres", &FerellecMcDowellOptions::max_spheres)
      .def_readwrite("seed", &FerellecMcDowellOptions::seed);
  py::class_<EdtOptions>(m, "EdtOptions")
      .def(py::init<>())
      .def_readwrite("spheres", &EdtOptions::spheres)
      .def_readwrite("rmin", &EdtOptions::rmin)
      .def_readwrite("div", &EdtOptions::div)
      .def_readwrite("voxel_size", &EdtOptions::voxel_size)
      .def_readwrite("overlap", &EdtOptions::overlap)
      .def_readwrite("rmax_ratio", &EdtOptions::rmax_ratio)
      .def_readwrite("half_voxel_correction", &EdtOptions::half_voxel_correction);
  py::class_<OptimisedClumpOptions>(m, "OptimisedClumpOptions")
      .def(py::init<>())
      .def_readwrite("spheres", &OptimisedClumpOptions::spheres)
      .def_readwrite("resolution", &OptimisedClumpOptions::resolution)
      .def_readwrite("max_sweeps", &OptimisedClumpOptions::max_sweeps)
      .def_readwrite("optimise", &OptimisedClumpOptions::optimise)
      .def_readwrite("restarts", &OptimisedClumpOptions::restarts)
      .def_readwrite("seed", &OptimisedClumpOptions::seed);
  py::class_<ClumpGeneratorOptions>(m, "ClumpGeneratorOptions")
      .def(py::init<>())
      .def_readwrite("favier", &ClumpGeneratorOptions::favier)
      .def_readwrite("ferellec_mcdowell", &ClumpGeneratorOptions::ferellec_mcdowell)
      .def_readwrite("edt", &ClumpGeneratorOptions::edt)
      .def_readwrite("optimised", &ClumpGeneratorOptions::optimised)
      .def("set_spheres", &ClumpGeneratorOptions::set_spheres, py::arg("spheres"),
           py::return_value_policy::reference_internal);
  m.def("generate_clump", py::overload_cast<const Mesh&, ClumpMethod, const ClumpGeneratorOptions&>(&generate_clump),
        py::arg("mesh"), py::arg("method"), py::arg("options") = ClumpGeneratorOptions{}, release_gil());

  py::class_<UnionProperties>(m, "UnionProperties", "Exact volume, centroid and inertia of the union of the spheres")
      .def_readonly("volume", &UnionProperties::volume)
      .def_readonly("surface_area", &UnionProperties::surface_area)
      .def_readonly("mass", &UnionProperties::mass)
      .def_readonly("centroid", &UnionProperties::centroid)
      .def_readonly("inertia", &UnionProperties::inertia)
      .def_readonly("principal_moments", &UnionProperties::principal_moments)
      .def_readonly("principal_axes", &UnionProperties::principal_axes)
      .def_readonly("sphere_volume_sum", &UnionProperties::sphere_volume_sum)
      .def_readonly("spheres_used", &UnionProperties::spheres_used);
  m.def(
      "union_properties",
      [](const Clump& c, double density) {
        UnionPropertiesOptions o;
        o.density = density;
        return union_properties(c, o);
      },
      py::arg("clump"), py::arg("density") = 1.0, release_gil());
  py::class_<ClumpSurfaceOptions>(m, "ClumpSurfaceOptions", "clump/clump_surface.h")
      .def(py::init<>())
      .def_readwrite("resolution", &ClumpSurfaceOptions::resolution)
      .def_readwrite("cell_size", &ClumpSurfaceOptions::cell_size);
  py::class_<ClumpSurface>(m, "ClumpSurface", "A closed surface of the union of the spheres")
      .def_readonly("mesh", &ClumpSurface::mesh)
      .def_readonly("spheres_used", &ClumpSurface::spheres_used)
      .def_readonly("unprojected_vertices", &ClumpSurface::unprojected_vertices)
      .def_readonly("cell_size", &ClumpSurface::cell_size);
  m.def("clump_surface", &clump_surface, py::arg("clump"), py::arg("options") = ClumpSurfaceOptions{}, release_gil());

  py::class_<ClumpQualityOptions>(m, "ClumpQualityOptions", "clump/clump_quality.h")
      .def(py::init<>())
      .def_readwrite("grid_resolution", &ClumpQualityOptions::grid_resolution)
      .def_readwrite("surface", &ClumpQualityOptions::surface);
  py::class_<ClumpQuality>(m, "ClumpQuality",
                           "How well a clump represents its particle (clump/clump_quality.h); the CLI's clump JSON "
                           "writes moment_errors as inertia_errors")
      .def_readonly("spheres", &ClumpQuality::spheres)
      .def_readonly("particle_volume", &ClumpQuality::particle_volume)
      .def_readonly("clump_volume", &ClumpQuality::clump_volume)
      .def_readonly("volume_error", &ClumpQuality::volume_error)
      .def_readonly("sphere_sum_volume_error", &ClumpQuality::sphere_sum_volume_error)
      .def_readonly("particle_moments", &ClumpQuality::particle_moments)
      .def_readonly("clump_moments", &ClumpQuality::clump_moments)
      .def_readonly("moment_errors", &ClumpQuality::moment_errors)
      .def_readonly("centroid_offset", &ClumpQuality::centroid_offset)
      .def_readonly("volume_outside", &ClumpQuality::volume_outside)
      .def_readonly("volume_uncovered", &ClumpQuality::volume_uncovered)
      .def_readonly("symmetric_difference", &ClumpQuality::symmetric_difference)
      .def_readonly("hausdorff", &ClumpQuality::hausdorff)
      .def_readonly("hausdorff_particle_to_clump", &ClumpQuality::hausdorff_particle_to_clump)
      .def_readonly("hausdorff_clump_to_particle", &ClumpQuality::hausdorff_clump_to_particle)
      .def_readonly("equivalent_diameter", &ClumpQuality::equivalent_diameter)
      .def_readonly("particle_dimensions", &ClumpQuality::particle_dimensions)
      .def_readonly("clump_dimensions", &ClumpQuality::clump_dimensions)
      .def_readonly("particle_surface_area", &ClumpQuality::particle_surface_area)
      .def_readonly("clump_surface_area", &ClumpQuality::clump_surface_area)
      .def_readonly("particle_form", &ClumpQuality::particle_form)
      .def_readonly("clump_form", &ClumpQuality::clump_form);
  m.def("clump_quality", &clump_quality, py::arg("clump"), py::arg("particle"),
        py::arg("options") = ClumpQualityOptions{}, release_gil());
}

} // namespace grainshape::python
