#include "models/body_model.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "models/forward_kinematics.hpp"

namespace ergopop::models {
namespace {

constexpr double kPercent = 0.01;
constexpr double kTwelfth = 1.0 / 12.0;
constexpr double kSphereInertiaFactor = 0.4;  // I = 2/5 m r² for a uniform ball

void require_positive_finite(double value, const char* what, const char* unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string(what) + " must be a finite number > 0 " + unit + ", got " +
                                std::to_string(value));
  }
}

JointGeometry scaled_geometry(const JointRow& row, double stature_m) {
  const Eigen::Matrix3d rot_gamma =
      Eigen::AngleAxisd(row.gamma_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d rot_alpha =
      Eigen::AngleAxisd(row.alpha_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  JointGeometry joint;
  joint.parent = row.parent;
  joint.fixed_rotation = rot_gamma * rot_alpha;
  joint.origin_in_parent = rot_gamma * Eigen::Vector3d(row.d_per_h, 0.0, row.b_per_h) * stature_m +
                           joint.fixed_rotation * Eigen::Vector3d(0.0, 0.0, row.r_per_h) * stature_m;
  joint.q_ini_rad = row.q_ini_rad;
  return joint;
}

// Inertia about the centre of mass, world axes, of a uniform shape whose long axis is `axis` (unit).
// Cuboids: the width is along world Y at the reference posture (the torso's lateral axis).
Eigen::Matrix3d shape_inertia(const Segment& s, const Eigen::Vector3d& axis) {
  const Eigen::Matrix3d along = axis * axis.transpose();
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  switch (s.shape) {
    case SegmentShape::cylinder: {
      const double transverse =
          s.mass_kg * (3.0 * s.radius_m * s.radius_m + s.length_m * s.length_m) * kTwelfth;
      const double axial = s.mass_kg * s.radius_m * s.radius_m / 2.0;
      return transverse * (identity - along) + axial * along;
    }
    case SegmentShape::sphere:
      return kSphereInertiaFactor * s.mass_kg * s.radius_m * s.radius_m * identity;
    case SegmentShape::cuboid: {
      const Eigen::Vector3d lateral = Eigen::Vector3d::UnitY();
      const Eigen::Vector3d fore_aft = lateral.cross(axis).normalized();
      const double h2 = s.length_m * s.length_m, w2 = s.width_m * s.width_m, d2 = s.depth_m * s.depth_m;
      return s.mass_kg * kTwelfth *
             ((w2 + d2) * along + (h2 + d2) * lateral * lateral.transpose() +
              (h2 + w2) * fore_aft * fore_aft.transpose());
    }
  }
  throw std::logic_error("unknown segment shape");
}

Segment scaled_segment(const SegmentSpec& spec, const FramePoses& reference, double stature_m,
                       double mass_kg) {
  Segment s{};
  s.name = spec.name;
  s.joint = joint_index(spec.attached_joint);
  s.shape = spec.shape;
  s.length_m = spec.length_per_h * stature_m;
  s.mass_kg = spec.group_percent * spec.individual_percent * kPercent * kPercent * mass_kg;
  switch (spec.shape) {
    case SegmentShape::cylinder:
      s.radius_m = std::sqrt(s.mass_kg / (spec.density_kg_m3 * std::numbers::pi * s.length_m));
      break;
    case SegmentShape::sphere:
      s.radius_m = s.length_m / 2.0;
      break;
    case SegmentShape::cuboid:
      s.width_m = spec.width_per_h * stature_m;
      s.depth_m = s.mass_kg / (spec.density_kg_m3 * s.length_m * s.width_m);
      break;
  }
  const Eigen::Vector3d axis(spec.direction[0], spec.direction[1], spec.direction[2]);
  const Eigen::Vector3d start =
      reference[joint_index(spec.from_joint)].origin_m + axis * spec.start_per_h * stature_m;
  s.com_reference_m = start + axis * s.length_m / 2.0;
  s.inertia_com_reference_kg_m2 = shape_inertia(s, axis);
  const FramePose& frame = reference[s.joint];
  s.com_local_m = frame.rotation.transpose() * (s.com_reference_m - frame.origin_m);
  s.inertia_com_local_kg_m2 = frame.rotation.transpose() * s.inertia_com_reference_kg_m2 * frame.rotation;
  return s;
}

// Parallel-axis theorem: inertia about the frame origin of a mass m at c with inertia I_c about c.
Eigen::Matrix3d inertia_about_origin(const Segment& s) {
  const Eigen::Vector3d& c = s.com_local_m;
  return s.inertia_com_local_kg_m2 +
         s.mass_kg * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

}  // namespace

BodyModel BodyModel::build(const Anthropometry& anthropometry) {
  require_positive_finite(anthropometry.stature_m, "stature", "m");
  require_positive_finite(anthropometry.mass_kg, "body mass", "kg");
  BodyModel body;
  body.anthropometry_ = anthropometry;
  const auto& rows = joint_table();
  for (int j = 0; j < kJointCount; ++j) {
    body.joints_[j] = scaled_geometry(rows[j], anthropometry.stature_m);
    body.reference_q_(j) = rows[j].q_ini_rad;
  }
  const FramePoses reference = forward_kinematics(body, body.reference_q_);
  const auto& specs = segment_table();
  for (int i = 0; i < kSegmentCount; ++i) {
    const Segment s = scaled_segment(specs[i], reference, anthropometry.stature_m, anthropometry.mass_kg);
    body.segments_[i] = s;
    LinkInertia& link = body.links_[s.joint];
    link.mass_kg += s.mass_kg;
    link.first_moment_kg_m += s.mass_kg * s.com_local_m;
    link.inertia_origin_kg_m2 += inertia_about_origin(s);
  }
  return body;
}

const Segment& BodyModel::segment(std::string_view name) const {
  for (const Segment& s : segments_) {
    if (s.name == name) return s;
  }
  std::string valid;
  for (const Segment& s : segments_) valid += (valid.empty() ? "" : ", ") + std::string(s.name);
  throw std::invalid_argument("unknown segment '" + std::string(name) + "'; expected one of: " + valid);
}

double BodyModel::total_mass_kg() const {
  double total = 0.0;
  for (const Segment& s : segments_) total += s.mass_kg;
  return total;
}

}  // namespace ergopop::models
