#include "grainshape/fidelity/fidelity_sweep.h"

#include <grainshape/clump/clump_surface.h>
#include <grainshape/clump/union_properties.h>
#include <grainshape/core/convex_hull.h>
#include <grainshape/core/exceptions.h>
#include <grainshape/roundness/curvature.h>
#include <grainshape/roundness/roundness.h>

#include <cmath>
#include <numbers>

namespace grainshape {

std::string to_string(FidelityLevel::Kind k) {
  switch (k) {
  case FidelityLevel::Kind::Original: return "original";
  case FidelityLevel::Kind::ConvexHull: return "hull";
  case FidelityLevel::Kind::Faces: return "faces";
  case FidelityLevel::Kind::Spheres: return "spheres";
  }
  return "?";
}

int FidelityReport::metric_index(const std::string& name) const {
  for (std::size_t i = 0; i < metric_names.size(); ++i)
    if (metric_names[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

constexpr int kGlobalCount = static_cast<int>(FidelityMetric::S); // volume … inertia.3
constexpr int kFormIndexCount = static_cast<int>(FidelityMetric::RoundnessWadell) - kGlobalCount;

/// Index in a metric list of `sources` dimension sources (and roundness when `roundness`), or −1.
int metric_position(FidelityMetric m, std::size_t sources, bool roundness, std::size_t source) {
  const int k = static_cast<int>(m);
  if (k < kGlobalCount) return k;
  if (m == FidelityMetric::RoundnessWadell) return roundness ? kGlobalCount + kFormIndexCount * static_cast<int>(sources) : -1;
  if (source >= sources) return -1;
  return kGlobalCount + kFormIndexCount * static_cast<int>(source) + (k - kGlobalCount);
}

} // namespace

std::string to_string(FidelityMetric m) {
  switch (m) {
  case FidelityMetric::Volume: return "volume";
  case FidelityMetric::Area: return "area";
  case FidelityMetric::Sphericity: return "sphericity";
  case FidelityMetric::Convexity: return "convexity";
  case FidelityMetric::Inertia1: return "inertia.1";
  case FidelityMetric::Inertia2: return "inertia.2";
  case FidelityMetric::Inertia3: return "inertia.3";
  case FidelityMetric::S: return "S";
  case FidelityMetric::I: return "I";
  case FidelityMetric::L: return "L";
  case FidelityMetric::ZinggFlatness: return "zingg.flatness";
  case FidelityMetric::ZinggElongation: return "zingg.elongation";
  case FidelityMetric::KongFonsecaFlatness: return "kong_fonseca.flatness";
  case FidelityMetric::KongFonsecaElongation: return "kong_fonseca.elongation";
  case FidelityMetric::PotticaryFlatness: return "potticary.flatness";
  case FidelityMetric::PotticaryElongation: return "potticary.elongation";
  case FidelityMetric::PotticaryCompactness: return "potticary.compactness";
  case FidelityMetric::AngelidakisFlatness: return "angelidakis.flatness";
  case FidelityMetric::AngelidakisElongation: return "angelidakis.elongation";
  case FidelityMetric::AngelidakisCompactness: return "angelidakis.compactness";
  case FidelityMetric::KrumbeinSphericity: return "krumbein_sphericity";
  case FidelityMetric::MaxProjectionSphericity: return "max_projection_sphericity";
  case FidelityMetric::EffectiveForm: return "effective_form";
  case FidelityMetric::RoundnessWadell: return "roundness.wadell";
  }
  return "?";
}

bool is_per_dimension_source(FidelityMetric m) {
  return static_cast<int>(m) >= kGlobalCount && m != FidelityMetric::RoundnessWadell;
}

int fidelity_metric_index(FidelityMetric metric, const FidelityOptions& options, std::size_t source) {
  return metric_position(metric, options.dimension_sources.size(), options.roundness, source);
}

int FidelityReport::index(FidelityMetric metric, std::size_t source) const {
  return metric_position(metric, dimension_sources, roundness, source);
}

namespace {

void append_form(std::vector<double>& out, const FormIndices& f) {
  // In the order of FidelityMetric S … EffectiveForm.
  const double v[kFormIndexCount] = {f.dimensions.S, f.dimensions.I, f.dimensions.L, f.zingg.flatness, f.zingg.elongation,
                                     f.kong_fonseca.flatness, f.kong_fonseca.elongation, f.potticary.flatness,
                                     f.potticary.elongation, f.potticary.compactness, f.angelidakis.flatness,
                                     f.angelidakis.elongation, f.angelidakis.compactness, f.krumbein_sphericity,
                                     f.max_projection_sphericity, f.effective_form};
  out.insert(out.end(), v, v + kFormIndexCount);
}

CharacteriseOptions characterise_options(const FidelityOptions& o) {
  CharacteriseOptions co;
  co.obb_methods.clear();
  co.ellipsoid_methods.clear();
  co.dimension_sources = o.dimension_sources;
  co.bounding_sphere = false;
  co.inscribed_sphere = false;
  co.orientation_tensor = false;
  co.from_vertices = false; // every metric compares solids: a surface that bounds none is an error here
  return co;
}

/// Metrics of a surface; volume/area/inertia optionally replaced (clumps: exact union values).
std::vector<double> surface_metrics(const Mesh& mesh, const FidelityOptions& o, const UnionProperties* exact) {
  const FormReport rep = characterise(mesh, characterise_options(o));
  const double volume = exact ? exact->volume : rep.mass.volume;
  const double area = exact ? exact->surface_area : rep.mass.surface_area;
  const Eigen::Vector3d moments = exact ? exact->principal_moments : rep.mass.principal_moments;
  std::vector<double> v;
  v.reserve(7 + kFormIndexCount * o.dimension_sources.size() + 1);
  v.push_back(volume);
  v.push_back(area);
  v.push_back(std::cbrt(36.0 * std::numbers::pi * volume * volume) / area); // Wadell 1932
  v.push_back(exact ? volume / rep.hull.volume : rep.convexity);
  for (int k = 0; k < 3; ++k) v.push_back(moments[k]);
  for (const FormSourceResult& f : rep.forms) {
    if (f.ok()) {
      append_form(v, *f.value);
    } else {
      v.insert(v.end(), kFormIndexCount, std::numeric_limits<double>::quiet_NaN());
    }
  }
  if (o.roundness) {
    double wadell = std::numeric_limits<double>::quiet_NaN();
    try {
      wadell = roundness(mesh, compute_curvature(mesh)).wadell;
    } catch (const Error&) {
      // left NaN: roundness is undefined on this model (e.g. too coarse for the inscribed sphere)
    }
    v.push_back(wadell);
  }
  return v;
}

} // namespace

std::vector<std::string> fidelity_metric_names(const FidelityOptions& o) {
  std::vector<std::string> names;
  for (int k = 0; k < kGlobalCount; ++k) names.push_back(to_string(static_cast<FidelityMetric>(k)));
  for (std::size_t s = 0; s < o.dimension_sources.size(); ++s)
    for (int k = kGlobalCount; k < kGlobalCount + kFormIndexCount; ++k) {
      const std::string n = to_string(static_cast<FidelityMetric>(k));
      names.push_back(s == 0 ? n : to_string(o.dimension_sources[s]) + ":" + n);
    }
  if (o.roundness) names.push_back(to_string(FidelityMetric::RoundnessWadell));
  return names;
}

std::vector<double> fidelity_metrics(const Mesh& mesh, const FidelityOptions& o) { return surface_metrics(mesh, o, nullptr); }

std::vector<double> fidelity_metrics(const Clump& clump, const FidelityOptions& o, Mesh* surface) {
  const UnionProperties u = union_properties(clump);
  ClumpSurfaceOptions so;
  so.resolution = o.clump_surface_resolution;
  ClumpSurface cs = clump_surface(clump, so);
  std::vector<double> v = surface_metrics(cs.mesh, o, &u);
  if (surface) *surface = std::move(cs.mesh);
  return v;
}

std::vector<double> relative_errors(const std::vector<double>& values, const std::vector<double>& reference) {
  if (values.size() != reference.size()) throw InvalidInputError("relative_errors: the two lists differ in length");
  std::vector<double> e(values.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::isfinite(values[i]) && std::isfinite(reference[i]) && reference[i] != 0)
      e[i] = (values[i] - reference[i]) / std::abs(reference[i]);
  return e;
}

bool is_dimensional_metric(const std::string& name) {
  const auto colon = name.rfind(':');
  const std::string base = colon == std::string::npos ? name : name.substr(colon + 1);
  for (const char* d : {"volume", "area", "inertia.1", "inertia.2", "inertia.3", "S", "I", "L"})
    if (base == d) return true;
  return false;
}

std::vector<double> fidelity_errors(const std::vector<double>& values, const std::vector<double>& reference,
                                    const std::vector<std::string>& names) {
  if (values.size() != reference.size() || values.size() != names.size())
    throw InvalidInputError("fidelity_errors: values, reference and names differ in length");
  std::vector<double> e = relative_errors(values, reference);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!is_dimensional_metric(names[i]))
      e[i] = std::isfinite(values[i]) && std::isfinite(reference[i]) ? values[i] - reference[i] : std::numeric_limits<double>::quiet_NaN();
  return e;
}

FidelityLevel faces_level(const Mesh& mesh, long faces, const std::vector<double>& original, const FidelityOptions& o) {
  FidelityLevel l;
  l.kind = FidelityLevel::Kind::Faces;
  l.method = to_string(o.decimate.policy) + (o.decimate.convex ? "+convex" : "") + (o.decimate.isochoric ? "+isochoric" : "");
  l.target = faces;
  try {
    DecimateOptions d = o.decimate;
    d.target_faces = faces;
    DecimateResult r = decimate(mesh, d);
    l.count = r.faces;
    l.hausdorff = r.hausdorff;
    l.volume_change = r.volume_change;
    l.values = fidelity_metrics(r.mesh, o);
    l.errors = fidelity_errors(l.values, original, fidelity_metric_names(o));
    l.mesh = std::move(r.mesh);
  } catch (const Error& e) {
    l.error = e.what();
  }
  return l;
}

FidelityLevel spheres_level(const Mesh& mesh, ClumpMethod method, int spheres, const std::vector<double>& original,
                            const FidelityOptions& o) {
  FidelityLevel l;
  l.kind = FidelityLevel::Kind::Spheres;
  l.method = to_string(method);
  l.target = spheres;
  try {
    l.clump = generate_clump(mesh, method, spheres);
    l.count = static_cast<long>(l.clump.size());
    l.values = fidelity_metrics(l.clump, o, &l.mesh);
    l.errors = fidelity_errors(l.values, original, fidelity_metric_names(o));
  } catch (const Error& e) {
    l.error = e.what();
  }
  return l;
}

FidelityReport fidelity_sweep(const Mesh& mesh, const std::vector<long>& faces, const std::vector<int>& spheres,
                              const std::vector<ClumpMethod>& methods, const FidelityOptions& o) {
  FidelityReport rep;
  rep.metric_names = fidelity_metric_names(o);
  rep.dimension_sources = o.dimension_sources.size();
  rep.roundness = o.roundness;
  FidelityLevel orig;
  orig.kind = FidelityLevel::Kind::Original;
  orig.method = "original";
  orig.count = static_cast<long>(mesh.num_faces());
  orig.values = fidelity_metrics(mesh, o);
  orig.errors.assign(orig.values.size(), 0.0);
  orig.mesh = mesh;
  const std::vector<double> reference = orig.values;
  rep.levels.push_back(std::move(orig));

  FidelityLevel hull;
  hull.kind = FidelityLevel::Kind::ConvexHull;
  hull.method = "hull";
  try {
    hull.mesh = convex_hull(mesh).mesh;
    hull.count = static_cast<long>(hull.mesh.num_faces());
    hull.values = fidelity_metrics(hull.mesh, o);
    hull.errors = fidelity_errors(hull.values, reference, rep.metric_names);
  } catch (const Error& e) {
    hull.error = e.what();
  }
  rep.levels.push_back(std::move(hull));

  for (long f : faces) rep.levels.push_back(faces_level(mesh, f, reference, o));
  for (ClumpMethod m : methods)
    for (int s : spheres) rep.levels.push_back(spheres_level(mesh, m, s, reference, o));
  return rep;
}

} // namespace grainshape
