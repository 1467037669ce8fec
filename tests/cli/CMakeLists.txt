# End-to-end tests of the grainshape tool: tests/cli/cli_test.py runs the built binary, one ctest test
# per case, and parses its JSON with Python's standard library (Debian's base python3 is enough).
find_program(GRAINSHAPE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(GRAINSHAPE_PYTHON3 NAMES python3)
if(NOT GRAINSHAPE_PYTHON3)
  message(STATUS "grainshape: python3 not found, CLI tests disabled")
  return()
endif()

set(cases
  version formats
  info_cube info_exact_density info_json_file info_open_mesh info_repair info_multi_particle
  missing_file bad_file bad_corpus_file batch usage_errors
  convert_roundtrip convert_repair convert_errors readers_convert readers_warnings
  characterise_cube characterise_methods characterise_csv characterise_open_mesh characterise_usage_errors
  characterise_obb_budget characterise_inward)
if(TARGET grainshape::clump)
  list(APPEND cases clump_cube clump_optimised clump_surface clump_errors)
endif()
if(TARGET grainshape::export)
  list(APPEND cases export_vtk export_yade_clumps export_lammps export_abaqus export_usage_errors export_missing_file
    convert_to_vtk)
endif()
if(TARGET grainshape::roughness)
  list(APPEND cases roughness_sinusoid roughness_shared_file roughness_bad_file roughness_robust roughness_usage_errors
    characterise_roughness)
endif()
if(TARGET grainshape::roundness)
  list(APPEND cases characterise_roundness characterise_no_inscribed_sphere)
endif()
if(TARGET grainshape::imaging)
  list(APPEND cases info_image)
  if(TARGET grainshape::clump AND TARGET grainshape::export)
    list(APPEND cases tet_mesh_inputs point_cloud_inputs convert_image)
  endif()
endif()
foreach(case IN LISTS cases)
  add_test(NAME cli.${case}
    COMMAND ${GRAINSHAPE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py
      $<TARGET_FILE:grainshape_cli> ${GRAINSHAPE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work/${case} ${case})
  set_tests_properties(cli.${case} PROPERTIES SKIP_RETURN_CODE 4 LABELS cli TIMEOUT 300
    ENVIRONMENT GRAINSHAPE_SHARED_DATA_DIR=${GRAINSHAPE_SHARED_DATA_DIR})
endforeach()
# Determinism and batch isolation (a particle's result does not depend on the rest of the batch).
set(determinism_cases)
if(TARGET grainshape::clump)
  list(APPEND determinism_cases repeat_runs_identical)
endif()
if(TARGET grainshape::imaging)
  list(APPEND determinism_cases batch_isolation_point_cloud)
endif()
foreach(case IN LISTS determinism_cases)
  add_test(NAME cli.${case}
    COMMAND ${GRAINSHAPE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/determinism_cli_test.py
      $<TARGET_FILE:grainshape_cli> ${GRAINSHAPE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work/${case} ${case})
  set_tests_properties(cli.${case} PROPERTIES SKIP_RETURN_CODE 4 LABELS cli TIMEOUT 300)
endforeach()
# Runs over many particles: --jobs, --jsonl, --resume (tests/cli/sample_cli_test.py).
foreach(case jobs_identical kill_and_resume torn_and_foreign_lines resume_usage bad_input_in_sample special_file_targets
             report report_clumps)
  add_test(NAME cli.sample_${case}
    COMMAND ${GRAINSHAPE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/sample_cli_test.py
      $<TARGET_FILE:grainshape_cli> ${GRAINSHAPE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work/sample_${case} ${case})
  set_tests_properties(cli.sample_${case} PROPERTIES SKIP_RETURN_CODE 4 LABELS cli TIMEOUT 300)
endforeach()
# clump, export and fidelity over many particles (tests/cli/commands_sample_cli_test.py).
foreach(command clump export fidelity)
  foreach(case jobs_identical kill_and_resume torn_line bad_input)
    add_test(NAME cli.${command}_${case}
      COMMAND ${GRAINSHAPE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/commands_sample_cli_test.py
        $<TARGET_FILE:grainshape_cli> ${GRAINSHAPE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work/${command}_${case}
        ${command}_${case})
    set_tests_properties(cli.${command}_${case} PROPERTIES SKIP_RETURN_CODE 4 LABELS cli TIMEOUT 400)
  endforeach()
endforeach()
# The report page in headless Chromium (skipped without chromium).
add_test(NAME cli.report_in_browser
  COMMAND ${GRAINSHAPE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
    $<TARGET_FILE:grainshape_cli> ${GRAINSHAPE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work/report_in_browser report_in_browser)
set_tests_properties(cli.report_in_browser PROPERTIES SKIP_RETURN_CODE 4 LABELS cli TIMEOUT 400)
# `grainshape fidelity` (fidelity module): its own driver, sharing cli_test.py's helpers.
if(TARGET grainshape::fidelity)
  foreach(case fidelity_sweep fidelity_select fidelity_errors fidelity_match)
    add_test(NAME cli.${case}
      COMMAND ${GRAINSHAPE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/fidelity_cli_test.py
        $<TARGET_FILE:grainshape_cli> ${GRAINSHAPE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work/${case} ${case})
    set_tests_properties(cli.${case} PROPERTIES SKIP_RETURN_CODE 4 LABELS cli TIMEOUT 300)
  endforeach()
endif()
# Instrument height formats (roughness module): tests/cli/roughness_formats_cli_test.py, sharing cli_test.py's helpers.
if(TARGET grainshape::roughness)
  foreach(case roughness_formats_local roughness_channels roughness_formats_listed roughness_text_step convert_height_to_x3p
               convert_channel_to_x3p roughness_truncated_formats)
    add_test(NAME cli.${case}
      COMMAND ${GRAINSHAPE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/roughness_formats_cli_test.py
        $<TARGET_FILE:grainshape_cli> ${GRAINSHAPE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work/${case} ${case})
    set_tests_properties(cli.${case} PROPERTIES SKIP_RETURN_CODE 4 LABELS cli TIMEOUT 300
      ENVIRONMENT GRAINSHAPE_SHARED_DATA_DIR=${GRAINSHAPE_SHARED_DATA_DIR})
  endforeach()
endif()
# Hostile inputs and option values (tests/cli/hostile_cli_test.py, sharing cli_test.py's helpers).
set(hostile_cases hostile_option_values hostile_zero_volume hostile_negligible_volume hostile_convert_float_overflow
  hostile_convert_far_from_origin)
if(TARGET grainshape::export AND TARGET grainshape::fidelity)
  list(APPEND hostile_cases hostile_isolated_vertex hostile_fidelity_options)
  if(TARGET grainshape::imaging AND TARGET grainshape::clump)
    list(APPEND hostile_cases hostile_directory_input)
  endif()
endif()
if(TARGET grainshape::export)
  list(APPEND hostile_cases hostile_export_abaqus)
endif()
if(TARGET grainshape::clump)
  list(APPEND hostile_cases hostile_clump_voxels hostile_clump_options)
endif()
if(TARGET grainshape::roughness)
  list(APPEND hostile_cases hostile_roughness_patch)
endif()
if(TARGET grainshape::imaging AND TARGET grainshape::clump)
  list(APPEND hostile_cases hostile_voxel_size)
endif()
foreach(case IN LISTS hostile_cases)
  add_test(NAME cli.${case}
    COMMAND ${GRAINSHAPE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_cli_test.py
      $<TARGET_FILE:grainshape_cli> ${GRAINSHAPE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work/${case} ${case})
  set_tests_properties(cli.${case} PROPERTIES SKIP_RETURN_CODE 4 LABELS cli TIMEOUT 120)
endforeach()
