cmake_minimum_required(VERSION 3.25)
project(grainshape VERSION 0.1.0 DESCRIPTION "Shape of 3-D particles, and models of them for DEM/FEM" LANGUAGES CXX)

set(GRAINSHAPE_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # CGAL code at -O0 runs ~1000x slower (BUILD_NOTES.md); default to an optimised build.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Shared libraries keep CGAL, assimp and GMP private: a consumer needs only Eigen.
option(BUILD_SHARED_LIBS "Build grainshape modules as shared libraries" ON)
option(GRAINSHAPE_BUILD_APPS "Build the grainshape command-line tool" ${GRAINSHAPE_TOP_LEVEL})
option(GRAINSHAPE_BUILD_VALIDATION "Build the validation/benchmark programs" ${GRAINSHAPE_TOP_LEVEL})
option(GRAINSHAPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRAINSHAPE_USE_CCACHE "Use ccache when it is installed" ON)
set(GRAINSHAPE_ALL_MODULES core form roundness roughness clump export imaging fidelity analysis)
set(GRAINSHAPE_MODULES "all" CACHE STRING "Modules to build: all, or a ;-separated subset of: ${GRAINSHAPE_ALL_MODULES}")
if(GRAINSHAPE_MODULES STREQUAL "all")
  set(GRAINSHAPE_MODULES ${GRAINSHAPE_ALL_MODULES})
endif()

if(GRAINSHAPE_USE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(GRAINSHAPE_CCACHE ccache)
  if(GRAINSHAPE_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${GRAINSHAPE_CCACHE})
  endif()
endif()

# CTest before CGAL: CGAL's CMake declares option(BUILD_TESTING OFF).
include(CTest)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GrainshapeModule)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Module dependency graph, declared here only: each entry lists the modules a module needs.
# grainshape_add_module links them, the subset check below reads them, and the installed package config
# is generated from them (GRAINSHAPE_PACKAGE_DEPS).
set(GRAINSHAPE_DEPS_core "")
set(GRAINSHAPE_DEPS_form core)
set(GRAINSHAPE_DEPS_roughness core)
set(GRAINSHAPE_DEPS_clump core form)
set(GRAINSHAPE_DEPS_roundness core form)
set(GRAINSHAPE_DEPS_export core form clump)
set(GRAINSHAPE_DEPS_imaging core)
set(GRAINSHAPE_DEPS_fidelity core form clump roundness)
set(GRAINSHAPE_DEPS_analysis core form roundness roughness)
set(GRAINSHAPE_PACKAGE_DEPS "")
foreach(m IN LISTS GRAINSHAPE_ALL_MODULES)
  string(APPEND GRAINSHAPE_PACKAGE_DEPS "set(_grainshape_deps_${m} \"${GRAINSHAPE_DEPS_${m}}\")\n")
endforeach()

foreach(m IN LISTS GRAINSHAPE_MODULES)
  if(NOT m IN_LIST GRAINSHAPE_ALL_MODULES)
    message(FATAL_ERROR "GRAINSHAPE_MODULES: unknown module '${m}' (known: ${GRAINSHAPE_ALL_MODULES})")
  endif()
  foreach(d IN LISTS GRAINSHAPE_DEPS_${m})
    if(NOT d IN_LIST GRAINSHAPE_MODULES)
      message(FATAL_ERROR "GRAINSHAPE_MODULES: module '${m}' needs module '${d}'")
    endif()
  endforeach()
endforeach()

add_subdirectory(modules/support) # private helpers of the modules (not installed)
foreach(m IN LISTS GRAINSHAPE_ALL_MODULES)
  if(m IN_LIST GRAINSHAPE_MODULES)
    add_subdirectory(modules/${m})
  endif()
endforeach()

set(_grainshape_missing_for_apps ${GRAINSHAPE_ALL_MODULES})
list(REMOVE_ITEM _grainshape_missing_for_apps ${GRAINSHAPE_MODULES})
if(GRAINSHAPE_BUILD_APPS AND NOT _grainshape_missing_for_apps)
  add_subdirectory(apps/grainshape)
elseif(GRAINSHAPE_BUILD_APPS)
  message(STATUS "grainshape: the command-line tool needs every module; not built without ${_grainshape_missing_for_apps}")
endif()
# Python bindings (docs/python.md): on by default when Python 3 and pybind11 are found.
include(python/find_python.cmake)
option(GRAINSHAPE_PYTHON "Build the Python module grainshape (pybind11) into build/python" ${GRAINSHAPE_PYTHON_AVAILABLE})
if(GRAINSHAPE_PYTHON)
  add_subdirectory(python)
endif()
if(BUILD_TESTING AND GRAINSHAPE_TOP_LEVEL)
  add_subdirectory(tests)
  add_subdirectory(examples) # built and run by ctest (label examples)
endif()
if(GRAINSHAPE_BUILD_VALIDATION)
  add_subdirectory(validation)
endif()

# API reference (optional, not part of ALL): cmake --build build --target docs -> build/docs/html/index.html.
# Public headers only; \cite keys are rendered as plain text because Doxygen's CITE_BIB_FILES needs
# bibtex (TeX Live), which the build does not install.
option(GRAINSHAPE_BUILD_DOCS "Add the 'docs' target (Doxygen API reference) when Doxygen is installed" ${GRAINSHAPE_TOP_LEVEL})
if(GRAINSHAPE_BUILD_DOCS)
  find_package(Doxygen)
  if(DOXYGEN_FOUND)
    set(_grainshape_doc_inputs "")
    foreach(m IN LISTS GRAINSHAPE_MODULES)
      list(APPEND _grainshape_doc_inputs ${PROJECT_SOURCE_DIR}/modules/${m}/include)
    endforeach()
    set(DOXYGEN_PROJECT_NAME grainshape)
    set(DOXYGEN_PROJECT_BRIEF "${PROJECT_DESCRIPTION}")
    set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/docs)
    set(DOXYGEN_GENERATE_HTML YES)
    set(DOXYGEN_GENERATE_LATEX NO)
    set(DOXYGEN_FILE_PATTERNS *.h)
    set(DOXYGEN_RECURSIVE YES)
    set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR})
    set(DOXYGEN_STRIP_FROM_INC_PATH ${_grainshape_doc_inputs})
    set(DOXYGEN_FULL_PATH_NAMES YES)
    set(DOXYGEN_EXTRACT_ALL YES)
    set(DOXYGEN_JAVADOC_AUTOBRIEF NO)
    set(DOXYGEN_QT_AUTOBRIEF NO)
    set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
    set(DOXYGEN_WARN_NO_PARAMDOC NO)
    set(DOXYGEN_WARN_LOGFILE ${PROJECT_BINARY_DIR}/docs/warnings.log)
    # \cite Key -> "[Key]" (a key of docs/references.bib).
    set(DOXYGEN_INPUT_FILTER "sed -E 's/\\\\cite[[:space:]]+([A-Za-z0-9_:-]+)/[\\1]/g'")
    doxygen_add_docs(docs ${_grainshape_doc_inputs}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      COMMENT "API reference (Doxygen) -> ${PROJECT_BINARY_DIR}/docs/html/index.html")
  else()
    message(STATUS "grainshape: Doxygen not found; no 'docs' target (apt-get install doxygen)")
  endif()
endif()

# Installable package: find_package(grainshape REQUIRED COMPONENTS core ...)
# A static archive carries its private dependencies (CGAL, assimp, zlib, libtiff) into the consumer's link,
# so the package config must find them; shared libraries resolve them themselves.
if(BUILD_SHARED_LIBS)
  set(GRAINSHAPE_STATIC_PACKAGE OFF)
else()
  set(GRAINSHAPE_STATIC_PACKAGE ON)
endif()
configure_package_config_file(cmake/grainshapeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/grainshapeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainshape)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/grainshapeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/grainshapeConfig.cmake ${PROJECT_BINARY_DIR}/grainshapeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainshape)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
