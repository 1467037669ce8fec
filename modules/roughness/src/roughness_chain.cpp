#include "grainshape/roughness/roughness_chain.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/roughness/robust_gaussian_filter.h"

namespace grainshape::roughness {
namespace {

void check_chain(const RoughnessChainOptions& o) {
  if (o.lambda_c > 0 && o.lambda_s > 0 && o.lambda_s >= o.lambda_c)
    throw InvalidInputError("roughness chain: lambda_s must be smaller than lambda_c");
  if (o.robust_order != 0 && !o.robust) throw InvalidInputError("roughness chain: robust_order needs the robust filter");
  if (o.robust && !(o.lambda_c > 0))
    throw InvalidInputError("roughness chain: the robust filter is an L-filter and needs lambda_c > 0");
}

RobustFilterOptions robust_options(const RoughnessChainOptions& o) {
  RobustFilterOptions r;
  r.lambda_c = o.lambda_c;
  r.edge = o.edge;
  r.order = o.robust_order;
  return r;
}

RobustFilterSummary summary(int order, int iterations, bool converged, double c, const double* weights, Eigen::Index n) {
  RobustFilterSummary s;
  s.order = order;
  s.iterations = iterations;
  s.converged = converged;
  s.c = c;
  for (Eigen::Index k = 0; k < n; ++k) s.zero_weight_points += weights[k] == 0.0 ? 1 : 0;
  return s;
}

} // namespace

ArealRoughness roughness_chain(const HeightMap& map, const RoughnessChainOptions& o) {
  check_chain(o);
  ArealRoughness r;
  r.form = remove_form(map, o.form);
  if (o.robust) {
    r.primary = o.lambda_s > 0 ? gaussian_lowpass(r.form.residual, o.lambda_s, o.edge) : r.form.residual;
    RobustFilterResult rr = robust_gaussian_filter(r.primary, robust_options(o));
    r.robust = true;
    r.robust_summary = summary(o.robust_order, rr.iterations, rr.converged, rr.c, rr.weights.data(), rr.weights.size());
    r.waviness = std::move(rr.waviness);
    r.roughness = std::move(rr.roughness);
    r.weights = std::move(rr.weights);
  } else {
    FilteredSurface f = gaussian_filter(r.form.residual, GaussianFilterOptions{o.lambda_c, o.lambda_s, o.edge});
    r.primary = std::move(f.primary);
    r.waviness = std::move(f.waviness);
    r.roughness = std::move(f.roughness);
  }
  r.parameters = areal_parameters(r.roughness, o.areal);
  return r;
}

ProfileRoughness roughness_chain(const Profile& profile, const RoughnessChainOptions& o) {
  check_chain(o);
  int degree = -1;
  switch (o.form.type) {
  case FormType::None: degree = -1; break;
  case FormType::Mean: degree = 0; break;
  case FormType::Plane: degree = 1; break;
  case FormType::Polynomial: degree = o.form.degree; break;
  case FormType::Sphere:
  case FormType::Cylinder:
    throw InvalidInputError("roughness chain: sphere and cylinder forms apply to areal maps only (a profile takes a polynomial)");
  }
  ProfileRoughness r;
  r.levelled = degree >= 0 ? remove_form(profile, degree) : profile;
  if (o.robust) {
    r.primary = o.lambda_s > 0 ? gaussian_lowpass(r.levelled, o.lambda_s, o.edge) : r.levelled;
    RobustProfileResult rr = robust_gaussian_filter(r.primary, robust_options(o));
    r.robust = true;
    r.robust_summary = summary(o.robust_order, rr.iterations, rr.converged, rr.c, rr.weights.data(), rr.weights.size());
    r.waviness = std::move(rr.waviness);
    r.roughness = std::move(rr.roughness);
    r.weights = std::move(rr.weights);
  } else {
    FilteredProfile f = gaussian_filter(r.levelled, GaussianFilterOptions{o.lambda_c, o.lambda_s, o.edge});
    r.primary = std::move(f.primary);
    r.waviness = std::move(f.waviness);
    r.roughness = std::move(f.roughness);
  }
  r.parameters = profile_parameters(r.roughness, o.profile);
  return r;
}

} // namespace grainshape::roughness
