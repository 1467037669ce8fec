grainshape_add_test_suite(grainshape_fidelity_tests
  SOURCES
    decimate_test.cpp
    hausdorff_test.cpp
    fidelity_sweep_test.cpp
    fidelity_select_test.cpp
    selection_cost_test.cpp
    fidelity_metric_test.cpp
    shape_distribution_test.cpp
    far_from_origin_test.cpp
    # the library's reference transport solver is private (not exported): the test compiles its own copy
    ${PROJECT_SOURCE_DIR}/modules/fidelity/src/transport.cpp
  LIBS grainshape::fidelity)
