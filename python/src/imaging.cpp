// imaging: any particle input through load_particles (imaging/load_particles.h, docs/imaging.md).
#include "bindings.h"

#include <grainshape/imaging/label_surfaces.h>
#include <grainshape/imaging/load_particles.h>

#include <limits>

namespace grainshape::python {

void bind_imaging(py::module_& m) {
  using namespace grainshape::imaging;
  named_enum<InputKind>(m, "InputKind",
                        {{"mesh", InputKind::Mesh},
                         {"image", InputKind::Image},
                         {"tet_mesh", InputKind::TetMesh},
                         {"point_cloud", InputKind::PointCloud}});
  m.def("input_kind", &input_kind, py::arg("path"));
  named_enum<SurfaceMethod>(m, "SurfaceMethod",
                            {{"smooth", SurfaceMethod::Smooth},
                             {"thin_plate", SurfaceMethod::ThinPlate},
                             {"staircase", SurfaceMethod::Staircase}});
  named_enum<ReconstructionMethod>(
      m, "ReconstructionMethod",
      {{"advancing_front", ReconstructionMethod::AdvancingFront}, {"hull", ReconstructionMethod::ConvexHull}});
  named_enum<XyzNormals>(m, "XyzNormals",
                         {{"auto", XyzNormals::Auto}, {"none", XyzNormals::None}, {"columns", XyzNormals::Columns}});

  py::class_<SmoothSurfaceOptions>(m, "SmoothSurfaceOptions")
      .def(py::init<>())
      .def_readwrite("method", &SmoothSurfaceOptions::method)
      .def_readwrite("blur_sigma", &SmoothSurfaceOptions::blur_sigma)
      .def_readwrite("band", &SmoothSurfaceOptions::band)
      .def_readwrite("max_iterations", &SmoothSurfaceOptions::max_iterations)
      .def_readwrite("tolerance", &SmoothSurfaceOptions::tolerance);
  py::class_<LabelSurfaceOptions>(m, "LabelSurfaceOptions")
      .def(py::init<>())
      .def_readwrite("min_voxels", &LabelSurfaceOptions::min_voxels)
      .def_readwrite("labels", &LabelSurfaceOptions::labels)
      .def_readwrite("background", &LabelSurfaceOptions::background)
      .def_readwrite("surface", &LabelSurfaceOptions::surface);
  py::class_<PointCloudReadOptions>(m, "PointCloudReadOptions")
      .def(py::init<>())
      .def_readwrite("xyz_normals", &PointCloudReadOptions::xyz_normals)
      .def_readwrite("normal_column", &PointCloudReadOptions::normal_column);
  py::class_<ReconstructionOptions>(m, "ReconstructionOptions")
      .def(py::init<>())
      .def_readwrite("method", &ReconstructionOptions::method)
      .def_readwrite("neighbours", &ReconstructionOptions::neighbours)
      .def_readwrite("radius_ratio_bound", &ReconstructionOptions::radius_ratio_bound)
      .def_readwrite("beta", &ReconstructionOptions::beta)
      .def_readwrite("fill_holes", &ReconstructionOptions::fill_holes);
  py::class_<LoadParticlesOptions>(m, "LoadParticlesOptions", "imaging/load_particles.h")
      .def(py::init<>())
      .def_readwrite("voxel_size", &LoadParticlesOptions::voxel_size)
      .def_readwrite("surfaces", &LoadParticlesOptions::surfaces)
      .def_readwrite("cloud", &LoadParticlesOptions::cloud)
      .def_readwrite("reconstruction", &LoadParticlesOptions::reconstruction)
      .def_readwrite("remove_isolated_vertices", &LoadParticlesOptions::remove_isolated_vertices);

  py::class_<LabelStatistics>(m, "LabelStatistics")
      .def_readonly("label", &LabelStatistics::label)
      .def_readonly("voxel_count", &LabelStatistics::voxel_count)
      .def_readonly("box_min", &LabelStatistics::box_min)
      .def_readonly("box_max", &LabelStatistics::box_max)
      .def_readonly("touches_border", &LabelStatistics::touches_border);
  py::class_<ImageParticleInfo>(m, "ImageParticleInfo")
      .def_readonly("statistics", &ImageParticleInfo::statistics)
      .def_readonly("voxel_volume", &ImageParticleInfo::voxel_volume)
      .def_readonly("mesh_volume", &ImageParticleInfo::mesh_volume)
      .def_readonly("surface", &ImageParticleInfo::surface)
      .def_readonly("under_resolved", &ImageParticleInfo::under_resolved)
      .def_readonly("voxel_size", &ImageParticleInfo::voxel_size);
  py::class_<TetParticleInfo>(m, "TetParticleInfo")
      .def_readonly("element_type", &TetParticleInfo::element_type)
      .def_readonly("tetrahedra", &TetParticleInfo::tetrahedra)
      .def_readonly("tet_volume", &TetParticleInfo::tet_volume)
      .def_readonly("surface_volume", &TetParticleInfo::surface_volume)
      .def_readonly("inverted_repaired", &TetParticleInfo::inverted_repaired)
      .def_readonly("unused_nodes", &TetParticleInfo::unused_nodes);
  py::class_<CloudParticleInfo>(m, "CloudParticleInfo")
      .def_readonly("points", &CloudParticleInfo::points)
      .def_readonly("method", &CloudParticleInfo::method)
      .def_readonly("normals_estimated", &CloudParticleInfo::normals_estimated)
      .def_readonly("unoriented_normals", &CloudParticleInfo::unoriented_normals)
      .def_readonly("holes_filled", &CloudParticleInfo::holes_filled)
      .def_readonly("unused_points", &CloudParticleInfo::unused_points)
      .def_readonly("max_distance", &CloudParticleInfo::max_distance)
      .def_readonly("rms_distance", &CloudParticleInfo::rms_distance)
      .def_readonly("mesh_volume", &CloudParticleInfo::mesh_volume);
  py::class_<ParticleInfo>(m, "ParticleInfo")
      .def_readonly("image", &ParticleInfo::image)
      .def_readonly("tet", &ParticleInfo::tet)
      .def_readonly("cloud", &ParticleInfo::cloud)
      .def_readonly("isolated_vertices_removed", &ParticleInfo::isolated_vertices_removed);
  py::class_<ParticleInput>(m, "ParticleInput")
      .def_readonly("kind", &ParticleInput::kind)
      .def_readonly("particles", &ParticleInput::particles)
      .def_readonly("info", &ParticleInput::info)
      .def_readonly("warnings", &ParticleInput::warnings);
  m.def("load_particles", &load_particles, py::arg("path"), py::arg("options") = LoadParticlesOptions{}, release_gil());

  // A labelled image held in numpy: labels[z, y, x] (C order, so x is fastest, as LabelImage stores it).
  m.def(
      "label_particles",
      [](const py::handle& array, const Eigen::Vector3d& voxel_size, const Eigen::Vector3d& origin,
         const std::string& source, const LabelSurfaceOptions& options) {
        const py::array a = py::array::ensure(array);
        if (!a || (a.dtype().kind() != 'i' && a.dtype().kind() != 'u') || a.ndim() != 3)
          throw InvalidInputError("labels: expected a 3-D array of integer labels indexed [z, y, x]");
        if (!(a.flags() & py::array::c_style))
          throw InvalidInputError("labels: array is not C-contiguous; pass numpy.ascontiguousarray(labels)");
        const auto d = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
        LabelImage image;
        image.dims = {d.shape(2), d.shape(1), d.shape(0)};
        image.voxel_size = voxel_size;
        image.origin = origin;
        image.labels.assign(static_cast<std::size_t>(d.size()), 0);
        for (py::ssize_t i = 0; i < d.size(); ++i) {
          const std::int64_t v = d.data()[i];
          if (v < 0 || v > std::numeric_limits<std::uint32_t>::max())
            throw InvalidInputError("labels: value " + std::to_string(v) + " at flat index " + std::to_string(i) +
                                    " is not a label (0 .. 2^32 - 1)");
          if (v != 0) image.labels.set(static_cast<std::size_t>(i), static_cast<std::uint32_t>(v));
        }
        py::gil_scoped_release release;
        return label_particles(image, source, options);
      },
      py::arg("labels"), py::arg("voxel_size"), py::arg("origin"), py::arg("source"),
      py::arg("options") = LabelSurfaceOptions{},
      "label_particles (imaging/label_surfaces.h) of a numpy label array [z, y, x]: one particle per label");
}

} // namespace grainshape::python
