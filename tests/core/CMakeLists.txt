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
  LIBS grainshape::core)
