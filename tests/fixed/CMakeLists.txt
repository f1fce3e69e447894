add_executable(rheo_fixed_tests
  operators_test.cpp
  engine_test.cpp
  experiments_test.cpp)
target_link_libraries(rheo_fixed_tests PRIVATE rheo rheo_options GTest::gtest_main)
target_compile_definitions(rheo_fixed_tests PRIVATE
  RHEO_SCENARIO_DIR="${RHEO_SCENARIO_DIR}")
gtest_discover_tests(rheo_fixed_tests DISCOVERY_TIMEOUT 60)
