#include "studies/pipeline/compartment_step_law.hpp"

namespace ergopop::studies {

namespace {

// The largest R_eff·Δt of one step's map: exp(−700) ≈ 1e-304 is already nothing beside any capacity, and
// exp(700) stays finite (a hold of more than ~5 days at the shoulder's R would otherwise overflow).
constexpr double kLargestStepExponent = 700.0;

}  // namespace

CompartmentStepLaw::CompartmentStepLaw(double fatigue_per_s, double work_recovery_per_s,
                                       double rest_recovery_per_s, const std::vector<CycleSegment>& segments,
                                       const std::vector<double>& dt_s)
    : work_recovery_per_s_(work_recovery_per_s),
      rest_recovery_per_s_(rest_recovery_per_s),
      fatigue_per_recovery_(fatigue_per_s / work_recovery_per_s),
      steps_(dt_s.size()) {
  for (const CycleSegment& segment : segments) {
    const double rate = segment.rest ? rest_recovery_per_s_ : work_recovery_per_s_;
    for (std::size_t s = segment.first_step; s < segment.end_step; ++s) {
      const double x = std::min(rate * dt_s[s], kLargestStepExponent);
      Step& step = steps_[s];
      step.keep = std::exp(-x);
      step.growth = std::exp(x);
      step.lift = std::expm1(x);
      step.load_lift = step.lift * fatigue_per_recovery_;
    }
  }
}

}  // namespace ergopop::studies
