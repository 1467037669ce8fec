# grainshape::fidelity — simplification (quadric edge collapse to N faces or a maximum error, convex and
# isochoric options), Hausdorff distance, fidelity sweeps over face and sphere counts, selection of the
# fewest faces or spheres within the user's tolerances, and samples matching a shape distribution
# (Angelidakis 2021, ch. 3 and 6). CGAL only in src/decimate.cpp and src/hausdorff.cpp.
find_package(CGAL REQUIRED)
include(${CGAL_MODULES_DIR}/CGAL_Eigen3_support.cmake)

grainshape_add_module(NAME fidelity
  SOURCES
    src/decimate.cpp
    src/hausdorff.cpp
    src/fidelity_sweep.cpp
    src/fidelity_select.cpp
    src/shape_distribution.cpp
    src/transport.cpp
  PRIVATE_LIBS CGAL::CGAL CGAL::Eigen3_support)
# LEMON 1.3.1 (Debian liblemon-dev): only its header-only network simplex and static graph, in
# src/shape_distribution.cpp; nothing from liblemon.a is needed. Its lemonConfig.cmake sets only variables.
find_path(GRAINSHAPE_LEMON_INCLUDE_DIR lemon/network_simplex.h REQUIRED)
target_include_directories(grainshape_fidelity SYSTEM PRIVATE ${GRAINSHAPE_LEMON_INCLUDE_DIR})
