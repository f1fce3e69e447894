#pragma once
// Registration functions of the engines built into the library; each engine's
// source file defines its own, and registerBuiltinEngines() calls them all.

namespace rheo {

void registerReferenceEngine();
void registerFixedEngines();  // src/fixed/fixed_engine.cpp: "fixed", "hybrid"
void registerFastEngine();  // src/fast/fast_engine.cpp
void registerRtlEngine();  // src/rtl_engine/rtl_engine.cpp (only with RHEO_RTL: RHEO_HAVE_RTL)

}  // namespace rheo
