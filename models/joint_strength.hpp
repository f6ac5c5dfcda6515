#pragma once
// Joint moment strength: which joint actions the models know, the posture a strength depends on,
// and the interface every strength model sits behind (posture-dependent equations or a profile
// calibrated by the study), so that a study picks its model by name.
//
// A strength is a population law, not one number: the mean S and standard deviation σ (N·m) of
// the maximum static moment a population can exert for one joint action. Worker percentiles are
// S + z·σ with z a standard normal deviate, as in 3DSSPP (Chaffin, Andersson & Martin,
// Occupational Biomechanics, 3rd ed., 1999, ch. 6) and as the paper's tables use them
// (columns S−2σ … S+2σ of Ma et al.'s "Maximum endurance time" table).
#include <array>
#include <cstddef>
#include <limits>
#include <string_view>

#include "models/sex.hpp"

namespace ergopop::models {

// Sagittal and frontal joint actions. "Torso" is the low back (L5/S1) moment, flexion bending
// forward. The lower-limb and wrist actions were added for the published strengths
// (models/anderson_2007_strength.hpp, models/harbo_2012_strength.hpp); new actions go at the end, so
// that the existing ones keep their index (and their draw slot, distributions/worker_draw_layout.hpp).
// Ankle dorsiflexion lifts the toes; plantarflexion (the calf) pushes them down.
enum class JointAction {
  shoulder_flexion,
  shoulder_extension,
  shoulder_abduction,
  shoulder_adduction,
  elbow_flexion,
  elbow_extension,
  torso_flexion,
  torso_extension,
  hip_flexion,
  hip_extension,
  knee_flexion,
  knee_extension,
  ankle_dorsiflexion,
  ankle_plantarflexion,
  wrist_flexion,
  wrist_extension,
};

inline constexpr std::size_t kJointActionCount = 16;

inline constexpr std::array<JointAction, kJointActionCount> kAllJointActions = {
    JointAction::shoulder_flexion,   JointAction::shoulder_extension,   JointAction::shoulder_abduction,
    JointAction::shoulder_adduction, JointAction::elbow_flexion,        JointAction::elbow_extension,
    JointAction::torso_flexion,      JointAction::torso_extension,      JointAction::hip_flexion,
    JointAction::hip_extension,      JointAction::knee_flexion,         JointAction::knee_extension,
    JointAction::ankle_dorsiflexion, JointAction::ankle_plantarflexion, JointAction::wrist_flexion,
    JointAction::wrist_extension,
};

// Position of `action` in kAllJointActions, for per-action lookup tables.
constexpr std::size_t joint_action_index(JointAction action) { return static_cast<std::size_t>(action); }

// snake_case name used in study files and reports, e.g. "shoulder_flexion".
std::string_view to_string(JointAction action);

// Inverse of to_string; throws std::invalid_argument listing every accepted name otherwise.
JointAction parse_joint_action(std::string_view name);

// Population strength for one joint action, sex and posture (N·m): normal with this mean and SD, bounded
// above by cap_nm (a published law's measured maximum, models/published_strength_law.hpp; none otherwise).
struct StrengthEstimate {
  double mean_nm = 0.0;
  double sd_nm = 0.0;
  double cap_nm = std::numeric_limits<double>::infinity();
};

// Anatomical joint angles in degrees, as the body model names them: 0 is the neutral standing
// posture (arm hanging, elbow straight, trunk upright); positive flexion moves the segment
// forward (shoulder, trunk, hip) or closes the joint (elbow). A strength equation that uses
// another convention (e.g. an included elbow angle, 180° = straight) converts inside and says so.
struct StrengthPosture {
  double shoulder_flexion_deg = 0.0;
  double shoulder_abduction_deg = 0.0;
  double elbow_flexion_deg = 0.0;
  double trunk_flexion_deg = 0.0;
  double hip_flexion_deg = 0.0;
};

class StrengthModel {
 public:
  virtual ~StrengthModel() = default;

  // Mean and SD of the population's moment strength for `action` at `posture`. Throws
  // std::invalid_argument when the model has no data for that action and sex.
  [[nodiscard]] virtual StrengthEstimate strength(JointAction action, const StrengthPosture& posture,
                                                  Sex sex) const = 0;

  // Name a study uses to select the model (e.g. "calibrated").
  [[nodiscard]] virtual std::string_view name() const = 0;

  // Where the numbers come from (citation, or how they were derived), for reports.
  [[nodiscard]] virtual std::string_view provenance() const = 0;
};

// The strength of the worker z standard deviations from the mean: S + z·σ (normal law). The
// normal law has a lower tail below zero (z < −S/σ, about −4.3 at the paper's shoulder CV); a
// strength cannot be negative, so that tail is returned as 0 N·m: a worker who cannot hold any
// load. Above the cap the strength is the cap. NaN stays NaN. Allocation-free, for the per-worker loop.
inline double strength_at_percentile(const StrengthEstimate& estimate, double z) {
  const double strength_nm = estimate.mean_nm + z * estimate.sd_nm;
  if (strength_nm < 0.0) return 0.0;
  return strength_nm > estimate.cap_nm ? estimate.cap_nm : strength_nm;
}

// Standard normal deviate z of a population percentile, e.g. 95 → 1.6449, 50 → 0. Throws
// std::invalid_argument unless 0 < percentile < 100.
double z_from_percentile(double percentile);

}  // namespace ergopop::models
