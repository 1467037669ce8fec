#include "grainshape/clump/generate_clump.h"

#include "grainshape/core/exceptions.h"

namespace grainshape {

std::string to_string(ClumpMethod method) {
  switch (method) {
  case ClumpMethod::Favier: return "favier";
  case ClumpMethod::FerellecMcDowell: return "fm";
  case ClumpMethod::Edt: return "edt";
  case ClumpMethod::Optimised: return "optimised";
  }
  return "?";
}

const std::vector<ClumpMethod>& clump_methods() {
  static const std::vector<ClumpMethod> m = {ClumpMethod::Favier, ClumpMethod::FerellecMcDowell, ClumpMethod::Edt,
                                             ClumpMethod::Optimised};
  return m;
}

ClumpMethod clump_method_from_string(const std::string& name) {
  for (ClumpMethod m : clump_methods())
    if (name == to_string(m)) return m;
  throw InvalidInputError("unknown clump method '" + name + "' (known: favier, fm, edt, optimised)");
}

ClumpGeneratorOptions& ClumpGeneratorOptions::set_spheres(int spheres) {
  favier.spheres = spheres;
  ferellec_mcdowell.max_spheres = spheres;
  edt.spheres = spheres;
  optimised.spheres = spheres;
  return *this;
}

Clump generate_clump(const Mesh& mesh, ClumpMethod method, const ClumpGeneratorOptions& options) {
  switch (method) {
  case ClumpMethod::Favier: return favier_clump(mesh, options.favier);
  case ClumpMethod::FerellecMcDowell: return ferellec_mcdowell_clump(mesh, options.ferellec_mcdowell);
  case ClumpMethod::Edt: return edt_clump(mesh, options.edt);
  case ClumpMethod::Optimised: return optimised_clump(mesh, options.optimised);
  }
  throw InvalidInputError("generate_clump: unknown method");
}

Clump generate_clump(const Mesh& mesh, ClumpMethod method, int spheres) {
  if (spheres < 1)
    throw InvalidInputError("generate_clump: the sphere count must be at least 1 (got " + std::to_string(spheres) + ")");
  return generate_clump(mesh, method, ClumpGeneratorOptions{}.set_spheres(spheres));
}

} // namespace grainshape
