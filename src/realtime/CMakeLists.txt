# The shared real-time runner (docs/realtime.md): pacer with an adaptive spin
# margin and bounded latency statistics. Its own target: it needs nothing of
# the simulation, only the clock.
add_library(rheo_realtime STATIC pacer.cpp histogram.cpp)
add_library(rheo::realtime ALIAS rheo_realtime)
target_include_directories(rheo_realtime PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(rheo_realtime PUBLIC Threads::Threads PRIVATE rheo_options)
