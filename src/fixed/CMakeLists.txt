# Bit-accurate fixed-point model of the paper's circuit (docs/fixed-point.md).
target_sources(rheo PRIVATE
  format.cpp
  operators.cpp
  datapath.cpp
  parallel.cpp
  trace.cpp
  fixed_engine.cpp
  experiments.cpp
  explorer.cpp
  json_reports.cpp)
target_link_libraries(rheo PRIVATE nlohmann_json::nlohmann_json)
