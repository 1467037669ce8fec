# Engine tests: export files loaded into the real programs (Debian packages yade, lammps, liggghts,
# calculix-ccx, python3-vtk9). Each test skips (return code 4) when its program is absent.
# Run them alone with: ctest -L engines
add_executable(grainshape_export_engine_fixture engine_fixture.cpp)
target_link_libraries(grainshape_export_engine_fixture PRIVATE grainshape::export)
target_compile_options(grainshape_export_engine_fixture PRIVATE -Wall -Wextra -Wpedantic)
grainshape_sanitize(grainshape_export_engine_fixture)
get_filename_component(GRAINSHAPE_ENGINE_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
target_compile_definitions(grainshape_export_engine_fixture PRIVATE
  GRAINSHAPE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/grains"
  GRAINSHAPE_SHARED_DATA_DIR="${GRAINSHAPE_ENGINE_SHARED_DATA_DIR}")

find_program(GRAINSHAPE_DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GRAINSHAPE_DEBIAN_PYTHON3)
  message(STATUS "grainshape: /usr/bin/python3 not found, export engine tests disabled")
  return()
endif()

set(engine_cases
  yade:clumps_A_disc0 yade:clumps_A_disc100 yade:clumps_B_disc0 yade:clumps_B_disc100
  yade:script_A yade:script_B yade:polyhedra_box yade:polyhedra_torus_hull
  yade:levelset_rock_c10 yade:levelset_rock_c20 yade:levelset_ellipsoid_c20 yade:levelset_sh_c20 yade:levelset_drop
  yade:deposit_clumps yade:deposit_polyhedra yade:deposit_potential_particles
  lammps:molecule_A lammps:molecule_B lammps:molecule_B_mm lammps:deposit_molecules
  liggghts:multisphere_A_mc liggghts:multisphere_B_mc liggghts:multisphere_B_exact liggghts:deposit_multisphere
  calculix:c3d4_box calculix:c3d10_box calculix:c3d4_ellipsoid
  vtk:polydata_box vtk:polydata_torus vtk:clump_points)
foreach(ec IN LISTS engine_cases)
  string(REPLACE ":" ";" parts ${ec})
  list(GET parts 0 engine)
  list(GET parts 1 case)
  add_test(NAME engine.${engine}.${case}
    COMMAND ${GRAINSHAPE_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_engine.py ${engine} ${case}
      $<TARGET_FILE:grainshape_export_engine_fixture> ${CMAKE_CURRENT_BINARY_DIR}/work/${engine}.${case})
  set_tests_properties(engine.${engine}.${case} PROPERTIES LABELS "engines;export" SKIP_RETURN_CODE 4 TIMEOUT 600)
endforeach()
