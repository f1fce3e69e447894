# The architecture (docs/architecture.md): every part includes only the parts
# it may include, the check rejects a forbidden include, and a program links
# rheo::core with one engine alone.
add_test(NAME architecture.includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckParts.cmake)
add_test(NAME architecture.rejects_forbidden_include
         COMMAND ${CMAKE_COMMAND} -DCHECK=${PROJECT_SOURCE_DIR}/cmake/CheckParts.cmake
                 -DTREE=${CMAKE_CURRENT_SOURCE_DIR}/forbidden -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectForbidden.cmake)

add_executable(rheo_embed_tests embed_test.cpp)
target_link_libraries(rheo_embed_tests PRIVATE rheo::core rheo::fast rheo_options GTest::gtest_main)
gtest_discover_tests(rheo_embed_tests DISCOVERY_TIMEOUT 60)
