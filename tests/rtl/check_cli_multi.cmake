# Runs `rheo run --engine rtl --set rtl.modules=MODULES --set rtl.axis=\"z\"`
# on SCENARIO for STEPS steps and checks that the measured clocks per step
# are printed and equal to the planner's slowest module for the same z-slab
# partition (computed by the engine with include/rheo/hw/). CTest rtl_cli.*_p*.
execute_process(COMMAND ${RHEO} run ${SCENARIO} --engine rtl --steps ${STEPS} --no-output
                        --set rtl.modules=${MODULES} "--set" "rtl.axis=\"z\""
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rheo run --engine rtl exited with ${rc}")
endif()
if(NOT out MATCHES "with ${MODULES} Main modules, partition slab z[^\n]*measured ${CLOCKS} clocks per step")
  message(FATAL_ERROR "no '${MODULES} Main modules, partition slab z ... measured ${CLOCKS} clocks per step' in the output")
endif()
if(NOT out MATCHES "planner, slowest module: ${CLOCKS} clocks per step \\(measured - planner = 0\\)")
  message(FATAL_ERROR "the planner's figure is not printed or differs from the measured clocks")
endif()
