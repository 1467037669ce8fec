find_package(nlohmann_json 3 REQUIRED)
grainshape_add_test_suite(grainshape_analysis_tests
  SOURCES
    analyse_particle_test.cpp
    sample_statistics_test.cpp
    ordered_parallel_test.cpp
  LIBS grainshape::analysis nlohmann_json::nlohmann_json)
