# The bit-accurate fixed-point model of the paper's circuit (rheo_fixed,
# docs/fixed-point.md): formats, operators, the datapath, state words, the
# engines "fixed" and "hybrid", traces.
rheo_part(rheo_fixed fixed)
target_sources(rheo_fixed PRIVATE
  format.cpp
  operators.cpp
  datapath.cpp
  trace.cpp
  state_words.cpp
  fixed_engine.cpp
  engine_step.cpp
  engine_trace.cpp
  engine_hybrid.cpp
  engine_checkpoint.cpp
  overflow_verdict.cpp)
target_link_libraries(rheo_fixed PUBLIC rheo_core PRIVATE fmt::fmt)
