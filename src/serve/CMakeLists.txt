# rheo_serve: the live view's server (docs/live.md). The protocol, frames,
# HTTP rules and the stepping session are plain C++ (unit-tested without
# sockets); Boost.Beast is confined to server.cpp.
find_package(Boost 1.74 REQUIRED)
add_library(rheo_serve STATIC
  protocol.cpp messages.cpp frame.cpp http_rules.cpp window.cpp
  session.cpp session_commands.cpp
  server.cpp)
target_include_directories(rheo_serve PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rheo_serve
  PUBLIC rheo_core
  PRIVATE rheo_realtime rheo_options nlohmann_json::nlohmann_json Boost::headers)
