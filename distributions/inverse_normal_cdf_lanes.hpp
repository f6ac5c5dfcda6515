#pragma once
// Φ⁻¹ of eight probabilities in one call, bit for bit inverse_normal_cdf (AS 241,
// distributions/inverse_normal_cdf.hpp) of each: the population engine's eight-worker batches
// (studies/worker_sampler.hpp) turn four to eight uniforms per worker into normal deviates, and the
// scalar transform was a third of the per-worker time.
//
// On x86-64 CPUs with AVX2 the central branch (|p − 1/2| ≤ 0.425, 85 % of draws) and the
// intermediate tail (r = √(−ln min(p, 1 − p)) ≤ 5, every other uniform WorkerStream can produce) run
// for all eight lanes in vector registers and are blended, without branches, with the same
// multiplications, additions, divisions, square roots and logarithm (distributions/natural_log.hpp)
// in the same order as the scalar evaluation (no fused multiply-add: its single rounding would
// change the last bit), so every lane's result is the scalar one exactly. The rare remaining lanes
// (far tail, p outside (0, 1), NaN) are redone by the scalar function. Elsewhere a portable loop
// calls the scalar function.
#include <array>
#include <cstddef>

#include "distributions/philox_lanes.hpp"

namespace ergopop::distributions {

// z[l] = inverse_normal_cdf(p[l]) for every lane, exactly. Allocation-free.
void inverse_normal_cdf_lanes(const DoubleLanes& p, DoubleLanes& z) noexcept;

// The portable loop inverse_normal_cdf_lanes falls back to without AVX2 (exposed so tests check it).
void inverse_normal_cdf_lanes_portable(const DoubleLanes& p, DoubleLanes& z) noexcept;

}  // namespace ergopop::distributions
