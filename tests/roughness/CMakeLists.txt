grainshape_add_test_suite(grainshape_roughness_tests
  SOURCES
    readers_test.cpp
    formats_test.cpp
    corrupt_formats_test.cpp
    bad_input_test.cpp
    io_roundtrip_test.cpp
    areal_parameters_test.cpp
    profile_parameters_test.cpp
    gaussian_filter_test.cpp
    robust_gaussian_filter_test.cpp
    form_removal_test.cpp
    roughness_chain_test.cpp
    particle_roughness_test.cpp
  LIBS grainshape::roughness)
