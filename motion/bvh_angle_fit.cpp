#include "motion/bvh_angle_fit.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

#include "models/body_point.hpp"
#include "models/forward_kinematics.hpp"
#include "motion/text_file.hpp"

namespace ergopop::motion {
namespace {

using Vector3 = Eigen::Vector3d;

// Plausible standing heights of the rest skeleton, metres (a child to a very tall adult).
constexpr double kMinHeight_m = 0.8;
constexpr double kMaxHeight_m = 2.5;
// Weight of the penalty that holds undetermined angles at 0, per radian (see the header).
constexpr double kPenalty = 1e-4;
constexpr double kStep_rad = 1e-6;  // central differences: error ~ step² × third derivative ~ 1e-12
constexpr int kMaxIterations = 200;
// Converged when a step moves no angle by more than this, or gains less than this fraction of the cost (a
// noisy recording's minimum has a cost > 0, where steps shrink slowly).
constexpr double kConverged_rad = 1e-10;
constexpr double kConvergedCostFraction = 1e-14;
constexpr double kMinDamping = 1e-12;
constexpr double kMaxDamping = 1e12;
// Axial rotations no landmark direction shows: held at 0, not fitted.
constexpr std::array<std::string_view, 3> kUnseenJoints{"neck_rotation", "right_forearm_pronation",
                                                        "left_forearm_pronation"};

std::size_t landmark(std::string_view name) {
  for (std::size_t k = 0; k < kLandmarkCount; ++k)
    if (kLandmarks[k] == name) return k;
  throw std::logic_error("no landmark " + std::string(name));
}

// The fitted segments, from landmark to landmark.
struct SegmentPair {
  std::size_t from, to;
};
std::vector<SegmentPair> fitted_segments() {
  const std::pair<const char*, const char*> names[] = {{"right_hip", "left_hip"},
                                                       {"hips", "chest"},
                                                       {"chest", "neck"},
                                                       {"right_shoulder", "left_shoulder"},
                                                       {"neck", "head"},
                                                       {"right_shoulder", "right_elbow"},
                                                       {"right_elbow", "right_wrist"},
                                                       {"left_shoulder", "left_elbow"},
                                                       {"left_elbow", "left_wrist"},
                                                       {"right_hip", "right_knee"},
                                                       {"right_knee", "right_ankle"},
                                                       {"right_ankle", "right_toe"},
                                                       {"left_hip", "left_knee"},
                                                       {"left_knee", "left_ankle"},
                                                       {"left_ankle", "left_toe"}};
  std::vector<SegmentPair> pairs;
  for (const auto& [a, b] : names) pairs.push_back({landmark(a), landmark(b)});
  return pairs;
}

// The body model's point for each landmark (a unit body: only directions are used).
std::array<models::BodyPoint, kLandmarkCount> model_landmarks(const models::BodyModel& body) {
  std::array<models::BodyPoint, kLandmarkCount> points;
  for (std::size_t k = 0; k < kLandmarkCount; ++k) {
    const std::string_view name = kLandmarks[k];
    if (name == "hips") {
      points[k] = {0, Vector3::Zero()};
    } else if (name == "chest") {
      points[k] = {models::joint_index("thoracic_flexion"), Vector3::Zero()};
    } else if (name == "neck") {  // the joint centre; body_point("neck") is the neck segment's centre of mass
      points[k] = {models::joint_index("neck_flexion"), Vector3::Zero()};
    } else if (name == "right_toe" || name == "left_toe") {
      points[k] = models::body_point(body, name == "right_toe" ? "right_foot" : "left_foot");
    } else {
      points[k] = models::body_point(body, name);
    }
  }
  return points;
}

class DirectionFit {
 public:
  explicit DirectionFit(std::vector<Vector3> targets)
      : body_(models::BodyModel::build({1.0, 1.0})),
        points_(model_landmarks(body_)),
        segments_(fitted_segments()),
        targets_(std::move(targets)) {
    fitted_.fill(true);
    for (std::string_view joint : kUnseenJoints)
      fitted_[static_cast<std::size_t>(models::joint_index(joint))] = false;
  }

  using Residual = Eigen::Matrix<double, Eigen::Dynamic, 1>;

  Residual residual(const models::JointVector& angle) {
    models::forward_kinematics(body_, models::q_from_anatomical(angle), poses_);
    Residual r(3 * static_cast<Eigen::Index>(segments_.size()) + models::kJointCount);
    for (std::size_t s = 0; s < segments_.size(); ++s) {
      const Vector3 d = (world(segments_[s].to) - world(segments_[s].from)).normalized();
      r.segment<3>(3 * static_cast<Eigen::Index>(s)) = d - targets_[s];
    }
    r.tail<models::kJointCount>() = kPenalty * angle;
    return r;
  }

  models::JointVector solve(models::JointVector angle) {
    Residual r = residual(angle);
    double cost = r.squaredNorm();
    double damping = kMinDamping;
    Eigen::MatrixXd jacobian(r.size(), models::kJointCount);
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
      for (int j = 0; j < models::kJointCount; ++j) {
        jacobian.col(j).setZero();
        if (!fitted_[static_cast<std::size_t>(j)]) continue;
        models::JointVector plus = angle, minus = angle;
        plus(j) += kStep_rad;
        minus(j) -= kStep_rad;
        jacobian.col(j) = (residual(plus) - residual(minus)) / (2 * kStep_rad);
      }
      Eigen::Matrix<double, models::kJointCount, models::kJointCount> normal =
          jacobian.transpose() * jacobian;
      for (int j = 0; j < models::kJointCount; ++j) {
        if (!fitted_[static_cast<std::size_t>(j)]) normal(j, j) = 1.0;  // gradient 0: the angle stays at 0
      }
      const models::JointVector gradient = jacobian.transpose() * r;
      for (;;) {
        // Marquardt's scaling: the damping is relative to each angle's own curvature, so that the weakly
        // determined directions (curvature ~ the penalty's 1e-8) converge as fast as the others.
        Eigen::Matrix<double, models::kJointCount, models::kJointCount> damped = normal;
        damped.diagonal() *= 1.0 + damping;
        const models::JointVector step = -damped.ldlt().solve(gradient);
        const models::JointVector trial = angle + step;
        const Residual r_trial = residual(trial);
        const double trial_cost = r_trial.squaredNorm();
        if (trial_cost <= cost) {
          const bool converged = step.cwiseAbs().maxCoeff() < kConverged_rad ||
                                 cost - trial_cost <= kConvergedCostFraction * cost;
          angle = trial;
          r = r_trial;
          cost = trial_cost;
          damping = std::max(damping / 10.0, kMinDamping);
          if (converged) return angle;
          break;
        }
        damping *= 10.0;
        if (damping > kMaxDamping) return angle;  // no descent left: a minimum to round-off
      }
    }
    return angle;
  }

  void set_targets(std::vector<Vector3> targets) { targets_ = std::move(targets); }
  [[nodiscard]] const std::vector<SegmentPair>& segments() const { return segments_; }

 private:
  Vector3 world(std::size_t k) const {
    const models::FramePose& pose = poses_[static_cast<std::size_t>(points_[k].frame)];
    return pose.rotation * points_[k].position + pose.origin_m;
  }

  models::BodyModel body_;
  std::array<models::BodyPoint, kLandmarkCount> points_;
  std::vector<SegmentPair> segments_;
  std::vector<Vector3> targets_;
  models::FramePoses poses_{};
  std::array<bool, models::kJointCount> fitted_{};
};

}  // namespace

BvhUp parse_bvh_up(std::string_view name) {
  if (name == "y") return BvhUp::y;
  if (name == "z") return BvhUp::z;
  throw std::invalid_argument("--bvh-up must be y or z, not '" + std::string(name) + "'");
}

double parse_bvh_unit_m(std::string_view name) {
  if (name == "cm") return 0.01;
  if (name == "m") return 1.0;
  throw std::invalid_argument("--bvh-unit must be cm or m, not '" + std::string(name) + "'");
}

MotionClip fit_bvh_angles(const BvhFile& bvh, const BvhOptions& options) {
  const bool default_mapping = options.mapping_file.empty();
  const std::string mapping_name =
      default_mapping ? "the default mapping (data/bvh_mapping.txt)" : options.mapping_file;
  const BvhMapping mapping = parse_bvh_mapping(
      default_mapping ? default_bvh_mapping_text() : read_mapping_text_file(options.mapping_file),
      mapping_name);
  const std::array<int, kLandmarkCount> node = resolve_landmarks(bvh, mapping, mapping_name);

  // The body's axes in the file's: up as told, left from the rest skeleton's hips, forward = left × up.
  const std::vector<Vector3> rest =
      bvh_positions(bvh, std::vector<double>(static_cast<std::size_t>(bvh.channel_count), 0.0));
  const Vector3 up = options.up == BvhUp::y ? Vector3::UnitY() : Vector3::UnitZ();
  double low = rest[0].dot(up), high = low;
  for (const Vector3& p : rest) {
    low = std::min(low, p.dot(up));
    high = std::max(high, p.dot(up));
  }
  const double height_m = (high - low) * options.unit_m;
  if (!(height_m >= kMinHeight_m && height_m <= kMaxHeight_m)) {
    throw std::invalid_argument(bvh.source + ": the rest skeleton is " + std::to_string(height_m) +
                                " m tall with --bvh-unit " + (options.unit_m == 1.0 ? "m" : "cm") +
                                " and --bvh-up " + (options.up == BvhUp::y ? "y" : "z") +
                                "; expected 0.8-2.5 m: check the unit and the vertical axis");
  }
  const Vector3 hips = rest[static_cast<std::size_t>(node[landmark("left_hip")])] -
                       rest[static_cast<std::size_t>(node[landmark("right_hip")])];
  const Vector3 left_raw = hips - hips.dot(up) * up;
  if (left_raw.norm() < 1e-9 * hips.norm() || hips.norm() == 0.0) {
    throw std::invalid_argument(bvh.source +
                                ": the rest skeleton's hips are not side by side; cannot tell its left");
  }
  const Vector3 left = left_raw.normalized();
  Eigen::Matrix3d to_body;
  to_body.row(0) = left.cross(up).transpose();
  to_body.row(1) = left.transpose();
  to_body.row(2) = up.transpose();

  MotionClip clip;
  clip.source = bvh.source;
  clip.recorded.fill(true);
  for (std::string_view unseen : kUnseenJoints)
    clip.recorded[static_cast<std::size_t>(models::joint_index(unseen))] = false;
  DirectionFit fit({});
  models::JointVector angle = models::JointVector::Zero();
  for (std::size_t f = 0; f < bvh.frames.size(); ++f) {
    const std::vector<Vector3> position = bvh_positions(bvh, bvh.frames[f]);
    std::vector<Vector3> targets;
    for (const auto& s : fit.segments()) {
      const Vector3 d = to_body * (position[static_cast<std::size_t>(node[s.to])] -
                                   position[static_cast<std::size_t>(node[s.from])]);
      if (d.norm() == 0.0) {
        throw std::invalid_argument(bvh.source + ": frame " + std::to_string(f + 1) + ": landmarks '" +
                                    std::string(kLandmarks[s.from]) + "' and '" +
                                    std::string(kLandmarks[s.to]) + "' coincide");
      }
      targets.push_back(d.normalized());
    }
    fit.set_targets(std::move(targets));
    angle = fit.solve(angle);
    // The channels are bounded (motion/input_limits.hpp), so this is a guard: NaN never reaches a torque.
    if (!angle.allFinite())
      throw std::invalid_argument(bvh.source + ": frame " + std::to_string(f + 1) +
                                  ": the joint angles fitted to it are not finite numbers");
    clip.time_s.push_back(static_cast<double>(f) * bvh.frame_time_s);
    clip.angle_rad.push_back(angle);
    clip.loads.emplace_back();
  }
  return clip;
}

MotionClip load_bvh_motion_file(const std::string& path, const BvhOptions& options) {
  return fit_bvh_angles(load_bvh_file(path), options);
}

}  // namespace ergopop::motion
