#pragma once
/// \file inscribed_sphere.h
/// The largest sphere inside a particle. SHAPE (Angelidakis et al. 2021) estimates it from a Euclidean
/// distance transform of a voxel image (0.51 for a unit cube, 0.4272 for its Dodecahedron); here it is
/// exact for convex particles and limited only by the optimiser's tolerance otherwise.
///
/// References: \cite boyd2004 S. Boyd, L. Vandenberghe (2004), Convex Optimization, §8.5.1 (Chebyshev
/// centre of a polyhedron as an LP); \cite gaertner2000 B. Gärtner, S. Schönherr (2000), "An efficient,
/// exact, and generic quadratic programming solver for geometric optimization", SoCG (CGAL's QP solver);
/// \cite nelder1965 J.A. Nelder, R. Mead (1965), "A simplex method for function minimization", The
/// Computer Journal 7(4), 308–313.

#include <grainshape/form/bounding_sphere.h>

#include <string>

namespace grainshape {

enum class InscribedMethod {
  /// Chebyshev LP when its ball lies inside the particle (centre inside by winding number, surface no
  /// closer than r(1 − 1e-7): true for convex solids, float32 files included), else Delaunay bound. The
  /// LP is not tried when the convexity (volume / hull volume) is below 0.98.
  Auto,
  /// Exact for convex solids: max r s.t. n_i·x + r ≤ d_i over the hull's face planes (coplanar hull
  /// triangles merged), solved in exact arithmetic (CGAL QP solver, Gmpzf), so only the planes are
  /// rounded. For a non-convex particle it is the hull's inscribed sphere, which may leave the particle.
  ChebyshevLp,
  /// Max over the interior of the unsigned distance to the surface: voxel-grid seeds (inside by signed
  /// ray crossings, i.e. the winding number), refined by Nelder–Mead on AABB-tree distances from the
  /// best few seeds. The sphere returned always lies inside (its radius is its centre's distance to
  /// the surface); it may miss a global maximum narrower than the grid spacing.
  DistanceField,
  /// Branch and bound over the Delaunay tetrahedra of surface samples (the mesh vertices, refined by
  /// inserting the surface points nearest to the tetrahedra's circumcentres, which converge to the medial
  /// axis): every tetrahedron bounds the distance to the surface inside it (circumradius, edge length and
  /// a Lipschitz bound from its centroid), so the answer comes with a certified upper bound, and it stops
  /// when upper − radius ≤ relative_gap · radius; interior circumcentres seed a local ascent (sequential
  /// linear programming over the nearby triangles' distances). The
  /// sphere returned lies inside; the global maximum is within the reported bound even where two nearly
  /// equal maxima lie far apart.
  DelaunayBound,
};

/// "auto", "chebyshev_lp", "distance_field", "delaunay_bound".
std::string to_string(InscribedMethod m);

struct InscribedOptions {
  InscribedMethod method = InscribedMethod::Auto;
  /// DistanceField seed grid: voxels along the longest bounding-box side, in [4, 1024]; refined up to 8×
  /// when no voxel centre falls inside.
  int voxels_along_longest = 64;
  /// DelaunayBound: refine until (upper_bound − radius) ≤ relative_gap · radius, in [1e-12, 1].
  double relative_gap = 1e-4;
  /// DelaunayBound: stop refining at this many surface samples (≥ the vertex count + 1; the bound is
  /// still reported, only looser); 0 = 4 × the vertex count + 4,000.
  long long max_samples = 0;
};

struct InscribedSphere {
  Sphere sphere;
  InscribedMethod method = InscribedMethod::ChebyshevLp; ///< the method that actually ran
  /// No sphere inside the particle is larger than this: DelaunayBound's certificate; for the
  /// Chebyshev LP the radius itself (exact for the rounded facet planes); NaN for the distance field,
  /// which gives none.
  double upper_bound = 0;
};

/// Largest sphere inside the solid bounded by the mesh (centre and radius in length units).
/// \pre A closed, consistently and outward-oriented mesh with at least 4 vertices.
/// \throw InvalidInputError on an empty mesh, indices out of range, non-finite coordinates or a bad
///        voxels_along_longest; TopologyError on an open, inconsistently oriented or inward mesh (or one
///        enclosing no volume); SolverError when the LP or the seeding fails.
InscribedSphere maximal_inscribed_sphere(const Mesh& mesh, const InscribedOptions& options = {});

} // namespace grainshape
