find_package(ZLIB REQUIRED) # the NRRD test writes gzip data itself
find_package(TIFF REQUIRED) # and the TIFF test writes its stacks
grainshape_add_test_suite(grainshape_imaging_tests
  SOURCES
    label_surfaces_test.cpp
    smooth_surfaces_test.cpp
    load_particles_test.cpp
    image_io_test.cpp
    tiff_test.cpp
    tet_mesh_test.cpp
    surface_reconstruction_test.cpp
    label_image_test.cpp
    label_surfaces_streamed_test.cpp
  LIBS grainshape::imaging ZLIB::ZLIB TIFF::TIFF)
