#pragma once
/// \file roughness_chain.h
/// The ISO evaluation chain as one call: F-operator (form removal, ISO 25178-2 §3.1.9), S-filter (λs),
/// L-filter (λc: the Gaussian filter of ISO 16610-61 / -21, or the robust Gaussian regression filter of
/// ISO 16610-71 / ISO/TS 16610-31), then the parameters of the S-L surface (ISO 25178-2 areal,
/// ISO 21920-2 / ISO 4287 profiles). Each step is the module's own function (form_removal.h,
/// gaussian_filter.h, robust_gaussian_filter.h, areal_parameters.h, profile_parameters.h); the chain only
/// fixes their order and hands each result to the next (docs/roughness.md, "The chain in one call").

#include "grainshape/roughness/areal_parameters.h"
#include "grainshape/roughness/form_removal.h"
#include "grainshape/roughness/gaussian_filter.h"
#include "grainshape/roughness/height_map.h"
#include "grainshape/roughness/profile_parameters.h"

#include <Eigen/Core>

namespace grainshape::roughness {

struct RoughnessChainOptions {
  /// Form removed first. Profiles take None, Mean, Plane (a line) and Polynomial (of form.degree);
  /// Sphere and Cylinder are areal only.
  FormOptions form;
  double lambda_s = 0; ///< S-filter cut-off (length units of the data); 0 = none
  double lambda_c = 0; ///< L-filter cut-off; 0 = none (roughness = primary)
  FilterEdge edge = FilterEdge::Renormalise; ///< both filters
  /// L-filter by robust Gaussian regression (ISO 16610-71 / -31) instead of the linear Gaussian filter;
  /// needs lambda_c > 0.
  bool robust = false;
  int robust_order = 0; ///< its regression order 0, 1 or 2 (robust_gaussian_filter.h); non-zero needs robust
  ArealOptions areal;   ///< parameters of maps (slope scheme, Sal/Str)
  ProfileOptions profile; ///< parameters of profiles (slope scheme, sampling lengths)
};

/// What the robust L-filter did (robust only).
struct RobustFilterSummary {
  int order = 0;
  int iterations = 0;     ///< regression passes after the linear one
  bool converged = false;
  double c = 0;           ///< final biweight cut-off (length units)
  Eigen::Index zero_weight_points = 0; ///< points the biweight ignores (outliers; missing points too)
};

struct ArealRoughness {
  FormRemoval form;    ///< the F-operator's fit; form.residual is the S-F chain's input
  HeightMap primary;   ///< after the S-filter (= form.residual without λs)
  HeightMap waviness;  ///< the L-filter's mean surface (zero without λc)
  HeightMap roughness; ///< primary − waviness: the S-L surface the parameters are of
  bool robust = false; ///< the L-filter was the robust one: then robust_summary and weights are set
  RobustFilterSummary robust_summary;
  HeightGrid weights;  ///< robust only: final biweights in [0, 1]
  ArealParameters parameters;
};

struct ProfileRoughness {
  Profile levelled;   ///< the profile with its form removed
  Profile primary, waviness, roughness;
  bool robust = false;
  RobustFilterSummary robust_summary;
  Eigen::VectorXd weights;
  ProfileParameters parameters;
};

/// Form removal → λs → λc (Gaussian or robust) → ISO 25178-2 parameters of a height map. Without the
/// robust filter the filters are gaussian_filter(form.residual, {λc, λs, edge}); with it,
/// gaussian_lowpass(·, λs, edge) when λs > 0, then robust_gaussian_filter(·, {λc, edge, order}).
/// \throw InvalidInputError for λs ≥ λc (both given), robust without λc, robust_order ≠ 0 without robust,
///        and as the steps (invalid map, bad cut-offs or degree); SolverError as remove_form.
[[nodiscard]] ArealRoughness roughness_chain(const HeightMap& map, const RoughnessChainOptions& options = {});

/// The same for a profile: remove_form(profile, degree) (none for FormType::None; degree 0 for Mean, 1
/// for Plane, form.degree for Polynomial), the filters of the profile, then ISO 21920-2 parameters.
/// \throw InvalidInputError as the areal chain, and for a Sphere or Cylinder form.
[[nodiscard]] ProfileRoughness roughness_chain(const Profile& profile, const RoughnessChainOptions& options = {});

} // namespace grainshape::roughness
