#pragma once
// The one interface every fatigue model sits behind, so that a study picks its model by name.
// A model instance describes one muscle group of one worker (its parameters already chosen);
// it answers, for a load history on that joint, the capacity over time and the endurance.
#include <limits>
#include <span>
#include <string_view>

namespace ergopop::models {

// A stretch of constant relative load f = F_load / MVC (dimensionless, ≥ 0); f = 0 is rest.
struct LoadSegment {
  double duration_s = 0.0;
  double relative_load = 0.0;
};

using LoadHistory = std::span<const LoadSegment>;

inline constexpr double kNeverExhausted = std::numeric_limits<double>::infinity();

class FatigueModel {
 public:
  virtual ~FatigueModel() = default;

  // Name a study uses to select the model (e.g. "ma", "ma_recovery", "three_compartment").
  [[nodiscard]] virtual std::string_view name() const = 0;

  // Remaining capacity F_cem(t)/MVC (1 = fresh) at each time of `times_s` (seconds from the
  // start of the history, ascending); times past the history's end continue its last segment.
  virtual void capacity(LoadHistory history, std::span<const double> times_s,
                        std::span<double> out) const = 0;

  // First time (s) at which the capacity falls to the load being held, i.e. the worker can no
  // longer sustain it; kNeverExhausted if that does not happen within the history.
  [[nodiscard]] virtual double endurance_s(LoadHistory history) const = 0;
};

}  // namespace ergopop::models
