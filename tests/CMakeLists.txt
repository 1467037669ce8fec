find_package(Catch2 REQUIRED)
include(Catch)

# Where the tests find their data. ../shared/data is optional: tests that use it skip when absent.
set(GRAINSHAPE_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(GRAINSHAPE_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

add_library(grainshape_test_main OBJECT test_main.cpp)
target_link_libraries(grainshape_test_main PUBLIC Catch2::Catch2)

function(grainshape_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE grainshape_test_main Catch2::Catch2 ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE
    GRAINSHAPE_TEST_DATA_DIR="${GRAINSHAPE_TEST_DATA_DIR}"
    GRAINSHAPE_SHARED_DATA_DIR="${GRAINSHAPE_SHARED_DATA_DIR}"
    GRAINSHAPE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  grainshape_sanitize(${name})
  catch_discover_tests(${name} PROPERTIES SKIP_RETURN_CODE 4)
endfunction()

if(TARGET grainshape::core)
  add_subdirectory(core)
  # Install the package into the build tree, then configure, build and run tests/consumer against it,
  # asking for one module only: form, export, analysis (each brings in the modules it needs).
  foreach(component form export analysis)
    if(TARGET grainshape::${component})
      set(name consumer_find_package_${component})
      if(component STREQUAL "form")
        set(name consumer_find_package) # the historical name
      endif()
      add_test(NAME ${name}
        COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_${component}
          -DGENERATOR=${CMAKE_GENERATOR}
          -DCOMPONENT=${component}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
      set_tests_properties(${name} PROPERTIES LABELS packaging)
    endif()
  endforeach()
  # A static build of core and form (its own build tree, from the same sources), installed and consumed:
  # the package config must find the private libraries the archives name (CGAL, assimp).
  if(BUILD_SHARED_LIBS)
    add_test(NAME consumer_find_package_static
      COMMAND ${CMAKE_COMMAND}
        -DSTATIC_FROM=${PROJECT_SOURCE_DIR} -DMODULES=core,form
        -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
        -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_static
        -DGENERATOR=${CMAKE_GENERATOR}
        -DCOMPONENT=form
        -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
    set_tests_properties(consumer_find_package_static PROPERTIES LABELS packaging TIMEOUT 1800)
  endif()
endif()

# The shared libraries export no private-namespace symbol (cmake/grainshape_exports.map).
if(BUILD_SHARED_LIBS)
  set(_grainshape_libs "")
  foreach(m IN LISTS GRAINSHAPE_MODULES)
    list(APPEND _grainshape_libs $<TARGET_FILE:grainshape_${m}>)
  endforeach()
  add_test(NAME exported_symbols
    COMMAND ${CMAKE_COMMAND} -DLIBS=${_grainshape_libs} -P ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.cmake)
endif()

foreach(m form roughness clump roundness export imaging fidelity analysis)
  if(TARGET grainshape::${m})
    add_subdirectory(${m})
  endif()
endforeach()
if(TARGET grainshape_cli)
  add_subdirectory(cli)
endif()
if(TARGET grainshape_python AND TARGET grainshape_cli)
  add_subdirectory(python) # pytest tests of the Python module (label python)
endif()

# catch_discover_tests splits test names at ';' (CMake list separator): such a test becomes fragments that
# match nothing and "pass" without running. This test fails when any TEST_CASE name contains one.
find_program(GRAINSHAPE_PYTHON3_NAMES NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GRAINSHAPE_PYTHON3_NAMES)
  add_test(NAME test_names_without_semicolons
    COMMAND ${GRAINSHAPE_PYTHON3_NAMES} -c "import glob,re,sys; bad=[f'{p}: {m}' for p in sorted(glob.glob('${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp')) for m in re.findall(r'TEST_CASE\\(\"([^\"]*;[^\"]*)\"', open(p, encoding='utf-8').read())]; print('\\n'.join(bad) or 'no test name contains a semicolon'); sys.exit(1 if bad else 0)")
endif()
