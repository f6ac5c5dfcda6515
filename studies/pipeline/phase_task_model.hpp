#pragma once
// Everything about a task of phases (studies/input/study.hpp, TaskSpec::phases) that does not depend on the
// worker, computed once per study: the cycle cut into piecewise-constant steps (a held phase is one step, a
// motion one step per frame interval [tᵢ, tᵢ₊₁) under frame i's torques, a rest one step without load), and
// per reported joint and step the six coefficients of the dynamic torque basis
// (models/dynamic_torque_basis.hpp, anatomical sense): τ = H·M·k₀ + H·k₁ + k₂ + M·H²·k₃ + (M²/H)·k₄ +
// (M³/H⁴)·k₅. A worker's relative load in step s is then f = |τ_s(H, M)| / S with S the worker's strength
// (StaticTaskModel's laws: calibrated or posture-independent; harbo_2012_angle's shape at each step's angle
// is folded into that step's terms, phase_task_model.cpp), so the per-worker loop is a few multiply-adds per
// step and joint (studies/pipeline/phase_fatigue.hpp). anderson_2007 cannot be folded (its passive part, and
// a shape that depends on the worker's sex and age group): its strength Sₖ is evaluated at every step from a
// table of what does not depend on the worker (studies/pipeline/phase_step_strength.hpp).
//
// Calibrated strengths: the mean strength is such that the reference body's largest relative load over the
// cycle equals relative_load_at_mean [choice: the peak of the cycle stands for the paper's held posture; for
// a cycle of one hold phase it is the paper's calibration].
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "studies/input/study.hpp"
#include "studies/pipeline/phase_step_strength.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {

using TorqueCoefficients = std::array<double, 6>;

// The six per-worker factors the coefficients multiply: H·M, H, 1, M·H², M²/H, M³/H⁴.
[[nodiscard]] inline TorqueCoefficients body_factors(double stature_m, double mass_kg) noexcept {
  const double h2 = stature_m * stature_m;
  return {stature_m * mass_kg,
          stature_m,
          1.0,
          mass_kg * h2,
          mass_kg * mass_kg / stature_m,
          mass_kg * mass_kg * mass_kg / (h2 * h2)};
}

// Standing (models/ground_reaction.hpp): a step's H·F_Rz and H·F_z in the six factors; the right foot takes
// the share s = (right·factors) / (total·factors) of the ground's couples, and a joint's torque is
// τ₀ + s·Δτ (coefficients and shift_coefficients below).
struct CoupleShareTerms {
  TorqueCoefficients right{};
  TorqueCoefficients total{};
};

// A run of consecutive steps of one kind: a work segment (a hold, or a motion's frames) or one rest.
struct CycleSegment {
  bool rest = false;
  std::size_t first_step = 0;
  std::size_t end_step = 0;
};

class PhaseTaskModel {
 public:
  explicit PhaseTaskModel(const Study& study);
  // `prepared`'s cycle with a rest of rest_s > 0 appended: bitwise the model PhaseTaskModel(rested) builds,
  // where `rested` is the study of `prepared` with that rest appended to its phases
  // (studies/runs/work_rest_search.hpp, with_rest_per_cycle), without recomputing any step's torque basis.
  PhaseTaskModel(const PhaseTaskModel& prepared, const Study& rested, double rest_s);

  [[nodiscard]] const StaticTaskModel& strengths() const { return *strengths_; }
  [[nodiscard]] std::size_t joint_count() const { return coefficients_.size(); }
  [[nodiscard]] std::size_t step_count() const { return duration_s_.size(); }
  // The phases' segments (a motion or hold is one work segment, a rest one rest segment).
  [[nodiscard]] const std::vector<CycleSegment>& segments() const { return segments_; }
  // Joint j's segments: as segments(), with every step that loads nothing at joint j (all coefficients
  // zero) a rest segment of its own, so that a work step of joint j always has f > 0.
  [[nodiscard]] const std::vector<CycleSegment>& segments(std::size_t j) const { return joint_segments_[j]; }
  // Per step: its duration and start time within the cycle (s); start_s has step_count() + 1 entries.
  [[nodiscard]] const std::vector<double>& step_duration_s() const { return duration_s_; }
  [[nodiscard]] const std::vector<double>& step_start_s() const { return start_s_; }
  // Joint j's coefficients per step (zero in rest steps).
  [[nodiscard]] const std::vector<TorqueCoefficients>& coefficients(std::size_t j) const {
    return coefficients_[j];
  }
  // Standing: joint j's Δτ per step (zero in rest steps) and each step's share terms; empty otherwise.
  [[nodiscard]] bool shares_couples() const { return standing_; }
  [[nodiscard]] const std::vector<TorqueCoefficients>& shift_coefficients(std::size_t j) const {
    return shift_coefficients_[j];
  }
  [[nodiscard]] const std::vector<CoupleShareTerms>& couple_share() const { return couple_share_; }
  // Joint j's torque at step s for a worker of body factors `body` (N·m, anatomical sense).
  [[nodiscard]] double torque_nm(std::size_t j, std::size_t s, const TorqueCoefficients& body) const;
  // Joint j's anderson_2007 strength factors per step (phase_step_strength.hpp), or nullptr when joint j's
  // strength does not change with the step (calibrated, harbo_2012; harbo_2012_angle is folded into the
  // terms).
  [[nodiscard]] const StepStrengthTable* step_strength(std::size_t j) const {
    return step_strength_[j] ? &*step_strength_[j] : nullptr;
  }
  // Joint j's fatigue model has recovery in rest ("ma_recovery"); else "ma": rests keep the capacity (a
  // three-compartment joint is evaluated by studies/pipeline/phase_compartment_fatigue.hpp instead).
  [[nodiscard]] bool recovers(std::size_t j) const { return recovers_[j]; }
  // Joint j's recovery rate R in rest (min⁻¹): the study's recovery_rate_per_min, else Ma et al. 2010's
  // (models/ma_recovery_model.hpp); 0 under "ma".
  [[nodiscard]] double recovery_rate_per_min(std::size_t j) const { return recovery_rate_per_min_[j]; }
  [[nodiscard]] double cycle_s() const { return cycle_s_; }
  // Joint j's largest |τ| over the cycle at the study's reference body (N·m).
  [[nodiscard]] double reference_peak_torque_nm(std::size_t j) const { return reference_peak_nm_[j]; }

 private:
  std::vector<double> duration_s_;
  std::vector<double> start_s_;
  std::vector<CycleSegment> segments_;
  std::vector<std::vector<TorqueCoefficients>> coefficients_;
  std::vector<std::vector<TorqueCoefficients>> shift_coefficients_;
  std::vector<CoupleShareTerms> couple_share_;
  bool standing_ = false;
  std::vector<std::optional<StepStrengthTable>> step_strength_;
  std::vector<bool> recovers_;
  std::vector<double> recovery_rate_per_min_;
  std::vector<double> reference_peak_nm_;
  double cycle_s_ = 0.0;
  void add_step(double duration_s);
  void add_rest(double duration_s);
  void split_unloaded_steps();
  [[nodiscard]] std::vector<CycleSegment> split_unloaded_steps(std::size_t j) const;
  std::vector<std::vector<CycleSegment>> joint_segments_;
  std::unique_ptr<StaticTaskModel> strengths_;
};

}  // namespace ergopop::studies
