#pragma once
/// \file combine.h
/// Several meshes as one (libigl's `combine`).

#include "grainshape/core/mesh.h"

#include <vector>

namespace grainshape {

/// All meshes as one: vertices stacked in order, face indices offset by the vertices before them;
/// normals kept only when every mesh has them. Vertices are not welded.
/// \throw InvalidInputError when the result would hold more than 2^31 − 1 vertices.
Mesh combine(const std::vector<Mesh>& meshes);

} // namespace grainshape
