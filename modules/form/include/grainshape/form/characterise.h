#pragma once
/// \file characterise.h
/// Form characterisation of one particle in one call: mass properties, convex hull, bounding boxes,
/// fitted ellipsoids, bounding and inscribed spheres, the surface orientation tensor, and every form
/// index and class of form_indices.h for each requested source of the dimensions S ≤ I ≤ L.
///
/// What is characterised (docs/form.md, "Surfaces that bound no solid as given"):
/// - a closed, consistently oriented surface enclosing a positive volume: everything;
/// - the same wound inward (negative signed volume): it still bounds one solid without ambiguity, so
///   its faces are reversed and that solid is characterised (FormReport::reoriented);
/// - any other surface (open, non-manifold edges, inconsistently oriented, enclosing no volume): only
///   what the vertices and faces define without an enclosed solid (FormReport::from_vertices): the
///   convex hull of the vertices, the aabb, pca, cgal and exact (min_*) boxes, the lsq and mvee
///   ellipsoids, the bounding sphere, the orientation tensor (Bagi & Orosz 2020 define it from face
///   normals up to sign) and the form indices of those sources. Volume, mass properties, convexity,
///   Wadell sphericity, the inscribed sphere, the inertia box and the inertia ellipsoid need the solid
///   and are listed in FormReport::skipped with the reason.

#include <grainshape/core/checks.h>
#include <grainshape/core/convex_hull.h>
#include <grainshape/core/mass_properties.h>
#include <grainshape/core/mesh.h>
#include <grainshape/form/bounding_sphere.h>
#include <grainshape/form/ellipsoid_fit.h>
#include <grainshape/form/form_indices.h>
#include <grainshape/form/inscribed_sphere.h>
#include <grainshape/form/obb.h>
#include <grainshape/form/orientation_tensor.h>

#include <optional>
#include <string>
#include <vector>

namespace grainshape {

/// Where the dimensions S ≤ I ≤ L come from: the extents of a bounding box, or the full axis lengths
/// (2c ≤ 2b ≤ 2a) of a fitted ellipsoid.
struct DimensionSource {
  enum class Kind { Box, Ellipsoid };
  Kind kind = Kind::Box;
  ObbMethod box = ObbMethod::MinVolume;         ///< when kind == Box
  EllipsoidMethod ellipsoid = EllipsoidMethod::Lsq; ///< when kind == Ellipsoid
};

/// Canonical names: the ObbMethod name ("min_volume", "aabb", "inertia", ...) for a box and
/// "ellipsoid_<method>" ("ellipsoid_lsq", "ellipsoid_inertia", "ellipsoid_mvee") for an ellipsoid.
std::string to_string(const DimensionSource& source);

/// Parses a source name: any ObbMethod name (to_string(ObbMethod)), "ellipsoid_<m>" for any
/// EllipsoidMethod name, or a bare ellipsoid name that is not also a box name ("lsq", "mvee";
/// "inertia" is the inertia-aligned box, the inertia-equivalent ellipsoid is "ellipsoid_inertia").
/// \throw InvalidInputError for any other name; the message lists the valid ones.
DimensionSource dimension_source_from_string(const std::string& name);

struct CharacteriseOptions {
  /// Boxes to compute besides those the dimension sources need (each at most once, in this order first).
  std::vector<ObbMethod> obb_methods = {ObbMethod::MinVolume};
  /// Ellipsoids to fit besides those the dimension sources need.
  std::vector<EllipsoidMethod> ellipsoid_methods = {};
  /// One set of form indices per source, in this order.
  std::vector<DimensionSource> dimension_sources = {DimensionSource{}};
  bool bounding_sphere = true;    ///< minimal_bounding_sphere
  bool inscribed_sphere = true;   ///< maximal_inscribed_sphere (the costliest step for a non-convex particle)
  bool orientation_tensor = true; ///< surface_orientation_tensor
  MassPropertiesOptions mass;     ///< arithmetic and density of the mass properties
  ObbOptions obb;                 ///< seed, tolerance and work budget of the box methods; `method` is ignored
  EllipsoidOptions ellipsoid;     ///< MVEE tolerance and iterations; `method` is ignored
  InscribedOptions inscribed;     ///< inscribed-sphere method and resolution
  /// A closed, consistently oriented surface wound inward: true = characterise the solid it encloses
  /// (faces reversed, FormReport::reoriented); false = refuse it (InvalidInputError).
  bool reorient_inward = true;
  /// A surface that bounds no solid as given (open, non-manifold edges, inconsistently oriented or
  /// enclosing no volume): true = report what the vertices and faces alone define
  /// (FormReport::from_vertices); false = refuse it (TopologyError, InvalidInputError for no volume).
  bool from_vertices = true;
};

/// A quantity characterise did not compute because the surface bounds no solid, and why.
struct SkippedQuantity {
  /// The quantity: "mass_properties" (volume, surface area, mass, centroid, inertia), "convexity",
  /// "sphericity_wadell", "inscribed_sphere", "obb.inertia", "ellipsoid.inertia", or "form.<source>"
  /// for a dimension source that is one of those.
  std::string quantity;
  std::string reason; ///< e.g. "needs a closed surface; this one is open (4 boundary edges)"
};

/// The result of one auxiliary method: either `value` or the message of the exception it threw
/// (a failure of one method does not stop the others).
template <class T>
struct MethodResult {
  std::optional<T> value;
  std::string error; ///< empty on success
  [[nodiscard]] bool ok() const { return value.has_value(); }
};

struct ObbResult : MethodResult<Obb> {
  ObbMethod method = ObbMethod::MinVolume;
};

struct EllipsoidResult : MethodResult<Ellipsoid> {
  EllipsoidMethod method = EllipsoidMethod::Lsq;
};

/// Form indices from one dimension source; an error when that source's box or ellipsoid failed or its
/// dimensions are unusable (e.g. a zero extent).
struct FormSourceResult : MethodResult<FormIndices> {
  DimensionSource source;
  std::string name; ///< to_string(source)
};

struct FormReport {
  /// Of the enclosed solid (of the reversed faces when `reoriented`); default-constructed with NaN
  /// volume, area and mass when `from_vertices`.
  MassProperties mass;
  ConvexHull hull;              ///< of the vertices (the same as the solid's hull when there is one)
  double convexity = 0;         ///< V / V_hull; NaN when from_vertices
  double sphericity_wadell = 0; ///< (36πV²)^(1/3) / A; NaN when from_vertices
  /// The surface was closed, consistently oriented and wound inward: its faces were reversed and the
  /// solid it encloses was characterised (every quantity equals the outward-wound mesh's).
  bool reoriented = false;
  /// The surface bounds no solid: only the quantities of the vertices and faces were computed (the
  /// inertia box and ellipsoid are absent from obbs / ellipsoids, inscribed_sphere is empty).
  bool from_vertices = false;
  /// What from_vertices left out, in a fixed order (empty otherwise).
  std::vector<SkippedQuantity> skipped;
  std::vector<ObbResult> obbs;             ///< options.obb_methods, then those the sources add
  std::vector<EllipsoidResult> ellipsoids; ///< options.ellipsoid_methods, then those the sources add
  std::optional<MethodResult<BoundingSphere>> bounding_sphere;   ///< when requested
  std::optional<MethodResult<InscribedSphere>> inscribed_sphere; ///< when requested
  std::optional<MethodResult<OrientationTensor>> orientation_tensor; ///< when requested
  std::vector<FormSourceResult> forms; ///< one per options.dimension_sources, same order

  /// The box / ellipsoid computed by `method`, or nullptr when it was not requested or was skipped.
  [[nodiscard]] const ObbResult* find(ObbMethod method) const;
  [[nodiscard]] const EllipsoidResult* find(EllipsoidMethod method) const;
};

/// Characterise the form of a particle: the solid a closed, consistently oriented surface encloses
/// (reversed first when wound inward, unless options.reorient_inward is false), or, for any other
/// surface, what its vertices and faces define (unless options.from_vertices is false; see the file
/// comment). Topology is checked by check_mesh without the self-intersection test.
/// Mass properties (for a solid) and the convex hull are required: their errors propagate. Every other
/// method's exception is caught and recorded in its result's `error`.
/// \throw InvalidInputError on an empty mesh, non-finite coordinates, out-of-range indices or a flat
///        point set (as convex_hull); for a solid as mass_properties, and when its volume is not
///        positive; when reorient_inward is false, on an inward surface; when from_vertices is false,
///        on a closed surface enclosing no volume.
/// \throw TopologyError when from_vertices is false and the surface is open, has non-manifold edges
///        or is inconsistently oriented.
FormReport characterise(const Mesh& mesh, const CharacteriseOptions& options = {});

/// The same with the topology already checked (analyse_particle checks once, with the self-intersection
/// test or without): the result equals characterise(mesh, options).
/// \pre check == check_mesh(mesh, o) for some CheckOptions o (self-intersections are not used).
FormReport characterise(const Mesh& mesh, const MeshCheck& check, const CharacteriseOptions& options);

} // namespace grainshape
