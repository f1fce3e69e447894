# The page of `rheo serve` (web/): unit tests of its protocol and field code under
# node's test runner, and the end-to-end test in headless Chromium against the real
# server. The browser test skips (exit 77) only when Chromium, chromedriver or
# selenium is missing; RHEO_UPDATE_SCREENSHOTS=1 makes it rewrite docs/images/live-*.png.
find_program(RHEO_NODE NAMES node nodejs)
if(RHEO_NODE)
  add_test(NAME web.unit COMMAND ${RHEO_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  set_tests_properties(web.unit PROPERTIES TIMEOUT 60)
endif()

find_program(RHEO_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TARGET rheo_cli)
  add_test(NAME web.live_page
           COMMAND ${RHEO_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_live_page.py
                   $<TARGET_FILE:rheo_cli> ${RHEO_SCENARIO_DIR}/poke.toml ${CMAKE_CURRENT_BINARY_DIR}/live_page
                   --screenshots ${PROJECT_SOURCE_DIR}/docs/images)
  # RUN_SERIAL: a browser and a paced simulation on 2 cores; timings must not compete with other tests.
  set_tests_properties(web.live_page PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL ON)
endif()
