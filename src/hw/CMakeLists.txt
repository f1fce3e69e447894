# Hardware planner: device/circuit descriptions, the paper's timing and
# memory model, searches over lattice sizes and chip counts, reports.
target_sources(rheo PRIVATE device.cpp model.cpp search.cpp report.cpp paper.cpp options.cpp)
target_link_libraries(rheo PRIVATE nlohmann_json::nlohmann_json)
