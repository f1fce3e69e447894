# Runs `rheo run --engine rtl` (CLI, OUT = the executable) on SCENARIO for
# STEPS steps and checks the exit status and that the measured clocks per
# step are printed and equal to the planner's (the engine computes it with
# include/rheo/hw/). Used by the CTest rtl_cli.*.
execute_process(COMMAND ${RHEO} run ${SCENARIO} --engine rtl --steps ${STEPS} --no-output
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rheo run --engine rtl exited with ${rc}")
endif()
if(NOT out MATCHES "measured ${CLOCKS} clocks per step")
  message(FATAL_ERROR "no 'measured ${CLOCKS} clocks per step' in the output")
endif()
if(NOT out MATCHES "planner eq\\. \\(14\\)-\\(16\\)[^\n]*: ${CLOCKS} clocks per step \\(measured - planner = 0\\)")
  message(FATAL_ERROR "the planner's figure is not printed or differs from the measured clocks")
endif()
