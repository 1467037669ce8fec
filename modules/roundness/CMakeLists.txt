# grainshape::roundness — discrete curvature (Meyer et al. 2003 operators, jet fitting), Wadell and
# Wentworth roundness, Kong & Fonseca and Harkness & Zervos angularity, curvature PLY output.
# CGAL only in src/mesh_intersection.cpp (corefinement, the optional method of the ellipsoid-overlap angularity;
# the default is src/star_intersection.cpp's signed cones).
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED) # faces of the signed-cone overlap and vertices of the jet fit in parallel

grainshape_add_module(NAME roundness
  SOURCES
    src/curvature.cpp
    src/curvature_io.cpp
    src/roundness.cpp
    src/angularity.cpp
    src/mesh_intersection.cpp
    src/star_intersection.cpp
    src/internal/mesh_adjacency.cpp
  PRIVATE_LIBS CGAL::CGAL TBB::tbb)
