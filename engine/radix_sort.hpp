#pragma once
// Ascending sort of doubles (numeric order, −0.0 before +0.0; NaN not allowed) by a least-significant-
// digit radix sort of their order keys (engine/order_key.hpp): 11 bits a pass, six passes for 64
// bits, and a pass skipped when every key has the same digit there (common in the exponent bits of
// values of one magnitude). The quantile sketch sorts its staging run of k = 8192 values this way at
// every compaction; std::sort took two thirds of the sketch mode's time there. Stable, linear in n.
#include <cstdint>
#include <span>
#include <vector>

namespace ergopop::engine {

// Sorts `values` in place; `scratch` is resized to 2·values.size() keys (keep it between calls to
// sort without allocating).
void radix_sort(std::span<double> values, std::vector<std::uint64_t>& scratch);

}  // namespace ergopop::engine
