#pragma once
// The phase-wise decomposition of pair surface-tension coefficients (Hu & Adams 2006, J. Comput.
// Phys. 213:844): per-phase sigma_k with sigma_k + sigma_l = sigma_kl for every pair,
// so that the capillary force of N phases is the sum over k of a two-phase model applied to the
// colour C_k of phase k with coefficient sigma_k.
#include <span>
#include <vector>

#include "core/types.hpp"
#include "scene/physics_config.hpp"

namespace sphst {

// sigma_k for `phases` (>= 3) phases from exactly one pair per pair of phases (i != j, both in
// range, sigma_kl >= 0; checked here too): for three phases the unique solution
// sigma_0 = (s01 + s02 - s12)/2 etc., for more the least-squares solution, refused unless every
// pair is reproduced to round-off (the message names the worst pair). A negative sigma_k is
// refused: the triangle inequality of the pair coefficients fails, and no Neumann triangle exists.
// Throws std::invalid_argument with the reason.
std::vector<Real> phase_wise_sigma(int phases, std::span<const SurfaceTensionPair> pairs);

}  // namespace sphst
