# Plotting helper for the experiments: CSV + gnuplot (pngcairo) -> PNG.
target_sources(rheo PRIVATE plot.cpp)
