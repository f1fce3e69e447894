# Bit-accurate fixed-point model of the paper's circuit (docs/fixed-point.md).
target_sources(rheo PRIVATE
  format.cpp
  operators.cpp
  datapath.cpp
  trace.cpp
  state_words.cpp
  fixed_engine.cpp
  experiments.cpp
  explorer.cpp)
