target_sources(rheo PRIVATE runner.cpp)
