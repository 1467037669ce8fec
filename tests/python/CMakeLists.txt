# pytest tests of the Python module (docs/python.md, "Tests"), one ctest test per file, label `python`.
# They import grainshape from build/python and run the CLI for the comparisons.
set(_py_tests test_cli_equality test_arrays test_exceptions test_threads test_clump_export test_roughness test_form
  test_inputs test_clump_quality test_tetrahedralise test_fidelity_select test_interop)
foreach(t IN LISTS _py_tests)
  add_test(NAME python.${t}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${t} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GRAINSHAPE_CLI=$<TARGET_FILE:grainshape_cli>;GRAINSHAPE_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples")
endforeach()

# grainshape.distributed on a LocalCluster (python3-distributed): each test has its own time bound; the
# whole file stays within about a minute on 2 cores.
add_test(NAME python.test_distributed
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_distributed.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.test_distributed PROPERTIES LABELS python TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GRAINSHAPE_CLI=$<TARGET_FILE:grainshape_cli>;GRAINSHAPE_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples")

# grainshape.yade inside YADE's Python (Debian's yade uses the system python3): label engines.
find_program(GRAINSHAPE_YADE yade)
if(GRAINSHAPE_YADE)
  add_test(NAME engine.yade.python_bodies
    COMMAND ${GRAINSHAPE_YADE} -n -x ${CMAKE_CURRENT_SOURCE_DIR}/yade_gravity.py ${PROJECT_SOURCE_DIR}/examples
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(engine.yade.python_bodies PROPERTIES LABELS engines TIMEOUT 300
    PASS_REGULAR_EXPRESSION "ALL PASSED" FAIL_REGULAR_EXPRESSION "FAIL "
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()

# cmake --install puts a package that Debian's python3 imports with nothing but PYTHONPATH set to the
# dist-packages folder (the module finds the libraries by its $ORIGIN RUNPATH).
add_test(NAME python.installed_package
  COMMAND sh -c "rm -rf install && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix \"$PWD/install\" >/dev/null && cd / && PYTHONPATH=\"$OLDPWD/install/${GRAINSHAPE_PYTHON_INSTALL_DIR}\" '${Python3_EXECUTABLE}' -c 'import grainshape as gs; print(gs.__file__, gs.mass_properties(gs.core.box(2.0, 1.0, 3.0)).volume)'"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.installed_package PROPERTIES LABELS python
  PASS_REGULAR_EXPRESSION "install/${GRAINSHAPE_PYTHON_INSTALL_DIR}/grainshape/__init__.py 6.0")
