#pragma once
// The posture of a task as a stick figure, front and side view, from the body model's forward kinematics
// (models/forward_kinematics.hpp), with the external loads drawn as arrows at their points: one <svg>.
#include <string>

#include "models/body_model.hpp"
#include "studies/input/posture_file.hpp"

namespace ergopop::reports {

// A segment's long axis in world coordinates at a posture, metres.
struct SegmentLine {
  Eigen::Vector3d start_m;
  Eigen::Vector3d end_m;
};

// Every segment of `body` (models/segment_table.hpp order) at `state`'s posture.
std::vector<SegmentLine> segment_lines(const models::BodyModel& body, const studies::TaskState& state);

// The shoulder and hip girdles that join the limbs to the trunk as the body's joints do: from the thorax's
// top to each shoulder and from the pelvis root (where the legs hang) to each hip, the shoulders and hips at
// the body model's own joint positions (forward kinematics, where each upper arm and thigh begins). Order:
// right shoulder, left shoulder, right hip, left hip.
std::vector<SegmentLine> girdle_lines(const models::BodyModel& body, const studies::TaskState& state);

// Front view (seen from in front: the worker's left on the right) and side view (seen from the worker's
// right: forward to the right), the loads as arrows (0.01 m per newton, at most 0.5 m).
std::string stick_figure_svg(const std::string& id, const models::BodyModel& body,
                             const studies::TaskState& state);

}  // namespace ergopop::reports
