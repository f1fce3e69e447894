# Bit-accurate fixed-point model of the paper's circuit (docs/fixed-point.md).
target_sources(rheo PRIVATE
  format.cpp
  operators.cpp)
