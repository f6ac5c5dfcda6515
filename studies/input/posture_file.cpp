#include "studies/input/posture_file.hpp"

#include <algorithm>
#include <array>
#include <numbers>

#include "motion/input_limits.hpp"
#include "studies/input/task_state_yaml.hpp"
#include "studies/input/yaml_input.hpp"

namespace ergopop::studies {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr std::size_t kVectorSize = 3;
// Plausibility bounds of an external load, per world component: the motion files' (motion/input_limits.hpp).
using motion::kMaxForceComponent_n;
using motion::kMaxMomentComponent_nm;

// A map of joint name -> degrees into `out` (radians); `limited` checks each joint's range of motion.
void read_joint_map(const YamlInput& in, const YAML::Node& map, std::string_view what, bool limited,
                    models::JointVector& out) {
  if (!map.IsMap()) in.fail(map, std::string(what) + " must be a map of joint name to degrees");
  const auto& table = models::joint_table();
  std::array<bool, models::kJointCount> seen{};
  for (const auto& entry : map) {
    const std::string name = in.text(entry.first, "joint name");
    int j = 0;
    try {
      j = models::joint_index(name);
    } catch (const std::invalid_argument& e) {
      in.fail(entry.first, e.what());
    }
    if (seen[j]) in.fail(entry.first, std::string(what) + " names joint '" + name + "' twice");
    seen[j] = true;
    const std::string label = std::string(what) + "." + name;
    const double deg = limited ? in.number_in(entry.second, label, table[j].lower_deg, table[j].upper_deg)
                               : in.number(entry.second, label);
    out(j) = deg * kRadPerDeg;
  }
}

Eigen::Vector3d read_vector(const YamlInput& in, const YAML::Node& node, std::string_view what,
                            double limit) {
  if (!node.IsSequence() || node.size() != kVectorSize) {
    in.fail(node, std::string(what) + " must be a list of 3 numbers [x, y, z] in world axes");
  }
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < kVectorSize; ++i)
    v(static_cast<Eigen::Index>(i)) = in.number_in(node[i], what, -limit, limit);
  return v;
}

LoadSpec read_load(const YamlInput& in, const YAML::Node& node) {
  in.require_map(node, "load", {"point", "force_n", "moment_nm"});
  LoadSpec load;
  const YAML::Node point = in.required(node, "point");
  load.point = in.text(point, "load point");
  const std::vector<std::string> names = models::body_point_names();
  if (std::find(names.begin(), names.end(), load.point) == names.end()) {
    std::string valid;
    for (const std::string& name : names) valid += (valid.empty() ? "" : ", ") + name;
    in.fail(point, "unknown body point '" + load.point + "'; expected one of: " + valid);
  }
  load.force_world_n =
      read_vector(in, in.required(node, "force_n"), "force_n (a load on a person)", kMaxForceComponent_n);
  if (node["moment_nm"])
    load.moment_world_nm =
        read_vector(in, node["moment_nm"], "moment_nm (a load on a person)", kMaxMomentComponent_nm);
  return load;
}

}  // namespace

TaskState parse_task_state(const YAML::Node& node, const std::string& file_name) {
  const YamlInput in(file_name);
  in.require_map(node, "posture", {"posture_deg", "velocity_deg_s", "acceleration_deg_s2", "loads"});
  TaskState state;
  if (node["posture_deg"]) read_joint_map(in, node["posture_deg"], "posture_deg", true, state.angle_rad);
  if (node["velocity_deg_s"])
    read_joint_map(in, node["velocity_deg_s"], "velocity_deg_s", false, state.velocity_rad_s);
  if (node["acceleration_deg_s2"]) {
    read_joint_map(in, node["acceleration_deg_s2"], "acceleration_deg_s2", false, state.acceleration_rad_s2);
  }
  if (const YAML::Node loads = node["loads"]) {
    if (!loads.IsSequence()) in.fail(loads, "loads must be a list of {point, force_n, moment_nm}");
    for (const auto& load : loads) state.loads.push_back(read_load(in, load));
  }
  return state;
}

TaskState load_task_state_file(const std::string& path) {
  return parse_task_state(load_yaml_file(path), path);
}

}  // namespace ergopop::studies
