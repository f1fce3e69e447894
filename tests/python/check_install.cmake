# cmake --install of the python component into PREFIX, then the installed
# module imports (and is the one imported) with PYTHONPATH=PREFIX/DIR.
# Usage: cmake -DBUILD=... -DPREFIX=... -DDIR=... -DPYTHON=... -P check_install.cmake
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} --component python
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${DIR} ${PYTHON} -c
          "import rheo, sys; assert rheo.__file__.startswith(sys.argv[1]), rheo.__file__; s = rheo.Simulation(rheo.lattice((3, 3, 3))); s.advance(2); print('installed', rheo.__file__)"
          ${PREFIX}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed module does not import")
endif()
