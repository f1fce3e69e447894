# The Python module `rheo` (docs/python.md): pybind11 over the public C++ API,
# built when cmake/Python.cmake finds pybind11 and Python 3 (with its headers);
# the part libraries it links are then position-independent. It lands in
# ${build}/python, so that PYTHONPATH=build/release/python imports it, and
# `cmake --install` copies it into RHEO_PYTHON_INSTALL_DIR (under the prefix).

# NO_EXTRAS: no link-time optimisation (GCC 12 then reports false
# -Wstringop-overflow in std::string, and the hot loops are in the library).
pybind11_add_module(rheo_python MODULE NO_EXTRAS
  module.cpp errors.cpp arrays.cpp scenario_bind.cpp simulation.cpp simulation_bind.cpp planner_bind.cpp)
set_target_properties(rheo_python PROPERTIES OUTPUT_NAME rheo LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(rheo_python PRIVATE rheo rheo_options)
target_compile_definitions(rheo_python PRIVATE RHEO_VERSION="${PROJECT_VERSION}")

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
