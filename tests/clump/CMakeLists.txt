grainshape_add_test_suite(grainshape_clump_tests
  SOURCES
    clump_test.cpp
    union_properties_test.cpp
    generators_test.cpp
    optimised_surface_test.cpp
    generate_clump_test.cpp
    clump_surface_test.cpp
    clump_quality_test.cpp
    far_from_origin_test.cpp
  LIBS grainshape::clump)
