#pragma once
/// \file star_intersection.h
/// StarShapedSolid's signed-cone sum without the particle's checks, for callers that made them (not
/// installed).

#include <grainshape/roundness/star_intersection.h>

namespace grainshape::internal {

struct StarShapedSolidAccess {
  /// Σ_f sign(f) V(conv(o, f) ∩ S) over the faces of `surface`: V(P ∩ S) for a closed outward surface,
  /// −V(P ∩ S) for the same surface turned inside out. \pre `surface` is closed, indices valid.
  static double signed_cone_sum(const StarShapedSolid& solid, const Mesh& surface);
};

} // namespace grainshape::internal
