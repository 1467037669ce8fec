grainshape_add_test_suite(grainshape_export_tests
  SOURCES
    export_options_test.cpp
    vtk_test.cpp
    yade_test.cpp
    yade_levelset_test.cpp
    lammps_test.cpp
    clump_formats_test.cpp
    polyhedral_formats_test.cpp
    abaqus_test.cpp
    targets_test.cpp
    far_from_origin_test.cpp
  LIBS grainshape::export)
# The engine tests (label "engines"): the same files loaded into YADE, LAMMPS, LIGGGHTS, CalculiX and VTK.
add_subdirectory(engines)
