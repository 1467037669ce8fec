grainshape_add_test_suite(grainshape_analysis_tests
  SOURCES
    analyse_particle_test.cpp
  LIBS grainshape::analysis)
