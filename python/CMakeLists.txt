# The Python module `rheo` (docs/python.md): pybind11 over the public C++ API,
# built when pybind11 and Python 3 (with its headers) are found. It lands in
# ${build}/python, so that PYTHONPATH=build/release/python imports it, and
# `cmake --install` copies it into RHEO_PYTHON_INSTALL_DIR (under the prefix).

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
# For tests/python, outside this directory's scope.
set(RHEO_PYTHON_EXECUTABLE "${Python_EXECUTABLE}" CACHE INTERNAL "The interpreter the module is built for")

# NO_EXTRAS: no link-time optimisation (GCC 12 then reports false
# -Wstringop-overflow in std::string, and the hot loops are in the library).
pybind11_add_module(rheo_python MODULE NO_EXTRAS
  module.cpp errors.cpp arrays.cpp scenario_bind.cpp simulation.cpp simulation_bind.cpp planner_bind.cpp)
set_target_properties(rheo_python PROPERTIES OUTPUT_NAME rheo LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(rheo_python PRIVATE rheo rheo_options)
target_compile_definitions(rheo_python PRIVATE RHEO_VERSION="${PROJECT_VERSION}")
# The static library goes into a shared object.
set_target_properties(rheo PROPERTIES POSITION_INDEPENDENT_CODE ON)

# lib/python3.X/dist-packages on Debian (what /usr/local/lib/... needs to be on sys.path).
execute_process(
  COMMAND ${Python_EXECUTABLE} -c "import pathlib, sysconfig; print('/'.join(pathlib.Path(sysconfig.get_path('platlib')).parts[-2:]))"
  OUTPUT_VARIABLE RHEO_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE)
set(RHEO_PYTHON_INSTALL_DIR "lib/${RHEO_PYTHON_PLATLIB}" CACHE STRING "Where cmake --install puts the Python module (relative to the prefix)")
install(TARGETS rheo_python LIBRARY DESTINATION ${RHEO_PYTHON_INSTALL_DIR} COMPONENT python)

# python/bench/overhead.py compares sim.advance with the engine driven
# directly through this library, loaded with ctypes into the same process.
if(RHEO_BUILD_BENCH)
  add_library(rheo_bench_direct SHARED bench/direct.cpp)
  target_link_libraries(rheo_bench_direct PRIVATE rheo rheo_options)
  set_target_properties(rheo_bench_direct PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
                                                     CXX_VISIBILITY_PRESET hidden)
endif()
