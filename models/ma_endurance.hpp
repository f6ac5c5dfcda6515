#pragma once
// Endurance under a piecewise-constant load history for the Ma family of models: within a loaded
// segment the capacity decays as c·exp(−f·τ/(60 m)) (Ma, Chablat, Bennis et al., eq. 2), so it meets
// the load f after τ = 60 m·ln(c/f)/f (eq. 3 from a start capacity c); between segments the
// capacity is carried by the model's own `evolve(c, f, duration_s)`, which is where the models
// differ (MaFatigueModel: no recovery; MaRecoveryModel: recovery at rest).
#include <cmath>

#include "models/fatigue_model.hpp"

namespace ergopop::models {

// The first time the capacity reaches the load of the segment being held (a segment with f ≥ the
// capacity at its start gives its start), or kNeverExhausted. `scale_s` is 60·m. The history is the
// caller's to validate.
template <class Evolve>
[[nodiscard]] double ma_endurance_s(LoadHistory history, double scale_s, Evolve evolve) {
  double start_s = 0.0;
  double capacity_at_start = 1.0;
  for (const LoadSegment& segment : history) {
    const double f = segment.relative_load;
    if (f > 0.0) {
      if (capacity_at_start <= f) return start_s;
      // Solve capacity_at_start · exp(−f τ / scale) = f for the time τ into this segment.
      const double tau_s = scale_s * std::log(capacity_at_start / f) / f;
      if (tau_s <= segment.duration_s) return start_s + tau_s;
    }
    capacity_at_start = evolve(capacity_at_start, f, segment.duration_s);
    start_s += segment.duration_s;
  }
  return kNeverExhausted;
}

}  // namespace ergopop::models
