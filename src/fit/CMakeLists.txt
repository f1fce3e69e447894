# `rheo fit` (rheo_fit): element parameters from laboratory curves, and a
# scenario's material parameters from a curve it reproduces, by least squares
# with Ceres Solver (Debian libceres-dev), on the element laws and the engines
# of core. The scenario's TOML is rewritten per trial with toml++.
rheo_part(rheo_fit fit)
target_sources(rheo_fit PRIVATE data.cpp start.cpp solve.cpp least_squares.cpp)
target_sources(rheo_fit PRIVATE observe.cpp scenario_params.cpp scenario_run.cpp scenario_fit.cpp)
target_link_libraries(rheo_fit PUBLIC rheo_core PRIVATE Ceres::ceres tomlplusplus::tomlplusplus)
