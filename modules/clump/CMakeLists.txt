# grainshape::clump — multi-sphere clumps: generators (Favier, Ferellec–McDowell, EDT, optimised), exact
# union mass properties, clump surfaces, quality metrics. No CGAL: the power cells are clipped and
# integrated by our own code (see union_properties.h), so the module costs no CGAL translation unit of
# its own; form (for the quality metrics' form indices of the clump surface) links CGAL privately.
grainshape_add_module(NAME clump
  SOURCES
    src/clump.cpp
    src/union_properties.cpp
    src/favier.cpp
    src/ferellec_mcdowell.cpp
    src/euclidean_distance_transform.cpp
    src/optimised_clump.cpp
    src/generate_clump.cpp
    src/clump_surface.cpp
    src/clump_quality.cpp
    src/internal/voxels.cpp
    src/internal/mesh_distance.cpp)
