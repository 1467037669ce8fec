grainshape_add_test_suite(grainshape_form_tests
  SOURCES
    obb_test.cpp
    ellipsoid_fit_test.cpp
    bounding_sphere_test.cpp
    inscribed_sphere_test.cpp
    inscribed_delaunay_test.cpp
    orientation_tensor_test.cpp
    form_indices_test.cpp
    characterise_test.cpp
    far_from_origin_test.cpp
  LIBS grainshape::form)
