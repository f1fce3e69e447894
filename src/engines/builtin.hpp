#pragma once
// Registration functions of the engines built into the library; each engine's
// source file defines its own, and registerBuiltinEngines() calls them all.

namespace rheo {

void registerReferenceEngine();

}  // namespace rheo
