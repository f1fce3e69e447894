target_sources(rheo PRIVATE tool_path.cpp tool_set.cpp)
