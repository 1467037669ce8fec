find_package(TBB REQUIRED) # tbb::global_control: results for one and several threads
grainshape_add_test_suite(grainshape_roundness_tests
  SOURCES
    curvature_test.cpp
    roundness_test.cpp
    angularity_test.cpp
    far_from_origin_test.cpp
    star_intersection_test.cpp
  LIBS grainshape::roundness TBB::tbb)
