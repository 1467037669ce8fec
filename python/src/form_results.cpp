// form: the result types of characterise and of each form method (docs/form.md).
#include "bindings.h"

#include <grainshape/form/characterise.h>

namespace grainshape::python {

void bind_form_results(py::module_& m) {
  named_enum<ObbMethod>(m, "ObbMethod",
                        {{"aabb", ObbMethod::Aabb},
                         {"pca", ObbMethod::Pca},
                         {"inertia", ObbMethod::Inertia},
                         {"cgal", ObbMethod::Cgal},
                         {"min_volume", ObbMethod::MinVolume},
                         {"min_area", ObbMethod::MinArea},
                         {"min_edge_sum", ObbMethod::MinEdgeSum}});
  named_enum<EllipsoidMethod>(
      m, "EllipsoidMethod",
      {{"lsq", EllipsoidMethod::Lsq}, {"inertia", EllipsoidMethod::Inertia}, {"mvee", EllipsoidMethod::Mvee}});
  named_enum<InscribedMethod>(m, "InscribedMethod",
                              {{"auto", InscribedMethod::Auto},
                               {"chebyshev_lp", InscribedMethod::ChebyshevLp},
                               {"distance_field", InscribedMethod::DistanceField},
                               {"delaunay_bound", InscribedMethod::DelaunayBound}});
  named_enum<ZinggClass>(m, "ZinggClass",
                         {{"disc", ZinggClass::Disc},
                          {"spheroid", ZinggClass::Spheroid},
                          {"blade", ZinggClass::Blade},
                          {"rod", ZinggClass::Rod}});
  named_enum<AngelidakisClass>(m, "AngelidakisClass",
                               {{"flat", AngelidakisClass::Flat},
                                {"compact", AngelidakisClass::Compact},
                                {"bladed", AngelidakisClass::Bladed},
                                {"elongated", AngelidakisClass::Elongated}});
  named_enum<SneedFolkClass>(m, "SneedFolkClass",
                             {{"C", SneedFolkClass::Compact},
                              {"CP", SneedFolkClass::CompactPlaty},
                              {"CB", SneedFolkClass::CompactBladed},
                              {"CE", SneedFolkClass::CompactElongate},
                              {"P", SneedFolkClass::Platy},
                              {"B", SneedFolkClass::Bladed},
                              {"E", SneedFolkClass::Elongate},
                              {"VP", SneedFolkClass::VeryPlaty},
                              {"VB", SneedFolkClass::VeryBladed},
                              {"VE", SneedFolkClass::VeryElongate}});

  py::class_<Obb>(m, "Obb", "A box: axes are columns, extents S ≤ I ≤ L along them (form/obb.h)")
      .def_readonly("center", &Obb::center)
      .def_readonly("axes", &Obb::axes)
      .def_readonly("extents", &Obb::extents)
      .def_readonly("volume", &Obb::volume)
      .def_readonly("surface_area", &Obb::surface_area)
      .def_readonly("method", &Obb::method)
      .def_readonly("lower_bound", &Obb::lower_bound)
      .def_readonly("optimality_gap", &Obb::optimality_gap);
  py::class_<ObbResult>(m, "ObbResult")
      .def_readonly("method", &ObbResult::method)
      .def_readonly("value", &ObbResult::value)
      .def_readonly("error", &ObbResult::error)
      .def_property_readonly("ok", &ObbResult::ok);
  py::class_<Ellipsoid>(m, "Ellipsoid", "semi_axes c ≤ b ≤ a along the columns of axes (form/ellipsoid_fit.h)")
      .def_readonly("center", &Ellipsoid::center)
      .def_readonly("axes", &Ellipsoid::axes)
      .def_readonly("semi_axes", &Ellipsoid::semi_axes)
      .def_readonly("residual", &Ellipsoid::residual)
      .def_readonly("iterations", &Ellipsoid::iterations)
      .def_readonly("method", &Ellipsoid::method);
  py::class_<EllipsoidResult>(m, "EllipsoidResult")
      .def_readonly("method", &EllipsoidResult::method)
      .def_readonly("value", &EllipsoidResult::value)
      .def_readonly("error", &EllipsoidResult::error)
      .def_property_readonly("ok", &EllipsoidResult::ok);
  py::class_<Sphere>(m, "Sphere").def_readonly("center", &Sphere::center).def_readonly("radius", &Sphere::radius);
  py::class_<BoundingSphere>(m, "BoundingSphere")
      .def_readonly("sphere", &BoundingSphere::sphere)
      .def_readonly("support", &BoundingSphere::support);
  py::class_<InscribedSphere>(m, "InscribedSphere")
      .def_readonly("sphere", &InscribedSphere::sphere)
      .def_readonly("method", &InscribedSphere::method)
      .def_readonly("upper_bound", &InscribedSphere::upper_bound);
  py::class_<OrientationTensor>(m, "OrientationTensor")
      .def_readonly("tensor", &OrientationTensor::tensor)
      .def_readonly("eigenvalues", &OrientationTensor::eigenvalues)
      .def_readonly("eigenvectors", &OrientationTensor::eigenvectors)
      .def_readonly("compactness", &OrientationTensor::compactness)
      .def_readonly("flatness", &OrientationTensor::flatness)
      .def_readonly("elongation", &OrientationTensor::elongation);
  method_result<MethodResult<BoundingSphere>>(m, "BoundingSphereResult");
  method_result<MethodResult<InscribedSphere>>(m, "InscribedSphereResult");
  method_result<MethodResult<OrientationTensor>>(m, "OrientationTensorResult");

  py::class_<FormDimensions>(m, "FormDimensions")
      .def(py::init([](double S, double I, double L) {
             return FormDimensions{S, I, L};
           }),
           py::arg("S"), py::arg("I"), py::arg("L"))
      .def_readonly("S", &FormDimensions::S)
      .def_readonly("I", &FormDimensions::I)
      .def_readonly("L", &FormDimensions::L);
  py::class_<ZinggIndices>(m, "ZinggIndices")
      .def_readonly("flatness", &ZinggIndices::flatness)
      .def_readonly("elongation", &ZinggIndices::elongation)
      .def_readonly("shape_class", &ZinggIndices::shape_class);
  py::class_<KongFonsecaIndices>(m, "KongFonsecaIndices")
      .def_readonly("flatness", &KongFonsecaIndices::flatness)
      .def_readonly("elongation", &KongFonsecaIndices::elongation);
  py::class_<PotticaryIndices>(m, "PotticaryIndices")
      .def_readonly("flatness", &PotticaryIndices::flatness)
      .def_readonly("elongation", &PotticaryIndices::elongation)
      .def_readonly("compactness", &PotticaryIndices::compactness);
  py::class_<AngelidakisIndices>(m, "AngelidakisIndices")
      .def_readonly("flatness", &AngelidakisIndices::flatness)
      .def_readonly("elongation", &AngelidakisIndices::elongation)
      .def_readonly("compactness", &AngelidakisIndices::compactness)
      .def_readonly("shape_class", &AngelidakisIndices::shape_class);
  py::class_<FormIndices>(m, "FormIndices", "Every dimension-based index of S ≤ I ≤ L (form/form_indices.h)")
      .def_readonly("dimensions", &FormIndices::dimensions)
      .def_readonly("zingg", &FormIndices::zingg)
      .def_readonly("kong_fonseca", &FormIndices::kong_fonseca)
      .def_readonly("potticary", &FormIndices::potticary)
      .def_readonly("angelidakis", &FormIndices::angelidakis)
      .def_readonly("krumbein_sphericity", &FormIndices::krumbein_sphericity)
      .def_readonly("max_projection_sphericity", &FormIndices::max_projection_sphericity)
      .def_readonly("effective_form", &FormIndices::effective_form)
      .def_readonly("sneed_folk_class", &FormIndices::sneed_folk_class);

  py::class_<DimensionSource> source(m, "DimensionSource", "A box or ellipsoid giving S ≤ I ≤ L; str() is its name");
  named_enum<DimensionSource::Kind>(
      source, "Kind", {{"box", DimensionSource::Kind::Box}, {"ellipsoid", DimensionSource::Kind::Ellipsoid}});
  source.def(py::init<>())
      .def(py::init(&dimension_source_from_string), py::arg("name"),
           "dimension_source_from_string: 'min_volume', 'lsq', 'ellipsoid_inertia', ...")
      .def_readwrite("kind", &DimensionSource::kind)
      .def_readwrite("box", &DimensionSource::box)
      .def_readwrite("ellipsoid", &DimensionSource::ellipsoid)
      .def("__str__", [](const DimensionSource& s) { return to_string(s); })
      .def("__repr__", [](const DimensionSource& s) { return "DimensionSource('" + to_string(s) + "')"; });
  py::implicitly_convertible<py::str, DimensionSource>();
  m.def("dimension_source_from_string", &dimension_source_from_string, py::arg("name"));

  py::class_<FormSourceResult>(m, "FormSourceResult")
      .def_readonly("source", &FormSourceResult::source)
      .def_readonly("name", &FormSourceResult::name)
      .def_readonly("value", &FormSourceResult::value)
      .def_readonly("error", &FormSourceResult::error)
      .def_property_readonly("ok", &FormSourceResult::ok);
  py::class_<SkippedQuantity>(m, "SkippedQuantity")
      .def_readonly("quantity", &SkippedQuantity::quantity)
      .def_readonly("reason", &SkippedQuantity::reason);
  py::class_<FormReport>(m, "FormReport", "characterise's result (form/characterise.h)")
      .def_readonly("mass", &FormReport::mass)
      .def_readonly("hull", &FormReport::hull)
      .def_readonly("convexity", &FormReport::convexity)
      .def_readonly("sphericity_wadell", &FormReport::sphericity_wadell)
      .def_readonly("reoriented", &FormReport::reoriented)
      .def_readonly("from_vertices", &FormReport::from_vertices)
      .def_readonly("skipped", &FormReport::skipped)
      .def_readonly("obbs", &FormReport::obbs)
      .def_readonly("ellipsoids", &FormReport::ellipsoids)
      .def_readonly("bounding_sphere", &FormReport::bounding_sphere)
      .def_readonly("inscribed_sphere", &FormReport::inscribed_sphere)
      .def_readonly("orientation_tensor", &FormReport::orientation_tensor)
      .def_readonly("forms", &FormReport::forms)
      .def(
          "obb", [](const FormReport& r, ObbMethod method) { return r.find(method); }, py::arg("method"),
          py::return_value_policy::reference_internal, "The ObbResult of that method, or None")
      .def(
          "ellipsoid", [](const FormReport& r, EllipsoidMethod method) { return r.find(method); }, py::arg("method"),
          py::return_value_policy::reference_internal, "The EllipsoidResult of that method, or None")
      .def(
          "form",
          [](const FormReport& r, const std::string& name) -> const FormSourceResult* {
            for (const FormSourceResult& f : r.forms)
              if (f.name == name) return &f;
            return nullptr;
          },
          py::arg("name"), py::return_value_policy::reference_internal,
          "The FormSourceResult of that source name, or None");
}

} // namespace grainshape::python
