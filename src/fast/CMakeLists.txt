# The fast engine: float32 SIMD kernels (Google Highway, one binary for every
# x86-64 through runtime dispatch), a persistent thread pool, lattice and
# general paths.
find_package(hwy REQUIRED)
target_sources(rheo PRIVATE fast_engine.cpp engine_base.cpp lattice_engine.cpp general_engine.cpp options.cpp
                            kernels.cpp layout.cpp error_bound.cpp)
target_link_libraries(rheo PRIVATE hwy::hwy)
# GCC notes the vector ABI of the per-target wide type on every instantiation.
set_source_files_properties(kernels.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
