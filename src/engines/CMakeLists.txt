target_sources(rheo PRIVATE registry.cpp reference_engine.cpp thread_pool.cpp)
