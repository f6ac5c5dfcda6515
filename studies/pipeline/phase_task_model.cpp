#include "studies/pipeline/phase_task_model.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "models/dynamic_torque_basis.hpp"
#include "models/joint_table.hpp"
#include "models/ma_recovery_model.hpp"
#include "models/single_subject_torque_angle.hpp"
#include "models/static_torque_basis.hpp"
#include "motion/motion_torques.hpp"

namespace ergopop::studies {

namespace {

// The anatomical coefficients of joint `joint` from a dynamic basis (sense of q converted per joint).
TorqueCoefficients coefficients_of(const models::JointVector& a, const models::JointVector& b,
                                   const models::JointVector& c, const models::JointVector& d1,
                                   const models::JointVector& d2, const models::JointVector& d3, int joint) {
  return {a(joint), b(joint), c(joint), d1(joint), d2(joint), d3(joint)};
}

double torque_of(const TorqueCoefficients& k, const TorqueCoefficients& body) {
  double tau = 0.0;
  for (std::size_t i = 0; i < k.size(); ++i) tau += k[i] * body[i];
  return tau;
}

// A step's share terms from the basis's static and inertial parts of H·F_Rz and H·F_z.
CoupleShareTerms share_terms(const models::StaticForceTerms& right, const models::StaticForceTerms& total,
                             const std::array<double, 3>& right_inertial,
                             const std::array<double, 3>& total_inertial) {
  const auto terms = [](const models::StaticForceTerms& f, const std::array<double, 3>& d) {
    return TorqueCoefficients{f.per_m_kg, f.per_m, f.constant, d[0], d[1], d[2]};
  };
  return {terms(right, right_inertial), terms(total, total_inertial)};
}

}  // namespace

PhaseTaskModel::PhaseTaskModel(const Study& study) {
  std::vector<int> joints;
  // harbo_2012_angle: the worker's strength S(θ) = S_Harbo·s(θ) follows the joint's angle step by step. The
  // strength model gives S at the task state's angle θ₀ (StaticTaskModel; 0 for phases), so each step's
  // torque terms are scaled by t(θ₀)/t(θₖ): f = |τₖ|·t(θ₀)/t(θₖ) / S(θ₀) = |τₖ| / S(θₖ), exactly, as f is
  // linear in the terms (models/single_subject_torque_angle.hpp).
  std::vector<std::optional<models::TorqueAngleShape>> shapes;
  for (const OutcomeJointSpec& spec : study.joints) {
    joints.push_back(models::joint_index(spec.joint_name));
    recovers_.push_back(spec.fatigue_model == models::MaRecoveryModel::kName);
    recovery_rate_per_min_.push_back(
        recovers_.back() ? spec.recovery_rate_per_min.value_or(models::kMaRecoveryRatePerMin) : 0.0);
    step_strength_.push_back(spec.strength.model == "anderson_2007"
                                 ? std::optional<StepStrengthTable>(
                                       std::in_place, models::parse_joint_action(spec.strength.action))
                                 : std::nullopt);
    shapes.push_back(spec.strength.model == "harbo_2012_angle"
                         ? models::single_subject_shape_for(models::parse_joint_action(spec.strength.action))
                         : std::nullopt);
  }
  const auto strength_scale = [&](std::size_t j, const models::JointVector& angle_rad) {
    if (!shapes[j]) return 1.0;
    const int joint = joints[j];
    return models::torque_angle_factor(*shapes[j], study.task.state.angle_rad(joint)) /
           models::torque_angle_factor(*shapes[j], angle_rad(joint));
  };
  const auto scaled = [](TorqueCoefficients k, double scale) {
    for (double& term : k) term *= scale;
    return k;
  };
  coefficients_.resize(joints.size());
  standing_ = study.task.support == models::BodySupport::standing;
  const bool standing = standing_;
  if (standing) shift_coefficients_.resize(joints.size());
  for (const TaskPhase& phase : study.task.phases) {
    if (phase.kind == TaskPhase::Kind::rest) {
      add_rest(phase.duration_s);
      continue;
    }
    CycleSegment segment;
    segment.first_step = duration_s_.size();
    if (phase.kind == TaskPhase::Kind::hold) {
      const models::StaticTorqueBasis basis(phase.state.q(), phase.state.loads, study.task.support);
      const models::JointVector a = models::anatomical_torque(basis.gravity_per_m_kg());
      const models::JointVector b = models::anatomical_torque(basis.force_per_m());
      const models::JointVector c = models::anatomical_torque(basis.moment());
      const models::JointVector zero = models::JointVector::Zero();
      add_step(phase.duration_s);
      if (standing) {
        const models::JointVector da = models::anatomical_torque(basis.shift_gravity_per_m_kg());
        const models::JointVector db = models::anatomical_torque(basis.shift_force_per_m());
        const models::JointVector dc = models::anatomical_torque(basis.shift_moment());
        for (std::size_t j = 0; j < joints.size(); ++j)
          shift_coefficients_[j].push_back(scaled(coefficients_of(da, db, dc, zero, zero, zero, joints[j]),
                                                  strength_scale(j, phase.state.angle_rad)));
        couple_share_.push_back(share_terms(basis.right_vertical(), basis.total_vertical(), {}, {}));
      }
      for (std::size_t j = 0; j < joints.size(); ++j) {
        coefficients_[j].push_back(scaled(coefficients_of(a, b, c, zero, zero, zero, joints[j]),
                                          strength_scale(j, phase.state.angle_rad)));
        // A held posture does not move (a hold's state has no velocity, studies/SCHEMA.md): ω = 0.
        if (step_strength_[j]) step_strength_[j]->add_step(phase.state.angle_rad(joints[j]), 0.0);
      }
    } else {
      const MotionPhase& motion = *phase.motion;
      const std::vector<models::DynamicTorqueBasis> basis =
          motion::per_frame_torque_basis(motion.clip, motion.rates, study.task.support);
      for (std::size_t i = 0; i + 1 < motion.clip.frame_count(); ++i) {
        const models::DynamicTorqueBasis& frame = basis[i];
        const models::JointVector a = models::anatomical_torque(frame.held().gravity_per_m_kg());
        const models::JointVector b = models::anatomical_torque(frame.held().force_per_m());
        const models::JointVector c = models::anatomical_torque(frame.held().moment());
        const models::JointVector d1 = models::anatomical_torque(frame.inertial_m_h2());
        const models::JointVector d2 = models::anatomical_torque(frame.inertial_m2_per_h());
        const models::JointVector d3 = models::anatomical_torque(frame.inertial_m3_per_h4());
        add_step(motion.clip.time_s[i + 1] - motion.clip.time_s[i]);
        if (standing) {
          const models::StaticTorqueBasis& held = frame.held();
          const models::JointVector da = models::anatomical_torque(held.shift_gravity_per_m_kg());
          const models::JointVector db = models::anatomical_torque(held.shift_force_per_m());
          const models::JointVector dc = models::anatomical_torque(held.shift_moment());
          const models::JointVector dd1 = models::anatomical_torque(frame.shift_inertial()[0]);
          const models::JointVector dd2 = models::anatomical_torque(frame.shift_inertial()[1]);
          const models::JointVector dd3 = models::anatomical_torque(frame.shift_inertial()[2]);
          for (std::size_t j = 0; j < joints.size(); ++j)
            shift_coefficients_[j].push_back(scaled(coefficients_of(da, db, dc, dd1, dd2, dd3, joints[j]),
                                                    strength_scale(j, motion.clip.angle_rad[i])));
          couple_share_.push_back(share_terms(held.right_vertical(), held.total_vertical(),
                                              frame.right_vertical_inertial(),
                                              frame.total_vertical_inertial()));
        }
        for (std::size_t j = 0; j < joints.size(); ++j) {
          coefficients_[j].push_back(scaled(coefficients_of(a, b, c, d1, d2, d3, joints[j]),
                                            strength_scale(j, motion.clip.angle_rad[i])));
          // Frame i's angle and rate, as its torques over [tᵢ, tᵢ₊₁).
          if (step_strength_[j])
            step_strength_[j]->add_step(motion.clip.angle_rad[i](joints[j]),
                                        motion.rates.rate_rad_s[i](joints[j]));
        }
      }
    }
    segment.end_step = duration_s_.size();
    segments_.push_back(segment);
  }
  start_s_.push_back(cycle_s_);
  split_unloaded_steps();
  const TorqueCoefficients reference =
      body_factors(study.population.reference_stature_m, study.population.reference_mass_kg);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    double peak = 0.0;
    for (std::size_t s = 0; s < step_count(); ++s)
      peak = std::max(peak, std::abs(torque_nm(j, s, reference)));
    reference_peak_nm_.push_back(peak);
  }
  strengths_ = std::make_unique<StaticTaskModel>(study, reference_peak_nm_);
}

PhaseTaskModel::PhaseTaskModel(const PhaseTaskModel& prepared, const Study& rested, double rest_s)
    : duration_s_(prepared.duration_s_),
      start_s_(prepared.start_s_),
      segments_(prepared.segments_),
      coefficients_(prepared.coefficients_),
      shift_coefficients_(prepared.shift_coefficients_),
      couple_share_(prepared.couple_share_),
      standing_(prepared.standing_),
      step_strength_(prepared.step_strength_),
      recovers_(prepared.recovers_),
      recovery_rate_per_min_(prepared.recovery_rate_per_min_),
      reference_peak_nm_(prepared.reference_peak_nm_),
      cycle_s_(prepared.cycle_s_) {
  // As the study's constructor would go on: the rest step, then the cycle's end; a rest adds nothing to the
  // reference peaks (its coefficients are zero), so the strengths are calibrated to the same torques.
  start_s_.pop_back();
  add_rest(rest_s);
  start_s_.push_back(cycle_s_);
  split_unloaded_steps();
  strengths_ = std::make_unique<StaticTaskModel>(rested, reference_peak_nm_);
}

double PhaseTaskModel::torque_nm(std::size_t j, std::size_t s, const TorqueCoefficients& body) const {
  const double base = torque_of(coefficients_[j][s], body);
  if (!shares_couples()) return base;
  const CoupleShareTerms& share = couple_share_[s];
  return base + torque_of(share.right, body) / torque_of(share.total, body) *
                    torque_of(shift_coefficients_[j][s], body);
}

void PhaseTaskModel::add_step(double duration_s) {
  start_s_.push_back(cycle_s_);
  duration_s_.push_back(duration_s);
  cycle_s_ += duration_s;
}

// A rest phase: one step without load, a rest segment of its own.
void PhaseTaskModel::add_rest(double duration_s) {
  const std::size_t step = duration_s_.size();
  add_step(duration_s);
  for (auto& per_joint : coefficients_) per_joint.push_back({});
  for (auto& per_joint : shift_coefficients_) per_joint.push_back({});
  // Nothing to share in a rest: s = 0/1.
  if (standing_) couple_share_.push_back({{}, {0.0, 0.0, 1.0, 0.0, 0.0, 0.0}});
  for (auto& table : step_strength_)
    if (table) table->add_rest();
  segments_.push_back({true, step, step + 1});
}

// A work step whose coefficients are all zero at a joint loads nothing there (f = 0 for every worker): the
// fatigue models rest there (models/ma_recovery_model.hpp), so it becomes a rest segment of its own in that
// joint's segments, and the per-worker loop over work steps never meets f = 0.
void PhaseTaskModel::split_unloaded_steps() {
  for (std::size_t j = 0; j < coefficients_.size(); ++j) joint_segments_.push_back(split_unloaded_steps(j));
}

std::vector<CycleSegment> PhaseTaskModel::split_unloaded_steps(std::size_t j) const {
  const auto unloaded = [this, j](std::size_t s) {
    for (double k : coefficients_[j][s])
      if (k != 0.0) return false;
    if (shares_couples())
      for (double k : shift_coefficients_[j][s])
        if (k != 0.0) return false;
    return true;
  };
  std::vector<CycleSegment> split;
  for (const CycleSegment& segment : segments_) {
    if (segment.rest) {
      split.push_back(segment);
      continue;
    }
    std::size_t first = segment.first_step;
    for (std::size_t s = segment.first_step; s < segment.end_step; ++s) {
      if (!unloaded(s)) continue;
      if (s > first) split.push_back({false, first, s});
      split.push_back({true, s, s + 1});
      first = s + 1;
    }
    if (first < segment.end_step) split.push_back({false, first, segment.end_step});
  }
  return split;
}

}  // namespace ergopop::studies
