#pragma once
/// \file generate_clump.h
/// One entry point to the clump generators of this module, by method: Favier et al. 1999 (favier.h),
/// Ferellec & McDowell 2010 (ferellec_mcdowell.h), the Euclidean distance transform of CLUMP
/// (Angelidakis et al. 2021; euclidean_distance_transform.h) and grainshape's optimised clump
/// (optimised_clump.h). Callers that choose the method at run time (the CLI's `clump`, fidelity sweeps)
/// use this instead of a dispatch of their own (docs/clump.md, header table).
#include "grainshape/clump/clump.h"
#include "grainshape/clump/euclidean_distance_transform.h"
#include "grainshape/clump/favier.h"
#include "grainshape/clump/ferellec_mcdowell.h"
#include "grainshape/clump/optimised_clump.h"
#include "grainshape/core/mesh.h"

#include <string>
#include <vector>

namespace grainshape {

enum class ClumpMethod { Favier, FerellecMcDowell, Edt, Optimised };

/// "favier", "fm", "edt", "optimised" (the names of Clump::method and the CLI's --method).
std::string to_string(ClumpMethod method);

/// \throw InvalidInputError for a name other than those of to_string (the message lists them).
ClumpMethod clump_method_from_string(const std::string& name);

/// Every method, in the order above.
const std::vector<ClumpMethod>& clump_methods();

/// The options of every generator; generate_clump uses the one of its method, unchanged.
struct ClumpGeneratorOptions {
  FavierOptions favier;
  FerellecMcDowellOptions ferellec_mcdowell;
  EdtOptions edt;
  OptimisedClumpOptions optimised;

  /// Sets the sphere count of every method: `spheres` of favier, edt and optimised, the cap max_spheres
  /// of ferellec_mcdowell (which, like edt, may stop with fewer). Returns *this.
  ClumpGeneratorOptions& set_spheres(int spheres);
};

/// The clump of `mesh` by `method` with that method's options: exactly favier_clump(mesh,
/// options.favier), ferellec_mcdowell_clump(mesh, options.ferellec_mcdowell), edt_clump(mesh,
/// options.edt) or optimised_clump(mesh, options.optimised).
/// \pre a closed, outward mesh. \throw as the generator (InvalidInputError, TopologyError).
Clump generate_clump(const Mesh& mesh, ClumpMethod method, const ClumpGeneratorOptions& options = {});

/// A clump of `spheres` spheres (at most, for fm and edt) with the method's defaults otherwise:
/// generate_clump(mesh, method, ClumpGeneratorOptions{}.set_spheres(spheres)).
/// \throw InvalidInputError when spheres < 1; as the generator.
Clump generate_clump(const Mesh& mesh, ClumpMethod method, int spheres);

} // namespace grainshape
