# Runs cmake/CheckParts.cmake on the tree `forbidden` (a core file that
# includes the fixed part) and passes only when the check fails naming it.
#   cmake -DCHECK=<CheckParts.cmake> -DTREE=<forbidden> -P ExpectForbidden.cmake
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${TREE} -P ${CHECK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(expected "src/model/uses_fixed.cpp:4: part 'core' includes \"rheo/fixed/engine.hpp\" of part 'fixed'")
string(FIND "${out}${err}" "${expected}" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "the check did not reject the forbidden include (exit ${rc}):\n${out}${err}")
endif()
message(STATUS "rejected as expected: ${expected}")
