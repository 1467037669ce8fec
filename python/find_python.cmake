# Whether the Python module can be built (docs/python.md, "Building"): Python 3 with its development
# files, pybind11, and every module (the bindings cover all of them). Included by the top-level
# CMakeLists.txt before its GRAINSHAPE_PYTHON option, whose default is GRAINSHAPE_PYTHON_AVAILABLE.
#
# Debian's /usr/bin/python3 has numpy; a python3 earlier on PATH (pyenv) may not (BUILD_NOTES.md), and
# the extension must be built for the interpreter that imports it. -DPython3_EXECUTABLE=... overrides.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the grainshape module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(_grainshape_python_missing_modules ${GRAINSHAPE_ALL_MODULES})
list(REMOVE_ITEM _grainshape_python_missing_modules ${GRAINSHAPE_MODULES})
if(Python3_FOUND AND pybind11_FOUND AND NOT _grainshape_python_missing_modules)
  set(GRAINSHAPE_PYTHON_AVAILABLE ON)
else()
  set(GRAINSHAPE_PYTHON_AVAILABLE OFF)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "grainshape: no Python module (needs python3-dev and pybind11-dev: apt-get install pybind11-dev python3-pybind11)")
  else()
    message(STATUS "grainshape: no Python module without ${_grainshape_python_missing_modules}")
  endif()
endif()
