# The haptic loop (docs/haptics.md): its own target on the core library.
# The wire format, watchdog and client live in the dependency-free header
# include/rheo/haptic_client.hpp, which rheo's side uses too.
add_library(rheo_haptic STATIC
  coupling.cpp passivity.cpp observer.cpp udp_server.cpp server.cpp server_log.cpp
  script.cpp device.cpp emulator.cpp replay.cpp)
add_library(rheo::haptic ALIAS rheo_haptic)
target_include_directories(rheo_haptic PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rheo_haptic PUBLIC rheo_core rheo_realtime PRIVATE rheo_options)
