# The Python module (docs/python.md): one extension, grainshape._grainshape, with a submodule per C++
# module, plus the pure-Python package around it. Both go to build/python/grainshape, so that
# PYTHONPATH=build/python python3 -c "import grainshape" works after the normal build.
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "GRAINSHAPE_PYTHON=ON needs Python 3 development files and pybind11 (apt-get install pybind11-dev python3-pybind11)")
endif()
if(_grainshape_python_missing_modules)
  message(FATAL_ERROR "GRAINSHAPE_PYTHON=ON needs every module; missing: ${_grainshape_python_missing_modules}")
endif()

set(GRAINSHAPE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/grainshape)
set(GRAINSHAPE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "Where cmake --install puts the grainshape package, relative to the prefix (Debian's python3 searches lib/python3/dist-packages of /usr and /usr/local)")

# NO_EXTRAS: no LTO (it moves every binding TU's code generation into one slow link step).
pybind11_add_module(grainshape_python MODULE NO_EXTRAS
  src/module.cpp
  src/arrays.cpp
  src/core.cpp
  src/core_mesh.cpp
  src/form.cpp
  src/form_results.cpp
  src/roundness.cpp
  src/roughness.cpp
  src/clump.cpp
  src/export.cpp
  src/imaging.cpp
  src/fidelity.cpp
  src/analysis.cpp
  src/sample.cpp)
set_target_properties(grainshape_python PROPERTIES
  OUTPUT_NAME _grainshape
  LIBRARY_OUTPUT_DIRECTORY ${GRAINSHAPE_PYTHON_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# Installed, the module finds the libraries relative to itself (any --prefix), else where configured.
file(RELATIVE_PATH _grainshape_python_to_lib ${CMAKE_INSTALL_PREFIX}/${GRAINSHAPE_PYTHON_INSTALL_DIR}/grainshape
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(grainshape_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_grainshape_python_to_lib};${CMAKE_INSTALL_FULL_LIBDIR}")
# The glue only converts arguments and results; -O1 halves the compile time of these template-heavy TUs.
target_compile_options(grainshape_python PRIVATE -O1 -Wall -Wextra)
foreach(m IN LISTS GRAINSHAPE_ALL_MODULES)
  target_link_libraries(grainshape_python PRIVATE grainshape::${m})
endforeach()
# src/sample.cpp renders --jsonl records with the JSON library the CLI uses, so the bytes are the CLI's.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(grainshape_python PRIVATE nlohmann_json::nlohmann_json)

set(_grainshape_python_files __init__.py _analysis.py dask_cli.py distributed.py interop.py yade.py)
foreach(f IN LISTS _grainshape_python_files)
  configure_file(grainshape/${f} ${GRAINSHAPE_PYTHON_DIR}/${f} COPYONLY)
  list(APPEND _grainshape_python_installed grainshape/${f})
endforeach()

install(TARGETS grainshape_python LIBRARY DESTINATION ${GRAINSHAPE_PYTHON_INSTALL_DIR}/grainshape)
install(FILES ${_grainshape_python_installed} DESTINATION ${GRAINSHAPE_PYTHON_INSTALL_DIR}/grainshape)

# grainshape-dask (docs/distributed.md): a script in build/bin that imports the package from build/python,
# and one for the install tree that imports it from the installed package folder.
file(RELATIVE_PATH GRAINSHAPE_DASK_PACKAGE_DIR ${PROJECT_BINARY_DIR}/bin ${PROJECT_BINARY_DIR}/python)
configure_file(grainshape-dask.in ${PROJECT_BINARY_DIR}/bin/grainshape-dask @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
file(RELATIVE_PATH GRAINSHAPE_DASK_PACKAGE_DIR ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
  ${CMAKE_INSTALL_PREFIX}/${GRAINSHAPE_PYTHON_INSTALL_DIR})
configure_file(grainshape-dask.in ${CMAKE_CURRENT_BINARY_DIR}/grainshape-dask.install @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/grainshape-dask.install DESTINATION ${CMAKE_INSTALL_BINDIR}
  RENAME grainshape-dask)
