#pragma once
/// \file remove_unreferenced.h
/// Drop the vertices no face refers to (libigl's `remove_unreferenced`).

#include "grainshape/core/mesh.h"

#include <cstdint>

namespace grainshape {

/// Removes the vertices of `mesh` that no face refers to, with their normals, and renumbers the faces;
/// the kept vertices keep their order. Isolated vertices are not part of the surface, yet they would
/// enter its bounding box, hull and boxes. A mesh without faces is left as it is (the checks report it).
/// Face indices outside [0, num_vertices) are left untouched (the checks report them).
/// \return the number of vertices removed.
std::int64_t remove_unreferenced(Mesh& mesh);

} // namespace grainshape
