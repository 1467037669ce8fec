#include "grainshape/core/combine.h"

#include "grainshape/core/exceptions.h"

#include <limits>
#include <string>

namespace grainshape {

Mesh combine(const std::vector<Mesh>& meshes) {
  Eigen::Index nv = 0, nf = 0;
  bool normals = !meshes.empty();
  for (const Mesh& m : meshes) {
    nv += m.num_vertices();
    nf += m.num_faces();
    normals = normals && m.has_normals();
  }
  if (nv > std::numeric_limits<int>::max())
    throw InvalidInputError("combine: " + std::to_string(nv) + " vertices do not fit 32-bit face indices");
  Mesh out;
  out.V.resize(nv, 3);
  out.F.resize(nf, 3);
  if (normals) out.N.resize(nv, 3);
  Eigen::Index v0 = 0, f0 = 0;
  for (const Mesh& m : meshes) {
    out.V.middleRows(v0, m.num_vertices()) = m.V;
    if (normals) out.N.middleRows(v0, m.num_vertices()) = m.N;
    out.F.middleRows(f0, m.num_faces()) = m.F.array() + static_cast<int>(v0);
    v0 += m.num_vertices();
    f0 += m.num_faces();
  }
  return out;
}

} // namespace grainshape
