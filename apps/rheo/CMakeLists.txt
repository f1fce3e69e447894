find_package(CLI11 REQUIRED)
add_executable(rheo_cli main.cpp cli_common.cpp cmd_run.cpp cmd_mesh.cpp cmd_hw.cpp)
set_target_properties(rheo_cli PROPERTIES OUTPUT_NAME rheo)
target_link_libraries(rheo_cli PRIVATE rheo rheo_options CLI11::CLI11 nlohmann_json::nlohmann_json)
