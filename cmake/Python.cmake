# Whether the Python module `rheo` (python/, docs/python.md) is built: with
# RHEO_PYTHON, not in sanitizer builds (an instrumented module would need
# the sanitizer runtime preloaded into python), and when pybind11 and Python 3 with its
# headers are found. Sets RHEO_HAVE_PYTHON and, for tests/python,
# RHEO_PYTHON_EXECUTABLE. Included before src/: the module is a shared object
# that links the part libraries, so when it is built every target is compiled
# position-independent (CMAKE_POSITION_INDEPENDENT_CODE), the parts included.
set(RHEO_HAVE_PYTHON OFF)
if(NOT RHEO_PYTHON OR RHEO_SANITIZE OR RHEO_FUZZ OR RHEO_TSAN)
  return()
endif()
# Debian's interpreter, which python3-numpy and python3-pytest install into;
# the python3 first on PATH may be another one. -DPython_EXECUTABLE overrides.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "rheo: Python module not built (needs python3-dev and pybind11-dev)")
  return()
endif()
message(STATUS "rheo: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")
set(RHEO_HAVE_PYTHON ON)
set(RHEO_PYTHON_EXECUTABLE "${Python_EXECUTABLE}" CACHE INTERNAL "The interpreter the module is built for")
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
