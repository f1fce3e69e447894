# rheo fit (src/fit): only where Ceres Solver was found.
if(TARGET rheo_fit)
  add_executable(rheo_fit_tests fit_test.cpp)
  target_link_libraries(rheo_fit_tests PRIVATE rheo_fit rheo_options GTest::gtest_main)
  gtest_discover_tests(rheo_fit_tests DISCOVERY_TIMEOUT 60)
  if(TARGET rheo_cli)  # the command line: JSON keys, exit 2 on bad data
    set(rheo_bin $<TARGET_FILE:rheo_cli>)
    set(dir ${CMAKE_CURRENT_BINARY_DIR})
    add_test(NAME fit.cli.json_keys
             COMMAND sh -c "${rheo_bin} synth-test ${dir}/ramp.csv --test ramp --speed 0.01 --params k1=250,c1=20,c2=100 \
               --duration 2 --noise 0.01 && ${rheo_bin} fit ${dir}/ramp.csv --test ramp --speed 0.01 --json --out ${dir}/plot \
               && test -s ${dir}/plot/fit.png")
    set_tests_properties(fit.cli.json_keys PROPERTIES PASS_REGULAR_EXPRESSION
                         "\"converged\": true,\n  \"model\": \"three-element\",\n  \"params\": {\n    \"c1\": [^\n]*\n    \"c2\": [^\n]*\n    \"k1\": [^\n]*\n  },\n  \"r2\": 0[.]99[^\n]*\n  \"rms\": ")
    add_test(NAME fit.cli.bad_data_exits_2
             COMMAND sh -c "printf 't,force\\n0,1\\n0.2,1\\n0.1,2\\n' > ${dir}/bad.csv; ${rheo_bin} fit ${dir}/bad.csv --test ramp --speed 1; test $? -eq 2")
  endif()
endif()
