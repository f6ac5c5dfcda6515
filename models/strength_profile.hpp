#pragma once
// The "calibrated" strength model: a posture-independent mean and coefficient of variation
// (CV = σ/S) per joint action and sex, supplied by the study.
//
// Why it exists: the paper takes its strengths from Chaffin, Andersson & Martin's (1999)
// posture-dependent equations, whose coefficients could not be confirmed in any source available
// to this project (docs/sources.md, "Joint strength"). What the paper's tables do fix is the outcome: its
// MET table implies, at the drilling posture, the mean worker's relative load f and the strength
// CV per joint (models/drilling_calibration.hpp). A study therefore sets each mean so that the
// mean worker's relative load at the task posture equals such a target (calibrated_mean_nm), and
// the pipeline (inverse dynamics → strength → fatigue) reproduces the paper's tables without
// pasting them. The provenance string says so in every report.
#include <array>
#include <optional>
#include <string_view>

#include "models/joint_strength.hpp"

namespace ergopop::models {

struct CalibratedStrength {
  double mean_nm = 0.0;  // population mean moment strength S (N·m), > 0
  double cv = 0.0;       // σ/S (dimensionless), ≥ 0
};

class CalibratedStrengthProfile final : public StrengthModel {
 public:
  // Sets the entry for one action and sex; throws std::invalid_argument unless mean_nm is finite
  // and > 0 and cv is finite and ≥ 0.
  void set(JointAction action, Sex sex, CalibratedStrength entry);
  void set_both_sexes(JointAction action, CalibratedStrength entry);

  [[nodiscard]] bool has(JointAction action, Sex sex) const;

  // {S, CV·S} whatever the posture; throws std::invalid_argument if the study supplied no entry
  // for this action and sex. No allocation on success (a table lookup).
  [[nodiscard]] StrengthEstimate strength(JointAction action, const StrengthPosture& posture,
                                          Sex sex) const override;

  [[nodiscard]] std::string_view name() const override { return "calibrated"; }
  [[nodiscard]] std::string_view provenance() const override;

 private:
  std::array<std::array<std::optional<CalibratedStrength>, kSexCount>, kJointActionCount> entries_{};
};

// Mean strength S (N·m) that makes a joint torque `torque_nm` a relative load
// `target_relative_load` = |τ|/S for the mean worker. Throws std::invalid_argument unless the
// torque is finite and non-zero and 0 < target ≤ 1.
double calibrated_mean_nm(double torque_nm, double target_relative_load);

}  // namespace ergopop::models
