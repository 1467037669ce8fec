# grainshape::core — mesh type, I/O, checks and repair, mass properties, convex hull, transforms.
# CGAL is confined to self_intersections.cpp, convex_hull.cpp and signed_distance_grid.cpp (AABB tree); GMP to mass_properties_exact.cpp;
# assimp to io_assimp.cpp; nlohmann-json to io_gltf.cpp; libzip and pugixml to io_3mf.cpp (linked by
# full path, as the roughness module does for X3P, so that a static build's exported target needs no
# imported targets of theirs).
find_package(CGAL REQUIRED)
find_path(GRAINSHAPE_NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)
find_path(GRAINSHAPE_ZIP_INCLUDE_DIR zip.h REQUIRED)
find_library(GRAINSHAPE_ZIP_LIBRARY zip REQUIRED)
find_path(GRAINSHAPE_PUGIXML_INCLUDE_DIR pugixml.hpp REQUIRED)
find_library(GRAINSHAPE_PUGIXML_LIBRARY pugixml REQUIRED)
find_package(assimp REQUIRED)
find_package(TBB REQUIRED) # parallel stages of the checks (src/checks.cpp, src/self_intersections.cpp)
find_library(GRAINSHAPE_GMPXX_LIBRARY gmpxx REQUIRED)
find_library(GRAINSHAPE_GMP_LIBRARY gmp REQUIRED)

grainshape_add_module(NAME core
  SOURCES
    src/io.cpp
    src/remove_unreferenced.cpp
    src/combine.cpp
    src/io_stl.cpp
    src/io_obj.cpp
    src/io_ply.cpp
    src/io_off.cpp
    src/io_assimp.cpp
    src/io_gltf.cpp
    src/io_3mf.cpp
    src/checks.cpp
    src/self_intersections.cpp
    src/repair.cpp
    src/mass_properties.cpp
    src/mass_properties_exact.cpp
    src/convex_hull.cpp
    src/signed_distance_grid.cpp
    src/transforms.cpp
    src/primitives.cpp
    src/internal/topology.cpp
    src/internal/weld.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS CGAL::CGAL TBB::tbb assimp::assimp ${GRAINSHAPE_GMPXX_LIBRARY} ${GRAINSHAPE_GMP_LIBRARY}
    ${GRAINSHAPE_ZIP_LIBRARY} ${GRAINSHAPE_PUGIXML_LIBRARY})
target_include_directories(grainshape_core SYSTEM PRIVATE
  ${GRAINSHAPE_NLOHMANN_JSON_INCLUDE_DIR} ${GRAINSHAPE_ZIP_INCLUDE_DIR} ${GRAINSHAPE_PUGIXML_INCLUDE_DIR})
# -frounding-math (from CGAL::CGAL) is needed only where CGAL runs; it is harmless elsewhere.
