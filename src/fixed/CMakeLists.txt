# Bit-accurate fixed-point model of the paper's circuit (docs/fixed-point.md).
target_sources(rheo PRIVATE
  format.cpp
  operators.cpp
  datapath.cpp
  trace.cpp
  state_words.cpp
  fixed_engine.cpp
  engine_step.cpp
  engine_trace.cpp
  engine_hybrid.cpp
  experiments.cpp
  explorer.cpp)
