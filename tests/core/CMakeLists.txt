grainshape_add_test_suite(grainshape_core_tests
  SOURCES
    io_test.cpp
    mesh_utilities_test.cpp
    readers_test.cpp
    bad_input_test.cpp
    primitives_test.cpp
    transforms_test.cpp
    mass_properties_test.cpp
    checks_test.cpp
    repair_test.cpp
    convex_hull_test.cpp
    signed_distance_grid_test.cpp
    far_from_origin_test.cpp
    self_intersections_test.cpp
    weld_adjacency_test.cpp
    # the welding and adjacency helpers are private (not exported): the test compiles its own copies
    ${PROJECT_SOURCE_DIR}/modules/core/src/internal/weld.cpp
    ${PROJECT_SOURCE_DIR}/modules/core/src/internal/topology.cpp
  LIBS grainshape::core)
target_include_directories(grainshape_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/modules/core/src)
target_link_libraries(grainshape_core_tests PRIVATE $<BUILD_INTERFACE:grainshape_support>)
