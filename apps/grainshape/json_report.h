#pragma once
/// \file json_report.h
/// The JSON document of `grainshape info`, one function per section so that other modules can add
/// their own sections (shape descriptors, OBB, ...) next to these. Keys are inserted in the order
/// documented in docs/cli.md (nlohmann::ordered_json keeps insertion order).

#include "grainshape/core/checks.h"
#include "grainshape/core/convex_hull.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/mesh.h"
#include "grainshape/core/repair.h"
#include "grainshape/form/characterise.h"
#ifdef GRAINSHAPE_HAVE_ROUNDNESS // roundness module
#include "grainshape/roundness/angularity.h"
#include "grainshape/roundness/curvature.h"
#include "grainshape/roundness/roundness.h"
#endif

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace grainshape::cli {

using Json = nlohmann::ordered_json;

/// [x, y, z]
Json vector_json(const Eigen::Vector3d& v);
/// [[row 0], [row 1], [row 2]]
Json matrix_rows_json(const Eigen::Matrix3d& m);

#ifdef GRAINSHAPE_HAVE_ROUNDNESS // roundness module
/// "estimator", "mean_H", "mean_K", "total_K", "max_k1", "min_k2", "area", then "H", "K", "k1", "k2" as
/// {"mean", "min", "p05", "p50", "p95", "max"} (area-weighted).
Json curvature_json(const CurvatureSummary& s);

/// "inscribed_radius", "wadell", "wentworth", "corners" (count), "corner_list"; the angularities are
/// added by the caller ("angularity_kong_fonseca", "angularity_harkness_zervos", "harkness_zervos").
Json roundness_json(const Roundness& r);

/// {"ellipsoid", "overlap_ratio", "overlap_volume", "ellipsoid_volume"}.
Json harkness_zervos_json(const HarknessZervosAngularity& h);
#endif

/// "source", "name".
void add_identity(Json& particle, const Particle& p);

/// Counts and flags of check_mesh: "vertices" ... "self_intersections" (null when not computed),
/// "valid_solid", "problems" (only when not a valid solid), "bbox".
void add_checks(Json& particle, const MeshCheck& check);

/// "volume", "surface_area", "mass", "centroid", "inertia_tensor", "principal_inertia",
/// "principal_axes" (rows are the axes, in the order of principal_inertia).
void add_mass_properties(Json& particle, const MassProperties& mp);

/// "hull_volume", "hull_area", "convexity" (= volume / hull_volume).
void add_convex_hull(Json& particle, const ConvexHull& hull, double volume);

/// The keys `characterise` adds after "convexity" (docs/cli.md): "obb", "ellipsoid", "bounding_sphere",
/// "inscribed_sphere", "orientation_tensor", "sphericity_wadell", "form". A method that
/// failed appears as {"error": message}; a section that was not requested is absent, and so are
/// "inscribed_sphere" and "sphericity_wadell" when report.from_vertices.
void add_characterisation(Json& particle, const FormReport& report);

/// One "form" entry: "dimensions" [S, I, L], "zingg", "kong_fonseca", "potticary", "angelidakis",
/// "krumbein_sphericity", "max_projection_sphericity", "effective_form", "sneed_folk_class".
Json form_indices_json(const FormIndices& f);

/// The "repair" object: every RepairReport counter and its "log".
Json repair_json(const RepairReport& report);

/// {"source", "message"} for the top-level "errors" list.
Json error_json(const std::string& source, const std::string& message);

/// Why a checked mesh is not a valid solid, one short phrase each ("open: 4 boundary edges", ...);
/// empty when check.is_valid_solid().
std::vector<std::string> solid_problems(const MeshCheck& check);

} // namespace grainshape::cli
