#pragma once
// Renders the scaled body of `ergopop body`: per segment its length, mass, centre of mass and inertia; per
// joint its name, parent and MDH row; and, given a state, the 28 joint torques. Each function returns the
// whole text, so that nothing is printed before everything has been computed.
#include <optional>
#include <string>

#include "models/body_model.hpp"
#include "models/body_support.hpp"
#include "studies/input/posture_file.hpp"

namespace ergopop::reports {

// Joint torques of `state` on `body` in the anatomical sense (positive = the muscles act toward positive
// anatomical angles, e.g. a flexion moment), N·m, Table 1 order.
// `support`: what carries the body (models/body_support.hpp); the default is the paper's fixed pelvis.
models::JointVector anatomical_joint_torques(const models::BodyModel& body, const studies::TaskState& state,
                                             models::BodySupport support = models::BodySupport::pelvis);

// With a state and BodySupport::standing the torque section says so (JSON: "support": "standing").
std::string render_body_table(const models::BodyModel& body, const std::optional<studies::TaskState>& state,
                              models::BodySupport support = models::BodySupport::pelvis);
// JSON keys carry units (length_m, mass_kg, torque_nm, ...); joints are listed in Table 1 order.
std::string render_body_json(const models::BodyModel& body, const std::optional<studies::TaskState>& state,
                             models::BodySupport support = models::BodySupport::pelvis);

}  // namespace ergopop::reports
