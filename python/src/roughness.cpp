// roughness: the ISO chain on numpy height maps and profiles, and the patch roughness of a particle
// (docs/roughness.md).
#include "bindings.h"

#include <grainshape/form/characterise.h>
#include <grainshape/roughness/particle_roughness.h>
#include <grainshape/roughness/roughness_chain.h>
#include <grainshape/roughness/surface_io.h>

#include <cmath>

namespace grainshape::python {

namespace {

using namespace grainshape::roughness;

/// Heights as a C-contiguous float64 array of `ndim` dimensions; NaN allowed (missing points).
py::array_t<double> heights(const py::handle& h, int ndim) {
  py::array a = py::array::ensure(h);
  if (!a || (a.dtype().kind() != 'f' && a.dtype().kind() != 'i' && a.dtype().kind() != 'u'))
    throw InvalidInputError("z: expected an array of real heights");
  if (a.ndim() != ndim)
    throw InvalidInputError("z: expected a " + std::to_string(ndim) + "-D array, got " + std::to_string(a.ndim()) +
                            "-D");
  if (!(a.flags() & py::array::c_style))
    throw InvalidInputError("z: array is not C-contiguous; pass numpy.ascontiguousarray(z)");
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

HeightMap make_map(const py::handle& z, double dx, std::optional<double> dy, double x0, double y0, std::string units,
                   const py::handle& valid) {
  const auto a = heights(z, 2);
  HeightMap map;
  map.z = Eigen::Map<const HeightGrid>(a.data(), a.shape(0), a.shape(1));
  map.dx = dx;
  map.dy = dy.value_or(dx);
  map.x0 = x0;
  map.y0 = y0;
  map.units = std::move(units);
  if (!valid.is_none()) {
    const auto v = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(valid);
    if (!v || v.ndim() != 2 || v.shape(0) != a.shape(0) || v.shape(1) != a.shape(1))
      throw InvalidInputError("valid: expected a boolean array of the shape of z");
    map.valid = Eigen::Map<const ValidityMask>(v.data(), v.shape(0), v.shape(1));
  } else if (!map.z.allFinite()) {
    map.valid = map.z.array().isFinite(); // NaN marks a missing point, as the readers do
  }
  validate(map, "z");
  return map;
}

Profile make_profile(const py::handle& z, double dx, double x0, std::string units, const py::handle& valid) {
  const auto a = heights(z, 1);
  Profile p;
  p.z = Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
  p.dx = dx;
  p.x0 = x0;
  p.units = std::move(units);
  if (!valid.is_none()) {
    const auto v = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(valid);
    if (!v || v.ndim() != 1 || v.shape(0) != a.shape(0))
      throw InvalidInputError("valid: expected a boolean array of the shape of z");
    p.valid = Eigen::Map<const Eigen::Array<bool, Eigen::Dynamic, 1>>(v.data(), v.shape(0));
  } else if (!p.z.allFinite()) {
    p.valid = p.z.array().isFinite();
  }
  validate(p, "z");
  return p;
}

} // namespace

void bind_roughness(py::module_& m) {
  py::class_<SurfaceMetadata>(m, "SurfaceMetadata", "where a height map or profile came from (roughness/height_map.h)")
      .def_readonly("format", &SurfaceMetadata::format)
      .def_readonly("vendor", &SurfaceMetadata::vendor)
      .def_readonly("instrument", &SurfaceMetadata::instrument)
      .def_readonly("software", &SurfaceMetadata::software)
      .def_readonly("date", &SurfaceMetadata::date)
      .def_readonly("channel", &SurfaceMetadata::channel)
      .def_readonly("channel_index", &SurfaceMetadata::channel_index)
      .def_readonly("channels", &SurfaceMetadata::channels)
      .def_readonly("comment", &SurfaceMetadata::comment)
      .def_readonly("value_unit", &SurfaceMetadata::value_unit);
  py::class_<HeightMap>(m, "HeightMap",
                        "z[i, j] at x = x0 + j·dx, y = y0 + i·dy (roughness/height_map.h); NaN = missing")
      .def(py::init(&make_map), py::arg("z"), py::arg("dx") = 1.0, py::arg("dy") = py::none(), py::arg("x0") = 0.0,
           py::arg("y0") = 0.0, py::arg("units") = "m", py::arg("valid") = py::none())
      .def_readonly("z", &HeightMap::z)
      .def_property_readonly("valid",
                             [](const HeightMap& h) -> py::object {
                               if (!h.has_mask()) return py::none();
                               return py::cast(h.valid);
                             })
      .def_readonly("metadata", &HeightMap::metadata)
      .def_readonly("dx", &HeightMap::dx)
      .def_readonly("dy", &HeightMap::dy)
      .def_readonly("x0", &HeightMap::x0)
      .def_readonly("y0", &HeightMap::y0)
      .def_readonly("units", &HeightMap::units);
  py::class_<Profile>(m, "Profile", "z[k] at x = x0 + k·dx; NaN = missing")
      .def(py::init(&make_profile), py::arg("z"), py::arg("dx") = 1.0, py::arg("x0") = 0.0, py::arg("units") = "m",
           py::arg("valid") = py::none())
      .def_readonly("z", &Profile::z)
      .def_readonly("dx", &Profile::dx)
      .def_readonly("x0", &Profile::x0)
      .def_readonly("units", &Profile::units)
      .def_readonly("metadata", &Profile::metadata);

  named_enum<FormType>(m, "FormType",
                       {{"none", FormType::None},
                        {"mean", FormType::Mean},
                        {"plane", FormType::Plane},
                        {"polynomial", FormType::Polynomial},
                        {"sphere", FormType::Sphere},
                        {"cylinder", FormType::Cylinder}});
  named_enum<FilterEdge>(m, "FilterEdge",
                         {{"renormalise", FilterEdge::Renormalise}, {"periodic", FilterEdge::Periodic}});
  named_enum<SlopeScheme>(m, "SlopeScheme",
                          {{"forward", SlopeScheme::Forward},
                           {"forward_common_grid", SlopeScheme::ForwardCommonGrid},
                           {"central", SlopeScheme::Central},
                           {"shape_normalisation", SlopeScheme::ShapeNormalisation}});
  named_enum<ProfileSlopeScheme>(m, "ProfileSlopeScheme",
                                 {{"forward", ProfileSlopeScheme::Forward},
                                  {"central", ProfileSlopeScheme::Central},
                                  {"seven_point", ProfileSlopeScheme::SevenPoint}});
  py::class_<FormOptions>(m, "FormOptions")
      .def(py::init<>())
      .def_readwrite("type", &FormOptions::type)
      .def_readwrite("degree", &FormOptions::degree)
      .def_readwrite("max_iterations", &FormOptions::max_iterations);
  py::class_<ArealOptions>(m, "ArealOptions")
      .def(py::init<>())
      .def_readwrite("slope", &ArealOptions::slope)
      .def_readwrite("autocorrelation", &ArealOptions::autocorrelation)
      .def_readwrite("acf_threshold", &ArealOptions::acf_threshold)
      .def_readwrite("acf_directions", &ArealOptions::acf_directions);
  py::class_<ProfileOptions>(m, "ProfileOptions")
      .def(py::init<>())
      .def_readwrite("slope", &ProfileOptions::slope)
      .def_readwrite("sampling_lengths", &ProfileOptions::sampling_lengths)
      .def_readwrite("piecewise_linear", &ProfileOptions::piecewise_linear);
  py::class_<RoughnessChainOptions>(m, "RoughnessChainOptions", "roughness/roughness_chain.h")
      .def(py::init<>())
      .def_readwrite("form", &RoughnessChainOptions::form)
      .def_readwrite("lambda_s", &RoughnessChainOptions::lambda_s)
      .def_readwrite("lambda_c", &RoughnessChainOptions::lambda_c)
      .def_readwrite("edge", &RoughnessChainOptions::edge)
      .def_readwrite("robust", &RoughnessChainOptions::robust)
      .def_readwrite("robust_order", &RoughnessChainOptions::robust_order)
      .def_readwrite("areal", &RoughnessChainOptions::areal)
      .def_readwrite("profile", &RoughnessChainOptions::profile);

  py::class_<ArealParameters>(m, "ArealParameters", "ISO 25178-2 parameters (roughness/areal_parameters.h)")
      .def_readonly("Sa", &ArealParameters::Sa)
      .def_readonly("Sq", &ArealParameters::Sq)
      .def_readonly("Ssk", &ArealParameters::Ssk)
      .def_readonly("Sku", &ArealParameters::Sku)
      .def_readonly("Sp", &ArealParameters::Sp)
      .def_readonly("Sv", &ArealParameters::Sv)
      .def_readonly("Sz", &ArealParameters::Sz)
      .def_readonly("Sdq", &ArealParameters::Sdq)
      .def_readonly("Sdr", &ArealParameters::Sdr)
      .def_readonly("Ssc", &ArealParameters::Ssc)
      .def_readonly("Sal", &ArealParameters::Sal)
      .def_readonly("Str", &ArealParameters::Str)
      .def_readonly("points", &ArealParameters::points)
      .def_readonly("summits", &ArealParameters::summits);
  py::class_<ProfileParameters>(m, "ProfileParameters", "ISO 21920-2 / ISO 4287 parameters")
      .def_readonly("Ra", &ProfileParameters::Ra)
      .def_readonly("Rq", &ProfileParameters::Rq)
      .def_readonly("Rsk", &ProfileParameters::Rsk)
      .def_readonly("Rku", &ProfileParameters::Rku)
      .def_readonly("Rp", &ProfileParameters::Rp)
      .def_readonly("Rv", &ProfileParameters::Rv)
      .def_readonly("Rz", &ProfileParameters::Rz)
      .def_readonly("Rdq", &ProfileParameters::Rdq)
      .def_readonly("points", &ProfileParameters::points);
  py::class_<RobustFilterSummary>(m, "RobustFilterSummary")
      .def_readonly("order", &RobustFilterSummary::order)
      .def_readonly("iterations", &RobustFilterSummary::iterations)
      .def_readonly("converged", &RobustFilterSummary::converged)
      .def_readonly("c", &RobustFilterSummary::c)
      .def_readonly("zero_weight_points", &RobustFilterSummary::zero_weight_points);
  py::class_<FormRemoval>(m, "FormRemoval")
      .def_readonly("residual", &FormRemoval::residual)
      .def_readonly("form", &FormRemoval::form)
      .def_readonly("coefficients", &FormRemoval::coefficients)
      .def_readonly("rms_residual", &FormRemoval::rms_residual)
      .def_readonly("iterations", &FormRemoval::iterations);
  py::class_<ArealRoughness>(m, "ArealRoughness")
      .def_readonly("form", &ArealRoughness::form)
      .def_readonly("primary", &ArealRoughness::primary)
      .def_readonly("waviness", &ArealRoughness::waviness)
      .def_readonly("roughness", &ArealRoughness::roughness)
      .def_readonly("robust", &ArealRoughness::robust)
      .def_readonly("robust_summary", &ArealRoughness::robust_summary)
      .def_readonly("weights", &ArealRoughness::weights)
      .def_readonly("parameters", &ArealRoughness::parameters);
  py::class_<ProfileRoughness>(m, "ProfileRoughness")
      .def_readonly("levelled", &ProfileRoughness::levelled)
      .def_readonly("primary", &ProfileRoughness::primary)
      .def_readonly("waviness", &ProfileRoughness::waviness)
      .def_readonly("roughness", &ProfileRoughness::roughness)
      .def_readonly("robust", &ProfileRoughness::robust)
      .def_readonly("robust_summary", &ProfileRoughness::robust_summary)
      .def_readonly("weights", &ProfileRoughness::weights)
      .def_readonly("parameters", &ProfileRoughness::parameters);
  m.def("roughness_chain", py::overload_cast<const HeightMap&, const RoughnessChainOptions&>(&roughness_chain),
        py::arg("map"), py::arg("options") = RoughnessChainOptions{}, release_gil());
  m.def("roughness_chain", py::overload_cast<const Profile&, const RoughnessChainOptions&>(&roughness_chain),
        py::arg("profile"), py::arg("options") = RoughnessChainOptions{}, release_gil());
  m.def(
      "read_surface",
      [](const std::string& path, const std::string& channel, double dx, double dy, const std::string& units) {
        SurfaceReadOptions o;
        o.channel = channel;
        o.dx = dx;
        o.dy = dy;
        o.units = units;
        return read_surface(path, o);
      },
      py::arg("path"), py::arg("channel") = "", py::arg("dx") = 0.0, py::arg("dy") = 0.0, py::arg("units") = "",
      release_gil(),
      "read_surface (roughness/surface_io.h): a HeightMap or a Profile; channel of a multi-channel file (name or "
      "index), steps and unit of plain text matrices");
  m.def("areal_parameters", &areal_parameters, py::arg("map"), py::arg("options") = ArealOptions{}, release_gil());
  m.def("profile_parameters", &profile_parameters, py::arg("profile"), py::arg("options") = ProfileOptions{},
        release_gil());

  py::class_<PatchRoughness>(m, "PatchRoughness")
      .def_readonly("centre_vertex", &PatchRoughness::centre_vertex)
      .def_readonly("centre", &PatchRoughness::centre)
      .def_readonly("area", &PatchRoughness::area)
      .def_readonly("vertices", &PatchRoughness::vertices)
      .def_readonly("Sa", &PatchRoughness::Sa)
      .def_readonly("Sq", &PatchRoughness::Sq)
      .def_readonly("Ssk", &PatchRoughness::Ssk)
      .def_readonly("Sku", &PatchRoughness::Sku)
      .def_readonly("Sp", &PatchRoughness::Sp)
      .def_readonly("Sv", &PatchRoughness::Sv)
      .def_readonly("Sz", &PatchRoughness::Sz)
      .def_readonly("Sdq", &PatchRoughness::Sdq)
      .def_readonly("Sdr", &PatchRoughness::Sdr);
  py::class_<SurfaceReference>(m, "SurfaceReference")
      .def_readonly("points", &SurfaceReference::points)
      .def_readonly("normals", &SurfaceReference::normals)
      .def_readonly("heights", &SurfaceReference::heights)
      .def_readonly("areas", &SurfaceReference::areas)
      .def_readonly("cutoff", &SurfaceReference::cutoff);
  py::class_<ParticleRoughnessOptions>(m, "ParticleRoughnessOptions")
      .def(py::init<>())
      .def_readwrite("cutoff", &ParticleRoughnessOptions::cutoff)
      .def_readwrite("patch_radius", &ParticleRoughnessOptions::patch_radius)
      .def_readwrite("patch_centres", &ParticleRoughnessOptions::patch_centres);
  py::class_<ParticleRoughness>(m, "ParticleRoughness")
      .def_readonly("patches", &ParticleRoughness::patches)
      .def_readonly("area_weighted", &ParticleRoughness::area_weighted)
      .def_readonly("whole", &ParticleRoughness::whole)
      .def_readonly("reference", &ParticleRoughness::reference);
  method_result<MethodResult<ParticleRoughness>>(m, "ParticleRoughnessResult");
  m.def("particle_roughness", &particle_roughness, py::arg("mesh"), py::arg("options"), release_gil());
}

} // namespace grainshape::python
