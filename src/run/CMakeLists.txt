# The step loop of a scenario (core).
target_sources(rheo_core PRIVATE runner.cpp guards.cpp divergence.cpp recorder.cpp checkpoint.cpp)
