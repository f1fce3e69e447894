# Tools that touch the object between steps (core): pull, press, paths.
target_sources(rheo_core PRIVATE tool_path.cpp tool_set.cpp)
