# The haptic loop: wire format, watchdog, passivity (unit tests), and the
# end-to-end checks of `rheo haptic` against its emulator (loopback, bounded).
add_executable(rheo_haptic_tests protocol_test.cpp passivity_test.cpp)
target_link_libraries(rheo_haptic_tests PRIVATE rheo_haptic rheo_options GTest::gtest_main)
target_include_directories(rheo_haptic_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/haptic)
gtest_discover_tests(rheo_haptic_tests DISCOVERY_TIMEOUT 60)
