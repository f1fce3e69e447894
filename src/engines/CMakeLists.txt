# The engine registry, the reference engine and the thread pool of the engines (core).
target_sources(rheo_core PRIVATE registry.cpp native_state.cpp reference_engine.cpp thread_pool.cpp)
