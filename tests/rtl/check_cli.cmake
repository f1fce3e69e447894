# Runs `rheo run --engine rtl` (RHEO = the executable) on SCENARIO for STEPS
# steps and checks the exit status and that the measured clocks per step are
# printed and equal to the planner's, which the CLI prints beside them
# (apps/rheo/rtl_compare.cpp, computed with include/rheo/hw/): eq. (14)-(16)
# for one module; with MODULES, `--set rtl.modules=MODULES --set rtl.axis="z"`
# and the planner's slowest module for the same z-slab partition. Used by the
# CTest rtl_cli.*.
set(args run ${SCENARIO} --engine rtl --steps ${STEPS} --no-output)
if(DEFINED MODULES)
  list(APPEND args --set rtl.modules=${MODULES} --set "rtl.axis=\"z\"")
  set(measured "with ${MODULES} Main modules, partition slab z[^\n]*measured ${CLOCKS} clocks per step")
  set(planner "planner, slowest module: ${CLOCKS} clocks per step \\(measured - planner = 0\\)")
else()
  set(measured "measured ${CLOCKS} clocks per step")
  set(planner "planner eq\\. \\(14\\)-\\(16\\)[^\n]*: ${CLOCKS} clocks per step \\(measured - planner = 0\\)")
endif()
execute_process(COMMAND ${RHEO} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rheo run --engine rtl exited with ${rc}")
endif()
if(NOT out MATCHES "${measured}")
  message(FATAL_ERROR "no '${measured}' in the output")
endif()
if(NOT out MATCHES "${planner}")
  message(FATAL_ERROR "the planner's figure is not printed or differs from the measured clocks")
endif()
