# The Python module under Debian's interpreter (RHEO_PYTHON_EXECUTABLE, found
# in cmake/Python.cmake): pytest files, the examples run headless, and the
# module installed by `cmake --install`.
execute_process(COMMAND ${RHEO_PYTHON_EXECUTABLE} -c "import numpy, pytest" RESULT_VARIABLE RHEO_PYTEST_MISSING
                OUTPUT_QUIET ERROR_QUIET)
if(RHEO_PYTEST_MISSING)
  message(STATUS "rheo: Python tests not added (${RHEO_PYTHON_EXECUTABLE} lacks numpy or pytest: scripts/install-deps.sh)")
  return()
endif()

set(RHEO_PYTHON_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "RHEO_SCENARIOS=${RHEO_SCENARIO_DIR}"
                    "RHEO_TEST_DATA=${RHEO_TEST_DATA_DIR}" "RHEO_CLI=$<TARGET_FILE:rheo_cli>")
foreach(part scenario simulation tools planner cli_equal)
  add_test(NAME python.${part}
           COMMAND ${RHEO_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${part}.py)
  set_tests_properties(python.${part} PROPERTIES ENVIRONMENT "${RHEO_PYTHON_ENV}"
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} TIMEOUT 600)
endforeach()

# Every example runs headless as a test (its own checks, its plot when gnuplot is there).
add_test(NAME python.example.sweep_c2
         COMMAND ${RHEO_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/sweep_c2.py
                 --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_c2)
set_tests_properties(python.example.sweep_c2 PROPERTIES ENVIRONMENT "${RHEO_PYTHON_ENV}" TIMEOUT 600)

add_test(NAME python.install
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install
                 -DDIR=${RHEO_PYTHON_INSTALL_DIR} -DPYTHON=${RHEO_PYTHON_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
