#pragma once
/// \file
/// The reference engine: double precision, plain loops, one edge pass and one
/// vertex pass per step exactly as SPEC section 8 defines it.

#include <memory>
#include <optional>
#include <span>

#include "rheo/engine.hpp"

namespace rheo {

/// Creates the reference engine for a model (registered as "reference").
std::unique_ptr<Engine> makeReferenceEngine(const Model& model);

/// Registers "reference" (the registry does it itself on first use).
void registerReferenceEngine();

/// Edge forces of the reference engine at one state: `force` ([n_m], N)
/// receives the sum of edge forces (no loads), `dlv` ([n_e], m/s) the Voigt
/// rates. Returns the first edge whose length is zero or not finite (the
/// state has blown up), if any. Exposed for tests and for engines that mix
/// float and fixed stages.
std::optional<std::size_t> referenceEdgePass(const Model& model, const State& state, std::span<Vec3> force,
                                             std::span<double> dlv);
/// The same with the edge law's coefficients given per edge ([n_e]) instead
/// of derived from `model.material` (an engine whose material was changed).
std::optional<std::size_t> referenceEdgePass(const Model& model, std::span<const EdgeCoefficients<double>> coefficients,
                                             const State& state, std::span<Vec3> force, std::span<double> dlv);

/// The edge pass of a model whose family is not ThreeElement: `force` ([n_m], N)
/// receives the edge forces, `qNext` ([n_e][nq]) the internal variables of step
/// n+1 (rheo/element_law.hpp). Returns the first collapsed edge, if any.
std::optional<std::size_t> referenceFamilyEdgePass(const Model& model, const State& state, std::span<Vec3> force,
                                                   std::span<double> qNext);

}  // namespace rheo
