#include "reports/body_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <vector>

#include "models/inverse_dynamics.hpp"
#include "reports/program_version.hpp"

namespace ergopop::reports {

using namespace studies;  // the results this layer renders
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// An angle read in degrees and stored in radians comes back a few ulps off (30° as 29.999999999999996):
// rounded to 10⁻⁹°, far below any posture's precision, it prints as the posture file wrote it.
double degrees_as_written(double radians) { return std::round(radians * kDegPerRad * 1e9) / 1e9; }
constexpr int kJsonIndent = 2;
// The table prints round-off (|x| < 1e-9, e.g. 1e-17 m off an axis) as 0 rather than "-0.0000"; the JSON
// keeps the computed values.
constexpr double kDisplayZero = 1e-9;

double shown(double x) { return std::abs(x) < kDisplayZero ? 0.0 : x; }

std::string_view shape_name(models::SegmentShape shape) {
  switch (shape) {
    case models::SegmentShape::cylinder:
      return "cylinder";
    case models::SegmentShape::sphere:
      return "sphere";
    case models::SegmentShape::cuboid:
      return "cuboid";
  }
  return "unknown";
}

std::string_view parent_name(int parent) {
  return parent == models::kWorldParent ? std::string_view("world") : models::joint_name(parent);
}

nlohmann::ordered_json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::ordered_json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(vector_json(m.row(i).transpose()));
  return rows;
}

}  // namespace

models::JointVector anatomical_joint_torques(const models::BodyModel& body, const TaskState& state,
                                             models::BodySupport support) {
  const std::vector<models::ExternalWrench> loads = models::resolve_loads(body, state.loads);
  models::InverseDynamicsWorkspace ws(body);
  return models::anatomical_torque(models::inverse_dynamics(body, state.q(), state.qd(), state.qdd(), loads,
                                                            ws, models::kGravityWorld, support));
}

std::string render_body_table(const models::BodyModel& body, const std::optional<TaskState>& state,
                              models::BodySupport support) {
  const models::Anthropometry& a = body.anthropometry();
  std::string out = program_version_line() + "\n\n";
  out += fmt::format(
      "Body: stature {:.3f} m, mass {:.2f} kg (Ma et al. Tables 1-3; world X forward, Y left, Z up; g = {} "
      "m/s^2 "
      "along -Z)\n\n",
      a.stature_m, a.mass_kg, models::kGravity_m_s2);
  out += "Segments (centre of mass and inertia about it in world axes at the reference posture)\n";
  out += fmt::format("{:<16} {:<9} {:>9} {:>9}  {:>26}  {:>30}  {}\n", "segment", "shape", "length_m",
                     "mass_kg", "com_m (x, y, z)", "inertia_kg_m2 (xx, yy, zz)", "joint");
  for (const models::Segment& s : body.segments()) {
    const Eigen::Vector3d& c = s.com_reference_m;
    const Eigen::Matrix3d& i = s.inertia_com_reference_kg_m2;
    out += fmt::format(
        "{:<16} {:<9} {:>9.4f} {:>9.3f}  {:>8.4f} {:>8.4f} {:>8.4f}  {:>10.3e} {:>9.3e} {:>9.3e}  {}\n",
        s.name, shape_name(s.shape), s.length_m, s.mass_kg, shown(c.x()), shown(c.y()), shown(c.z()), i(0, 0),
        i(1, 1), i(2, 2), models::joint_name(s.joint));
  }
  out += "\nJoints (modified DH, Khalil-Kleinfinger; lengths in m, angles in rad)\n";
  out += fmt::format("{:>2} {:<26} {:<24} {:>2} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7}  {:>14}\n", "j", "name",
                     "parent", "u", "gamma", "b", "alpha", "d", "r", "q_ini", "limits_deg");
  const auto& rows = models::joint_table();
  for (int j = 0; j < models::kJointCount; ++j) {
    const auto& row = rows[j];
    const double h = a.stature_m;
    out += fmt::format(
        "{:>2} {:<26} {:<24} {:>2} {:>7.4f} {:>7.4f} {:>7.4f} {:>7.4f} {:>7.4f} {:>7.4f}  [{:.0f}, {:.0f}]\n",
        j + 1, row.name, parent_name(row.parent), row.u, row.gamma_rad, row.b_per_h * h, row.alpha_rad,
        row.d_per_h * h, row.r_per_h * h, row.q_ini_rad, row.lower_deg, row.upper_deg);
  }
  if (state) {
    const models::JointVector torque = anatomical_joint_torques(body, *state, support);
    out += "\nJoint torques (anatomical sense: positive acts toward positive angles)\n";
    if (support == models::BodySupport::standing)
      out += "Support: standing (the feet carry the body and the loads, models/ground_reaction.hpp)\n";
    out += fmt::format("{:>2} {:<26} {:>10} {:>12}\n", "j", "name", "angle_deg", "torque_nm");
    for (int j = 0; j < models::kJointCount; ++j) {
      out += fmt::format("{:>2} {:<26} {:>10.2f} {:>12.4f}\n", j + 1, models::joint_name(j),
                         state->angle_rad(j) * kDegPerRad, shown(torque(j)));
    }
  }
  return out;
}

std::string render_body_json(const models::BodyModel& body, const std::optional<TaskState>& state,
                             models::BodySupport support) {
  const models::Anthropometry& a = body.anthropometry();
  nlohmann::ordered_json doc;
  doc["ergopop_version"] = kVersion;
  doc["ergopop_source_commit"] = kSourceCommit;
  doc["stature_m"] = a.stature_m;
  doc["mass_kg"] = a.mass_kg;
  doc["gravity_m_s2"] = models::kGravity_m_s2;
  doc["world_axes"] = "X forward, Y left, Z up; gravity along -Z";
  nlohmann::ordered_json segments = nlohmann::ordered_json::array();
  for (const models::Segment& s : body.segments()) {
    segments.push_back({{"name", s.name},
                        {"shape", shape_name(s.shape)},
                        {"joint", models::joint_name(s.joint)},
                        {"length_m", s.length_m},
                        {"mass_kg", s.mass_kg},
                        {"radius_m", s.radius_m},
                        {"width_m", s.width_m},
                        {"depth_m", s.depth_m},
                        {"com_reference_m", vector_json(s.com_reference_m)},
                        {"com_local_m", vector_json(s.com_local_m)},
                        {"inertia_com_reference_kg_m2", matrix_json(s.inertia_com_reference_kg_m2)}});
  }
  doc["segments"] = segments;
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  const auto& rows = models::joint_table();
  const std::optional<models::JointVector> torque =
      state ? std::optional(anatomical_joint_torques(body, *state, support)) : std::nullopt;
  // Absent: the paper's fixed pelvis.
  if (state && support == models::BodySupport::standing) doc["support"] = "standing";
  for (int j = 0; j < models::kJointCount; ++j) {
    const auto& row = rows[j];
    const double h = a.stature_m;
    nlohmann::ordered_json joint = {{"j", j + 1},
                                    {"name", row.name},
                                    {"parent", parent_name(row.parent)},
                                    {"u", row.u},
                                    {"sigma", row.sigma},
                                    {"gamma_rad", row.gamma_rad},
                                    {"b_m", row.b_per_h * h},
                                    {"alpha_rad", row.alpha_rad},
                                    {"d_m", row.d_per_h * h},
                                    {"r_m", row.r_per_h * h},
                                    {"q_ini_rad", row.q_ini_rad},
                                    {"anatomical_sign", row.anatomical_sign},
                                    {"lower_deg", row.lower_deg},
                                    {"upper_deg", row.upper_deg}};
    if (torque) {
      joint["angle_deg"] = degrees_as_written(state->angle_rad(j));
      joint["torque_nm"] = (*torque)(j);
    }
    joints.push_back(joint);
  }
  doc["joints"] = joints;
  return doc.dump(kJsonIndent) + "\n";
}

}  // namespace ergopop::reports
