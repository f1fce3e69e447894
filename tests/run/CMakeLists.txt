# Checkpoints and resumed runs (src/run), and the kill -9 check of `rheo run`.
add_executable(rheo_run_tests checkpoint_test.cpp divergence_test.cpp)
target_link_libraries(rheo_run_tests PRIVATE rheo rheo_options GTest::gtest_main)
target_compile_definitions(rheo_run_tests PRIVATE RHEO_TEST_DATA_DIR="${RHEO_TEST_DATA_DIR}")
gtest_discover_tests(rheo_run_tests DISCOVERY_TIMEOUT 60)
add_test(NAME run.checkpoint.kill
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_checks.sh $<TARGET_FILE:rheo_cli> ${CMAKE_CURRENT_BINARY_DIR}/kill_work
                 ${RHEO_TEST_DATA_DIR}/block.toml.in)
set_tests_properties(run.checkpoint.kill PROPERTIES TIMEOUT 300)
