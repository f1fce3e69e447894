add_executable(rheo_hw_tests model_test.cpp device_test.cpp search_test.cpp)
target_link_libraries(rheo_hw_tests PRIVATE rheo rheo_options GTest::gtest_main)
target_compile_definitions(rheo_hw_tests PRIVATE RHEO_TEST_DATA_DIR="${RHEO_TEST_DATA_DIR}")
gtest_discover_tests(rheo_hw_tests DISCOVERY_TIMEOUT 60)

if(TARGET rheo_cli)
  add_test(NAME hw.cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hw_cli_checks.sh $<TARGET_FILE:rheo_cli>
                               ${RHEO_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/hw_cli_work)
endif()
