#include "grainshape/form/characterise.h"

#include "internal/shared_pieces.h"

#include <grainshape/core/checks.h>
#include <grainshape/core/exceptions.h>
#include <grainshape/core/transforms.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>

namespace grainshape {

namespace {

constexpr ObbMethod all_obb_methods[] = {ObbMethod::Aabb,    ObbMethod::Pca,     ObbMethod::Inertia,
                                         ObbMethod::Cgal,    ObbMethod::MinVolume, ObbMethod::MinArea,
                                         ObbMethod::MinEdgeSum};
constexpr EllipsoidMethod all_ellipsoid_methods[] = {EllipsoidMethod::Lsq, EllipsoidMethod::Inertia,
                                                     EllipsoidMethod::Mvee};

/// Runs f and stores its value, or the message of whatever it throws.
template <class T, class F>
void attempt(MethodResult<T>& result, F&& f) {
  try {
    result.value = f();
  } catch (const std::exception& e) {
    result.error = e.what();
  } catch (...) {
    result.error = "unknown error";
  }
}

template <class T>
void add_unique(std::vector<T>& list, T m) {
  if (std::find(list.begin(), list.end(), m) == list.end()) list.push_back(m);
}

std::string count(std::int64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// Why a checked surface bounds no solid as given, e.g. "open (4 boundary edges)"; empty when it does
/// (closed, consistently oriented, non-zero signed volume).
std::string why_no_solid(const MeshCheck& c) {
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  if (c.boundary_edges > 0) add("open (" + count(c.boundary_edges, "boundary edge", "boundary edges") + ")");
  if (c.non_manifold_edges > 0)
    add("non-manifold (" + count(c.non_manifold_edges, "edge in three or more faces", "edges in three or more faces") + ")");
  if (c.inconsistent_edges > 0)
    add("inconsistently oriented (" + count(c.inconsistent_edges, "edge", "edges") + ")");
  // A non-finite volume (coordinates that overflow) is left to mass_properties, which says so.
  if (out.empty() && c.signed_volume == 0) add("closed but enclosing no volume");
  return out;
}

const char* needs_solid = "needs the solid a closed, consistently oriented surface encloses; this surface is ";

} // namespace

std::string to_string(const DimensionSource& s) {
  return s.kind == DimensionSource::Kind::Box ? to_string(s.box) : "ellipsoid_" + to_string(s.ellipsoid);
}

DimensionSource dimension_source_from_string(const std::string& name) {
  for (const ObbMethod m : all_obb_methods)
    if (name == to_string(m)) return {DimensionSource::Kind::Box, m, EllipsoidMethod::Lsq};
  const std::string prefix = "ellipsoid_";
  const std::string bare = name.starts_with(prefix) ? name.substr(prefix.size()) : name;
  for (const EllipsoidMethod m : all_ellipsoid_methods)
    if (bare == to_string(m)) return {DimensionSource::Kind::Ellipsoid, ObbMethod::MinVolume, m};
  std::string valid;
  for (const ObbMethod m : all_obb_methods) valid += to_string(m) + ", ";
  for (const EllipsoidMethod m : all_ellipsoid_methods) valid += "ellipsoid_" + to_string(m) + ", ";
  valid += "lsq, mvee";
  throw InvalidInputError("unknown dimension source '" + name + "' (valid: " + valid + ")");
}

const ObbResult* FormReport::find(ObbMethod method) const {
  for (const ObbResult& r : obbs)
    if (r.method == method) return &r;
  return nullptr;
}

const EllipsoidResult* FormReport::find(EllipsoidMethod method) const {
  for (const EllipsoidResult& r : ellipsoids)
    if (r.method == method) return &r;
  return nullptr;
}

FormReport characterise(const Mesh& input, const CharacteriseOptions& options) {
  CheckOptions check_options;
  check_options.self_intersections = false; // warnings only: the divergence theorem still applies
  return characterise(input, check_mesh(input, check_options), options);
}

FormReport characterise(const Mesh& input, const MeshCheck& check, const CharacteriseOptions& options) {
  FormReport report;
  if (input.num_vertices() == 0 || input.num_faces() == 0)
    throw InvalidInputError("characterise: the mesh is empty (" + std::to_string(input.num_vertices()) +
                            " vertices, " + std::to_string(input.num_faces()) + " faces)");
  if (!check.finite) throw InvalidInputError("characterise: the mesh has non-finite coordinates");
  if (!check.indices_valid) throw InvalidInputError("characterise: a face index is out of range");
  const std::string no_solid = why_no_solid(check);
  Mesh reversed;
  if (no_solid.empty() && check.signed_volume < 0) {
    if (!options.reorient_inward)
      throw InvalidInputError("characterise: the enclosed volume is not positive (" +
                              std::to_string(check.signed_volume) + "); the mesh is oriented inward");
    reversed = with_faces_reversed(input);
    report.reoriented = true;
  }
  const Mesh& mesh = report.reoriented ? reversed : input;
  if (!no_solid.empty()) {
    if (!options.from_vertices) {
      if (check.closed && check.oriented)
        throw InvalidInputError("characterise: the surface is " + no_solid);
      throw TopologyError("characterise: the surface is " + no_solid + "; it bounds no solid");
    }
    report.from_vertices = true;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    report.mass.volume = report.mass.surface_area = report.mass.mass = nan;
    report.convexity = report.sphericity_wadell = nan;
    const std::string reason = needs_solid + no_solid;
    for (const char* q : {"mass_properties", "convexity", "sphericity_wadell"}) report.skipped.push_back({q, reason});
    if (options.inscribed_sphere) report.skipped.push_back({"inscribed_sphere", reason});
    report.hull = convex_hull(mesh);
  } else {
    report.mass = mass_properties(mesh, options.mass);
    if (!(report.mass.volume > 0))
      throw InvalidInputError("characterise: the enclosed volume is not positive (" +
                              std::to_string(report.mass.volume) + ")");
    report.hull = convex_hull(mesh);
    report.convexity = convexity(report.mass.volume, report.hull.volume);
    report.sphericity_wadell = wadell_sphericity(report.mass.volume, report.mass.surface_area);
  }

  std::vector<ObbMethod> boxes;
  std::vector<EllipsoidMethod> ellipsoids;
  for (const ObbMethod m : options.obb_methods) add_unique(boxes, m);
  for (const EllipsoidMethod m : options.ellipsoid_methods) add_unique(ellipsoids, m);
  for (const DimensionSource& s : options.dimension_sources) {
    if (s.kind == DimensionSource::Kind::Box)
      add_unique(boxes, s.box);
    else
      add_unique(ellipsoids, s.ellipsoid);
  }

  // Without a solid, the inertia frame and the inertia-equivalent ellipsoid do not exist.
  const auto needs_mass = [&](const std::string& name) {
    if (!report.from_vertices) return false;
    report.skipped.push_back({name, needs_solid + no_solid});
    return true;
  };
  // The hull and the default mass properties are shared by the methods that need them (the exact boxes,
  // the mvee and inertia ellipsoids, the Chebyshev ball); with another density or exact arithmetic the
  // methods compute their own double, density-1 moments, so every result equals the standalone call's.
  internal::SharedPieces shared;
  shared.hull = &report.hull;
  const bool default_mass = options.mass.arithmetic == Arithmetic::Double && options.mass.density == 1.0;
  if (!report.from_vertices && default_mass) shared.mass = &report.mass;
  if (!report.from_vertices) shared.checked_solid_volume = std::abs(check.signed_volume);
  for (const ObbMethod m : boxes) {
    if (m == ObbMethod::Inertia && needs_mass("obb.inertia")) continue;
    ObbResult r;
    r.method = m;
    ObbOptions o = options.obb;
    o.method = m;
    attempt(r, [&] { return internal::oriented_bounding_box(mesh, o, shared); });
    report.obbs.push_back(std::move(r));
  }
  for (const EllipsoidMethod m : ellipsoids) {
    if (m == EllipsoidMethod::Inertia && needs_mass("ellipsoid.inertia")) continue;
    EllipsoidResult r;
    r.method = m;
    EllipsoidOptions o = options.ellipsoid;
    o.method = m;
    attempt(r, [&] { return internal::fit_ellipsoid(mesh, o, shared); });
    report.ellipsoids.push_back(std::move(r));
  }
  if (options.bounding_sphere) {
    report.bounding_sphere.emplace();
    attempt(*report.bounding_sphere, [&] { return minimal_bounding_sphere(mesh); });
  }
  if (options.inscribed_sphere && !report.from_vertices) {
    report.inscribed_sphere.emplace();
    attempt(*report.inscribed_sphere, [&] { return internal::maximal_inscribed_sphere(mesh, options.inscribed, shared); });
  }
  if (options.orientation_tensor) {
    report.orientation_tensor.emplace();
    attempt(*report.orientation_tensor, [&] { return surface_orientation_tensor(mesh); });
  }

  for (const DimensionSource& s : options.dimension_sources) {
    FormSourceResult r;
    r.source = s;
    r.name = to_string(s);
    Eigen::Vector3d dims;
    std::string failed;
    if (s.kind == DimensionSource::Kind::Box) {
      const ObbResult* box = report.find(s.box);
      if (!box) {
        report.skipped.push_back({"form." + r.name, "its box " + to_string(s.box) + " " + needs_solid + no_solid});
        continue;
      }
      if (box->ok())
        dims = box->value->extents;
      else
        failed = "bounding box " + to_string(s.box) + " failed: " + box->error;
    } else {
      const EllipsoidResult* e = report.find(s.ellipsoid);
      if (!e) {
        report.skipped.push_back(
            {"form." + r.name, "its ellipsoid " + to_string(s.ellipsoid) + " " + needs_solid + no_solid});
        continue;
      }
      if (e->ok())
        dims = 2 * e->value->semi_axes;
      else
        failed = "ellipsoid " + to_string(s.ellipsoid) + " failed: " + e->error;
    }
    if (failed.empty())
      attempt(r, [&] { return form_indices(form_dimensions(dims)); });
    else
      r.error = failed;
    report.forms.push_back(std::move(r));
  }
  return report;
}

} // namespace grainshape
