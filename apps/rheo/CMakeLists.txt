find_package(CLI11 REQUIRED)
add_executable(rheo_cli main.cpp cli_common.cpp cmd_run.cpp cmd_mesh.cpp cmd_hw.cpp)
target_sources(rheo_cli PRIVATE cmd_bench.cpp cmd_live.cpp)  # rheo bench, rheo live
target_sources(rheo_cli PRIVATE cmd_fixed.cpp)  # rheo fixed explore, rheo paper fig8|fig9
target_sources(rheo_cli PRIVATE cmd_serve.cpp)  # rheo serve (the live view)
target_sources(rheo_cli PRIVATE cmd_haptic.cpp)  # rheo haptic, rheo haptic-sim
set_target_properties(rheo_cli PROPERTIES OUTPUT_NAME rheo)
target_link_libraries(rheo_cli PRIVATE rheo rheo_realtime rheo_serve rheo_haptic rheo_options CLI11::CLI11
                      nlohmann_json::nlohmann_json)
