#pragma once
// Φ⁻¹ of many probabilities in one call, bit for bit inverse_normal_cdf (AS 241,
// distributions/inverse_normal_cdf.hpp) of each: the population engine's eight-worker batches
// (studies/pipeline/worker_sampler.hpp) turn four to eight uniforms per worker into normal deviates, and the
// scalar transform was a third of the per-worker time.
//
// On x86-64 CPUs with AVX2 the central branch (|p − 1/2| ≤ 0.425, 85 % of draws) runs for every
// value four at a time in vector registers; the values in the tails are then gathered, four at a
// time, into their own registers for the intermediate tail (r = √(−ln min(p, 1 − p)) ≤ 5, every other
// uniform WorkerStream can produce), so that the long logarithm-and-square-root chain runs only
// for the 15 % that need it. Both use the same multiplications, additions, divisions, square roots
// and logarithm (distributions/natural_log.hpp) in the same order as the scalar evaluation (no fused
// multiply-add: its single rounding would change the last bit), so every result is the scalar one
// exactly. The rare rest (far tail, p outside (0, 1), NaN) is redone by the scalar function.
// Elsewhere a portable loop calls the scalar function.
#include <cstddef>
#include <span>

namespace ergopop::distributions {

// z[i] = inverse_normal_cdf(p[i]) for every i, exactly; z.size() must equal p.size(). Allocation-free.
void inverse_normal_cdf_lanes(std::span<const double> p, std::span<double> z) noexcept;

// The portable loop inverse_normal_cdf_lanes falls back to without AVX2 (exposed so tests check it).
void inverse_normal_cdf_lanes_portable(std::span<const double> p, std::span<double> z) noexcept;

}  // namespace ergopop::distributions
