# `rheo fit` (rheo_fit): element parameters from laboratory curves by least
# squares with Ceres Solver (Debian libceres-dev), on the element laws of core.
rheo_part(rheo_fit fit)
target_sources(rheo_fit PRIVATE data.cpp start.cpp solve.cpp)
target_link_libraries(rheo_fit PUBLIC rheo_core PRIVATE Ceres::ceres)
