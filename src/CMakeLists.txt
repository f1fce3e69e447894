# The rheo library: one target; each subsystem directory adds its sources.
add_library(rheo STATIC)
add_library(rheo::rheo ALIAS rheo)
target_include_directories(rheo
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rheo
  PUBLIC Threads::Threads
  PRIVATE rheo_options tomlplusplus::tomlplusplus fmt::fmt)

add_subdirectory(realtime)  # own target rheo_realtime: pacer, latency statistics
add_subdirectory(model)
add_subdirectory(engines)
add_subdirectory(tools)
add_subdirectory(io)
add_subdirectory(partition)
add_subdirectory(hw)
add_subdirectory(run)
add_subdirectory(fixed)
add_subdirectory(plot)
add_subdirectory(fast)
add_subdirectory(haptic)  # own target rheo_haptic: the haptic loop and device emulator
include(${PROJECT_SOURCE_DIR}/cmake/Rtl.cmake)
if(RHEO_RTL)
  add_subdirectory(rtl_engine)  # engine "rtl": the Verilated circuit
endif()

# The live view's server: its own library, so that only `rheo serve` links Boost.Beast.
add_subdirectory(serve)
