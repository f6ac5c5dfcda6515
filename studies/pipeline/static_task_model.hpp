#pragma once
// Everything about a study's static task that does not depend on the worker, computed once per
// study: the torque basis of each reported joint (τ = H·(M·a + b) + c, models/static_torque_basis.hpp),
// the population strength of its joint action by sex, its muscle group's fatigue-resistance law.
// The per-worker loop then costs a few multiply-adds per joint (docs/architecture.md,
// "The per-worker loop allocates nothing").
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "models/fatigue_resistance.hpp"
#include "models/joint_strength.hpp"
#include "models/published_strength_law.hpp"
#include "models/sex.hpp"
#include "models/static_torque_basis.hpp"
#include "studies/input/study.hpp"

namespace ergopop::studies {

// Upper bound on reported joints, muscle groups and strength actions per study, so that a worker's
// draws live in fixed-size arrays (no allocation in the per-worker loop).
inline constexpr std::size_t kMaxReportedJoints = 8;

struct ReportedJoint {
  std::string label;
  int joint = 0;                // index in the paper's Table 1
  std::size_t action_slot = 0;  // which of the study's distinct strength actions (shared z-score)
  std::size_t group_slot = 0;   // which of the study's distinct muscle groups (shared m)
  // τ(H, M) = H·(M·a + b) + c for this joint, N·m, anatomical sense; standing, the torque τ₀ at s = 0 of
  // τ₀ + s·Δτ (models/static_torque_basis.hpp).
  double torque_per_m_kg = 0.0;
  double torque_per_m = 0.0;
  double torque_constant_nm = 0.0;
  // Standing: Δτ's three terms and the share s = H·F_Rz / H·F_z of the ground's couples the right foot takes.
  bool shares_couples = false;
  double shift_per_m_kg = 0.0;
  double shift_per_m = 0.0;
  double shift_constant_nm = 0.0;
  models::StaticForceTerms right_vertical;
  models::StaticForceTerms total_vertical;
  double reference_torque_nm = 0.0;  // at the study's reference body
  // The population strength by sex; for a published model, that of the study's reference body at the
  // middle of its sex's age range (the percentile grid's reference worker).
  std::array<models::StrengthEstimate, models::kSexCount> strength{};
  // A published model (anderson_2007, harbo_2012): each worker's strength from their sex, age, stature and
  // mass at the task posture, instead of `strength`.
  bool published = false;
  std::array<models::PublishedStrengthLaw, models::kSexCount> published_law{};
  [[nodiscard]] models::StrengthEstimate worker_strength(models::Sex sex, double age_years, double stature_m,
                                                         double mass_kg) const noexcept {
    const std::size_t s = static_cast<std::size_t>(models::sex_index(sex));
    return published ? published_law[s].at(age_years, stature_m, mass_kg) : strength[s];
  }
  [[nodiscard]] double torque_nm(double stature_m, double mass_kg) const {
    const double base = stature_m * (mass_kg * torque_per_m_kg + torque_per_m) + torque_constant_nm;
    if (!shares_couples) return base;
    const double share =
        right_vertical.times_stature(stature_m, mass_kg) / total_vertical.times_stature(stature_m, mass_kg);
    return base + share * (stature_m * (mass_kg * shift_per_m_kg + shift_per_m) + shift_constant_nm);
  }
};

class StaticTaskModel {
 public:
  // Throws std::invalid_argument on unknown joint names or strength actions, on more than
  // kMaxReportedJoints joints, or on a calibrated joint whose reference torque is zero.
  // `calibration_torque_nm` (one per joint, or empty): the reference body's torque a calibrated strength is
  // anchored to instead of the held posture's (a task of phases: its cycle's peak, phase_task_model.hpp).
  explicit StaticTaskModel(const Study& study, std::span<const double> calibration_torque_nm = {});

  [[nodiscard]] const std::vector<ReportedJoint>& joints() const { return joints_; }
  // The study's distinct muscle groups, in order of first appearance, and their laws.
  [[nodiscard]] const std::vector<FatigueResistanceLaw>& resistance_laws() const { return resistance_laws_; }
  // The study's distinct strength actions and muscle groups, indexed by action_slot / group_slot.
  [[nodiscard]] const std::vector<models::JointAction>& actions() const { return actions_; }
  [[nodiscard]] const std::vector<models::MuscleGroup>& groups() const { return groups_; }
  [[nodiscard]] const std::string& strength_provenance() const { return strength_provenance_; }

 private:
  // Appends a strength model's provenance to strength_provenance() unless it is there already.
  void add_provenance(std::string_view provenance);

  std::vector<ReportedJoint> joints_;
  std::vector<FatigueResistanceLaw> resistance_laws_;
  std::vector<models::JointAction> actions_;
  std::vector<models::MuscleGroup> groups_;
  std::string strength_provenance_;
};

}  // namespace ergopop::studies
