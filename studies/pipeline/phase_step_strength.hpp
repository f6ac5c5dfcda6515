#pragma once
// anderson_2007 (models/anderson_2007_strength.hpp) in a task of phases: the strength follows each step's
// joint angle θₖ and angular velocity ωₖ (a hold: its posture's angle, ω = 0; a motion frame: the frame's
// angle and Savitzky–Golay rate, the same frame whose torques act over the step). A worker's strength at
// step k is the held posture's rule (models::PublishedStrengthLaw::parts, then
// models::strength_at_percentile) evaluated at that step:
//   Sₖ = min(cap, Σ_g w_g·[(c1_g + z·SD(c1_g))·H·M · g·cos-factor_g(θₖ)·v_g(ωₖ) + passive_g(θₖ)])
// over the two age groups g around the worker's age with weights w_g linear in age
// (models::anderson_2007_age_blend), the worker's sex, ω turned into the action's shortening speed as for the
// held posture (models::anderson_2007_law), and cap the worker's measured-maximum bound
// (models::PublishedStrengthLaw::cap_at). Only the two levels w_g·(c1_g + z·SD(c1_g))·H·M, the weights and
// the cap depend on the worker: the factors are computed once per study, per step and per (sex, age group)
// (StepStrengthTable), so the per-worker kernel costs two multiply-adds for each group, a min and one
// division per step (studies/pipeline/phase_fatigue.hpp).
//
// Sₖ ≤ 0 (the normal law's far lower tail, or a passive torque that resists more than the muscles give):
// the step cannot be held, f = ∞ and the worker is exhausted at that step, as the held posture treats a
// non-positive strength (studies/pipeline/worker_outcome.hpp).
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "models/anderson_2007_strength.hpp"
#include "models/joint_strength.hpp"
#include "models/published_strength_law.hpp"
#include "models/sex.hpp"

namespace ergopop::studies {

// What a step's strength is for every worker of one sex and age group: g·angle factor·velocity factor (m/s²;
// times c1·H·M gives N·m) and the passive torque (N·m, positive when it assists the action).
struct StepStrengthFactors {
  double factor_m_s2 = 0.0;
  double passive_nm = 0.0;
};

// One worker's strength at every step of the cycle.
struct WorkerStepStrength {
  const StepStrengthFactors* lower = nullptr;  // the rows of the worker's sex and two age groups
  const StepStrengthFactors* upper = nullptr;
  double lower_level_kg_m = 0.0;  // w_g·(c1_g + z·SD(c1_g))·H·M
  double upper_level_kg_m = 0.0;
  double lower_weight = 0.0;  // w_g, for the passive torque
  double upper_weight = 0.0;
  double cap_nm = std::numeric_limits<double>::infinity();

  [[nodiscard]] double strength_nm(std::size_t step) const noexcept {
    const double strength =
        lower_level_kg_m * lower[step].factor_m_s2 + lower_weight * lower[step].passive_nm +
        upper_level_kg_m * upper[step].factor_m_s2 + upper_weight * upper[step].passive_nm;
    return strength > cap_nm ? cap_nm : strength;
  }
  // f = |τ|/Sₖ, ∞ when Sₖ ≤ 0.
  [[nodiscard]] double relative_load(double torque_abs_nm, std::size_t step) const noexcept {
    const double strength = strength_nm(step);
    return strength > 0.0 ? torque_abs_nm / strength : std::numeric_limits<double>::infinity();
  }
};

// anderson_2007 strength factors of one joint action at every step of a cycle, per sex and age group.
class StepStrengthTable {
 public:
  explicit StepStrengthTable(models::JointAction action) : action_(action) {}

  // Appends a loaded step at the anatomical angle (rad) and rate (rad/s) of the joint the action moves.
  void add_step(double angle_rad, double rate_rad_s) {
    for (models::Sex sex : {models::Sex::male, models::Sex::female}) {
      const models::PublishedStrengthLaw law = models::anderson_2007_law(action_, sex, angle_rad, rate_rad_s);
      for (std::size_t g = 0; g < models::kAnderson2007AgeGroups; ++g)
        rows_[row_of(sex, g)].push_back({law.factor_m_s2[g], law.passive_nm[g]});
    }
  }
  // Appends a rest step: no load, so no strength is read there (zeros keep the steps aligned).
  void add_rest() {
    for (std::vector<StepStrengthFactors>& row : rows_) row.push_back({});
  }

  // The strength at every step of a worker of `sex` and `age_years`, stature and mass, at the z-score
  // `strength_z` of the action; `law` is the action's law of that sex (ReportedJoint::published_law).
  [[nodiscard]] WorkerStepStrength worker(const models::PublishedStrengthLaw& law, models::Sex sex,
                                          double age_years, double stature_m, double mass_kg,
                                          double strength_z) const noexcept {
    const models::Anderson2007AgeBlend blend = models::anderson_2007_age_blend(age_years);
    const double lower_weight = 1.0 - blend.upper_weight;
    const double body_kg_m = stature_m * mass_kg;
    return {rows_[row_of(sex, blend.lower)].data(),
            rows_[row_of(sex, blend.upper)].data(),
            lower_weight * (law.level_mean[blend.lower] + strength_z * law.level_sd[blend.lower]) * body_kg_m,
            blend.upper_weight * (law.level_mean[blend.upper] + strength_z * law.level_sd[blend.upper]) *
                body_kg_m,
            lower_weight,
            blend.upper_weight,
            law.cap_at(age_years, stature_m, mass_kg)};
  }

 private:
  static std::size_t row_of(models::Sex sex, std::size_t group) noexcept {
    return static_cast<std::size_t>(models::sex_index(sex)) * models::kAnderson2007AgeGroups + group;
  }

  models::JointAction action_;
  std::array<std::vector<StepStrengthFactors>,
             static_cast<std::size_t>(models::kSexCount) * models::kAnderson2007AgeGroups>
      rows_;
};

}  // namespace ergopop::studies
