#pragma once
/// \file fidelity_sweep.h
/// Fidelity of simplified particle models: characterise the original, its convex hull, every decimation
/// level (N faces) and every clump level (N spheres), and report each shape descriptor with its error
/// relative to the original — the sweep of Angelidakis 2021, §3.3 (Table 3.3, figures 3.5–3.8).

#include <grainshape/clump/clump.h>
#include <grainshape/clump/generate_clump.h> // ClumpMethod, generate_clump
#include <grainshape/core/mesh.h>
#include <grainshape/fidelity/decimate.h>
#include <grainshape/form/characterise.h>

#include <limits>
#include <string>
#include <vector>

namespace grainshape {

/// The descriptors of a fidelity report, by identity. to_string gives the names the report, the CLI's
/// JSON/CSV and the tolerances use: "volume", "area", "sphericity", "convexity", "inertia.1"–"inertia.3"
/// (principal moments, ascending), then per dimension source "S", "I", "L", "zingg.flatness",
/// "zingg.elongation", "kong_fonseca.flatness", "kong_fonseca.elongation", "potticary.flatness",
/// "potticary.elongation", "potticary.compactness", "angelidakis.flatness", "angelidakis.elongation",
/// "angelidakis.compactness", "krumbein_sphericity", "max_projection_sphericity", "effective_form"
/// (form_indices.h), and "roundness.wadell".
enum class FidelityMetric {
  Volume, Area, Sphericity, Convexity, Inertia1, Inertia2, Inertia3,
  S, I, L, ZinggFlatness, ZinggElongation, KongFonsecaFlatness, KongFonsecaElongation, PotticaryFlatness,
  PotticaryElongation, PotticaryCompactness, AngelidakisFlatness, AngelidakisElongation, AngelidakisCompactness,
  KrumbeinSphericity, MaxProjectionSphericity, EffectiveForm,
  RoundnessWadell,
};
std::string to_string(FidelityMetric metric); ///< the unprefixed name (above)
/// True for S … EffectiveForm: reported once per dimension source.
bool is_per_dimension_source(FidelityMetric metric);

struct FidelityOptions {
  /// Dimension sources of the form indices; the first one gives the unprefixed metric names
  /// ("angelidakis.flatness"), the others are prefixed with their name ("ellipsoid_lsq:angelidakis.flatness").
  /// Default: the minimal-volume box and the least-squares ellipsoid, the two the thesis compares.
  std::vector<DimensionSource> dimension_sources = {DimensionSource{},
                                                    DimensionSource{DimensionSource::Kind::Ellipsoid, ObbMethod::MinVolume,
                                                                    EllipsoidMethod::Lsq}};
  /// Wadell roundness (roundness module, default curvature estimator) as metric "roundness.wadell" —
  /// meaningful on meshes fine enough to resolve corners; costlier than the form indices.
  bool roundness = false;
  /// Decimation of the face levels (target_faces is set per level).
  DecimateOptions decimate;
  /// Grid resolution of the clump surface from which a sphere level's form indices are taken (its
  /// volume, area and inertia are the exact union values).
  int clump_surface_resolution = 64;
};

/// One model of the particle and its descriptors.
struct FidelityLevel {
  enum class Kind { Original, ConvexHull, Faces, Spheres };
  Kind kind = Kind::Original;
  std::string method;   ///< "original", "hull", the decimation policy, or the clump method
  long target = 0;      ///< requested faces or spheres (0 for original and hull)
  long count = 0;       ///< faces (original, hull, faces levels) or spheres (sphere levels) of the model
  std::vector<double> values; ///< one per FidelityReport::metric_names (NaN where a method failed)
  /// One per metric, see fidelity_errors: relative for the dimensional metrics, absolute for the
  /// dimensionless indices; 0 for the original; NaN where undefined.
  std::vector<double> errors;
  double hausdorff = -1;     ///< two-sided distance to the original surface (faces levels), −1 if not computed
  double volume_change = 0;  ///< decimation volume change before isochoric scaling (faces levels)
  Mesh mesh;                 ///< the model's surface (decimated mesh, hull, or clump surface)
  Clump clump;               ///< sphere levels only
  std::string error;         ///< empty on success; else why this level has no values
  [[nodiscard]] bool ok() const { return error.empty(); }
};
std::string to_string(FidelityLevel::Kind k); ///< "original", "hull", "faces", "spheres"

struct FidelityReport {
  std::vector<std::string> metric_names; ///< the same for every level, in this order
  std::vector<FidelityLevel> levels;     ///< original first, hull second, then faces levels, then sphere levels
  std::size_t dimension_sources = 0;     ///< FidelityOptions::dimension_sources.size() of the sweep
  bool roundness = false;                ///< FidelityOptions::roundness of the sweep
  /// Index of a metric by name (e.g. one the user typed), or −1.
  [[nodiscard]] int metric_index(const std::string& name) const;
  /// Index of `metric` in metric_names and every level's values/errors — of dimension source `source`
  /// (0: the first, unprefixed one) for the per-source metrics; −1 when the sweep did not report it.
  [[nodiscard]] int index(FidelityMetric metric, std::size_t source = 0) const;
};

/// The metric names fidelity reports for the given options: volume, area, sphericity (Wadell 1932),
/// convexity, inertia.1–3 (principal moments, ascending), then per dimension source S, I, L and the
/// indices of form_indices.h (zingg.*, kong_fonseca.*, potticary.*, angelidakis.*, krumbein_sphericity,
/// max_projection_sphericity, effective_form), then roundness.wadell when requested.
std::vector<std::string> fidelity_metric_names(const FidelityOptions& options = {});

/// Position of `metric` (of dimension source `source` for the per-source metrics) in
/// fidelity_metric_names(options); −1 when not reported (roundness without options.roundness, a source
/// beyond options.dimension_sources).
int fidelity_metric_index(FidelityMetric metric, const FidelityOptions& options, std::size_t source = 0);

/// Descriptors of one closed surface (all metrics of fidelity_metric_names, in that order).
/// \throw as characterise.
std::vector<double> fidelity_metrics(const Mesh& mesh, const FidelityOptions& options = {});

/// Descriptors of a clump: exact union volume, area and inertia (union_properties); the other metrics
/// from its watertight surface (clump_surface). Returns the surface in *surface when given.
std::vector<double> fidelity_metrics(const Clump& clump, const FidelityOptions& options = {}, Mesh* surface = nullptr);

/// (value − reference) / |reference| per entry; NaN when either is NaN or the reference is 0.
std::vector<double> relative_errors(const std::vector<double>& values, const std::vector<double>& reference);

/// True for the metrics with a unit — volume, area, inertia.1–3 and the dimensions S, I, L (of any source)
/// — whose error is relative; false for the dimensionless indices (sphericity, convexity, every form
/// index, roundness), bounded in [0, 1] and often near 0 (the elongation of an equant grain), whose
/// error is the absolute difference: a relative error of such an index is ill-conditioned.
bool is_dimensional_metric(const std::string& name);

/// Per metric: (value − reference) / |reference| when is_dimensional_metric(name), else value − reference;
/// NaN when either is NaN (or a dimensional reference is 0). 	hrow InvalidInputError on a length mismatch.
std::vector<double> fidelity_errors(const std::vector<double>& values, const std::vector<double>& reference,
                                    const std::vector<std::string>& names);

/// One model at `faces` faces (decimate) and its descriptors relative to `original` (metrics of the input).
FidelityLevel faces_level(const Mesh& mesh, long faces, const std::vector<double>& original, const FidelityOptions& options = {});
/// One clump of `spheres` spheres and its descriptors relative to `original`.
FidelityLevel spheres_level(const Mesh& mesh, ClumpMethod method, int spheres, const std::vector<double>& original,
                            const FidelityOptions& options = {});

/// The sweep: original, convex hull, each face count of `faces` (descending order kept as given) and each
/// sphere count of `spheres` for each clump method. A level that fails records its error and the sweep
/// goes on. \throw as characterise when the original itself cannot be characterised.
FidelityReport fidelity_sweep(const Mesh& mesh, const std::vector<long>& faces, const std::vector<int>& spheres,
                              const std::vector<ClumpMethod>& methods, const FidelityOptions& options = {});

} // namespace grainshape
