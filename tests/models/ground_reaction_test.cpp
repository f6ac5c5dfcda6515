// Standing support (models/ground_reaction.hpp, BodySupport::standing in models/inverse_dynamics.hpp):
// the split rule's own identities, the balance of the whole body, and a stance worked by hand.
#include "models/ground_reaction.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <optional>
#include <vector>

#include "models/inverse_dynamics.hpp"
#include "tests/models/body_test_support.hpp"

namespace ergopop::models {
namespace {

using Eigen::Vector3d;

TEST(GroundReaction, SplitCarriesTheResultantAndRollMomentGoesToTheForces) {
  const Vector3d right{0.05, -0.09, -0.9};
  const Vector3d left{0.02, 0.08, -0.92};
  const Vector3d force{12.0, -3.0, 700.0};
  const Vector3d moment{25.0, -40.0, 3.0};
  const GroundReaction r = split_ground_reaction(force, moment, right, left);
  // Force and moment (about the world origin) add up to the resultant.
  EXPECT_NEAR((r.right.force_n + r.left.force_n - force).norm(), 0.0, 1e-12);
  const Vector3d total_moment =
      right.cross(r.right.force_n) + r.right.couple_nm + left.cross(r.left.force_n) + r.left.couple_nm;
  EXPECT_NEAR((total_moment - moment).norm(), 0.0, 1e-11);
  // Horizontal force halved; couples in proportion to the vertical forces and without a component across
  // the line of the feet.
  EXPECT_NEAR(r.right.force_n.x(), 6.0, 1e-12);
  EXPECT_NEAR(r.left.force_n.y(), -1.5, 1e-12);
  const Vector3d n = (right - left).cross(Vector3d::UnitZ());
  EXPECT_NEAR(r.right.couple_nm.dot(n), 0.0, 1e-12);
  EXPECT_NEAR((r.right.couple_nm * r.left.force_n.z() - r.left.couple_nm * r.right.force_n.z()).norm(), 0.0,
              1e-9);
  EXPECT_GT(std::abs(r.right.force_n.z() - r.left.force_n.z()), 100.0);
}

TEST(GroundReaction, VerticalLoadIsSplitByTheLeverRule) {
  // A 600 N weight at y = 0.03 between feet at y = -0.1 (right) and y = +0.1 (left): by the lever rule the
  // right foot carries (0.1 - 0.03) / 0.2 = 35 % = 210 N, the left 390 N.
  const Vector3d weight_point{0.04, 0.03, 0.0};
  const Vector3d force{0.0, 0.0, 600.0};  // what the ground must supply
  const Vector3d moment = weight_point.cross(force);
  const GroundReaction r = split_ground_reaction(force, moment, {0.0, -0.1, -0.9}, {0.0, 0.1, -0.9});
  EXPECT_NEAR(r.right.force_n.z(), 210.0, 1e-9);
  EXPECT_NEAR(r.left.force_n.z(), 390.0, 1e-9);
}

// An asymmetric stance worked by hand: 872 N of body weight at x̄ = 3 cm ahead of the feet's line and
// y = −0.07339 m between feet centred at y = −0.1 (right) and +0.1 (left). Lever rule: the right foot carries
// 872·(0.1 + 0.07339)/0.2 = 755.9804 N, the left 116.0196 N; the pitch moment about the feet's line is
// 872·0.03 = 26.16 N·m. Shared as the vertical force (s = 755.9804/872), the right foot's couple is 22.68 N·m
// and the left's 3.48 N·m: both centres of pressure 3 cm ahead of their foot's centre, under the centre of
// mass. Halving it put the left one 13.08/116 = 11.28 cm ahead of its centre (the right one 1.7 cm).
TEST(GroundReaction, CouplesAreSharedAsTheVerticalForceIs) {
  const Vector3d com{0.03, -0.07339, 0.0};
  const Vector3d right{0.0, -0.1, -0.9};
  const Vector3d left{0.0, 0.1, -0.9};
  const Vector3d force{0.0, 0.0, 872.0};
  const Vector3d moment = com.cross(force);
  const GroundReaction r = split_ground_reaction(force, moment, right, left);
  EXPECT_NEAR(r.right.force_n.z(), 755.9804, 1e-9);
  EXPECT_NEAR(r.left.force_n.z(), 116.0196, 1e-9);
  EXPECT_NEAR(std::abs(r.right.couple_nm.y()), 0.86695 * 26.16, 1e-9);  // s = (−0.07339 − 0.1)/(−0.2)
  EXPECT_NEAR(std::abs(r.left.couple_nm.y()), 0.13305 * 26.16, 1e-9);
  for (const FootReaction* foot : {&r.right, &r.left}) {
    const Vector3d cop = centre_of_pressure(*foot);
    EXPECT_NEAR(cop.x(), 0.03, 1e-12);
    EXPECT_NEAR(cop.y(), foot->contact_world_m.y(), 1e-12);
  }
  // A fixed share (the bases' route): halves put the left centre of pressure 11.28 cm ahead of its centre.
  const GroundReaction halves = split_ground_reaction(force, moment, right, left, 0.5);
  EXPECT_NEAR(centre_of_pressure(halves.left).x(), 13.08 / 116.0196, 1e-9);
  // The share itself: F_Rz / F_z, not clamped; half when there is no vertical force.
  EXPECT_NEAR(vertical_share_right(755.9804, 872.0), 0.86695, 1e-12);
  EXPECT_EQ(vertical_share_right(-10.0, 100.0), -0.1);
  EXPECT_EQ(vertical_share_right(3.0, 0.0), 0.5);
}

// The issue's stance: 872 N (H = 1.75 m, M = 872/9.81 kg), 756 N on the right foot and 116 N on the left,
// the whole body's centre of pressure 6.4 cm ahead of the ankles. It is realised here as the upright body
// (every anatomical angle 0: ankles at x = 0, y = ±0.0875 m; each foot's contact point, its centre, 0.076 H =
// 13.3 cm ahead of its ankle) with a pure moment on the neck standing for the lean: (56, 52.19, 0) N·m,
// chosen to give those forces. The left foot alone below its ankle is in balance, so its ankle's torque
// (anatomical, dorsiflexion positive) is, by hand,
//   τ = −F_Lz·(x_CoP − x_ankle) + m_foot·g·0.076 H,   m_foot = 0.157·0.089·M (segment table).
// The former rule of halving the couples put the left centre of pressure 12.8 cm behind its ankle (off the
// foot, behind the heel) and that ankle's torque at +16.5 N·m (the issue: +16.2); sharing them as the
// vertical force keeps it 6.4 cm ahead of the ankle and gives −5.75 N·m (the issue: about −6.0; the issue's
// body is not this one to the millimetre). The left knee and hip move by the same amount (the issue: 22 N·m).
TEST(StandingSupport, TheIssuesStanceKeepsTheLightFootsCentreOfPressureOnIt) {
  const double h = 1.75;
  const double m = 872.0 / 9.81;
  const BodyModel body = BodyModel::build({h, m});
  const std::vector<LoadSpec> specs{{"neck", Vector3d::Zero(), {56.0, 52.19, 0.0}}};
  const std::vector<ExternalWrench> loads = resolve_loads(body, specs);
  const JointVector zero = JointVector::Zero();
  const JointVector q = q_from_anatomical(zero);
  const int ankle = joint_index("left_ankle_dorsiflexion");
  const double foot_moment_nm = 0.157 * 0.089 * m * 9.81 * 0.076 * h;
  struct Result {
    double cop_from_ankle_m, ankle_nm, knee_nm, hip_nm;
  };
  const auto stance = [&](std::optional<double> share) {
    InverseDynamicsWorkspace ws(body);
    const JointVector tau = anatomical_torque(
        inverse_dynamics(body, q, zero, zero, loads, ws, kGravityWorld, BodySupport::standing, share));
    const FootReaction& foot = ws.ground_reaction().left;
    EXPECT_NEAR(ws.ground_reaction().right.force_n.z(), 756.0, 1e-9);
    EXPECT_NEAR(foot.force_n.z(), 116.0, 1e-9);
    const double cop_from_ankle = centre_of_pressure(foot).x() - ws.origin_world(ankle).x();
    EXPECT_NEAR(tau(ankle), -foot.force_n.z() * cop_from_ankle + foot_moment_nm,
                1e-9);  // the hand calculation
    return Result{cop_from_ankle, tau(ankle), tau(joint_index("left_knee_flexion")),
                  tau(joint_index("left_hip_flexion"))};
  };
  const Result shared = stance(std::nullopt);
  const Result halves = stance(0.5);
  EXPECT_NEAR(halves.cop_from_ankle_m, -0.128, 5e-4);
  EXPECT_NEAR(halves.ankle_nm, 16.2, 0.4);
  EXPECT_NEAR(shared.ankle_nm, -6.0, 0.4);
  EXPECT_GE(shared.cop_from_ankle_m, 0.0);        // on the foot: between the heel (the ankle) ...
  EXPECT_LE(shared.cop_from_ankle_m, 0.152 * h);  // ... and the toe
  EXPECT_NEAR(shared.knee_nm - halves.knee_nm, -(shared.ankle_nm - halves.ankle_nm), 1e-9);
  EXPECT_NEAR(shared.hip_nm - halves.hip_nm, shared.ankle_nm - halves.ankle_nm, 1e-9);
}

// Large one-sided external loads (up to 300 N in the right hand, with the body leaning and the trunk flexed):
// each foot's centre of pressure stays on its foot and both lie the same distance ahead of their contact
// point, where sharing the couples by the body's own weight (the former rule: the share of the unloaded
// stance) put the lightly loaded foot's off its toe; the body balances to 1e-10 of its weight.
TEST(StandingSupport, LargeOneSidedLoadsKeepEveryCentreOfPressureOnItsFoot) {
  const double h = 1.75;
  const BodyModel body = BodyModel::build({h, 70.0});
  const JointVector zero = JointVector::Zero();
  struct Stance {
    double lean_deg, trunk_deg, shoulder_deg;
    Vector3d hand_force_n;
    bool former_rule_off_the_foot;
  };
  for (const Stance& c : {Stance{0.0, 20.0, 60.0, {0.0, 0.0, -250.0}, false},
                          Stance{10.0, 10.0, 90.0, {0.0, 0.0, -300.0}, true},
                          Stance{-8.0, 25.0, 45.0, {40.0, 0.0, -200.0}, false}}) {
    JointVector angle = JointVector::Zero();
    angle(joint_index("lumbar_lateral_bending")) = c.lean_deg * testing::kRadPerDeg;
    angle(joint_index("thoracic_flexion")) = c.trunk_deg * testing::kRadPerDeg;
    angle(joint_index("right_shoulder_flexion")) = c.shoulder_deg * testing::kRadPerDeg;
    const JointVector q = q_from_anatomical(angle);
    const std::vector<LoadSpec> specs{{"right_hand", c.hand_force_n, Vector3d::Zero()}};
    const std::vector<ExternalWrench> loads = resolve_loads(body, specs);
    InverseDynamicsWorkspace unloaded(body);
    inverse_dynamics(body, q, zero, zero, {}, unloaded, kGravityWorld, BodySupport::standing);
    const double weight_share = vertical_share_right(
        unloaded.ground_reaction().right.force_n.z(),
        unloaded.ground_reaction().right.force_n.z() + unloaded.ground_reaction().left.force_n.z());
    InverseDynamicsWorkspace ws(body);
    inverse_dynamics(body, q, zero, zero, loads, ws, kGravityWorld, BodySupport::standing);
    const GroundReaction& r = ws.ground_reaction();
    const double half_length = 0.5 * 0.152 * h;
    const Vector3d right_offset = centre_of_pressure(r.right) - r.right.contact_world_m;
    const Vector3d left_offset = centre_of_pressure(r.left) - r.left.contact_world_m;
    EXPECT_GT(r.left.force_n.z(), 0.0);
    EXPECT_LE(std::abs(right_offset.x()), half_length) << c.lean_deg;
    EXPECT_LE(std::abs(left_offset.x()), half_length) << c.lean_deg;
    EXPECT_NEAR((right_offset - left_offset).norm(), 0.0, 1e-12);
    InverseDynamicsWorkspace former(body);
    inverse_dynamics(body, q, zero, zero, loads, former, kGravityWorld, BodySupport::standing, weight_share);
    const double former_left =
        (centre_of_pressure(former.ground_reaction().left) - former.ground_reaction().left.contact_world_m)
            .x();
    EXPECT_EQ(std::abs(former_left) > half_length, c.former_rule_off_the_foot) << c.lean_deg;
    // Whole body: weights, the load and the ground reactions balance about the origin.
    const FramePoses poses = forward_kinematics(body, q);
    Vector3d force = Vector3d::Zero();
    Vector3d moment = Vector3d::Zero();
    for (const Segment& s : body.segments()) {
      const Vector3d at = world_position(poses, testing::segment_com(body, s));
      force += s.mass_kg * kGravityWorld;
      moment += at.cross(s.mass_kg * kGravityWorld);
    }
    for (const ExternalWrench& load : loads) {
      force += load.force_world_n;
      moment += world_position(poses, load.point).cross(load.force_world_n);
    }
    for (const FootReaction* foot : {&r.right, &r.left}) {
      force += foot->force_n;
      moment += foot->contact_world_m.cross(foot->force_n) + foot->couple_nm;
    }
    const double weight = body.total_mass_kg() * kGravity_m_s2;
    EXPECT_NEAR(force.norm(), 0.0, 1e-10 * weight);
    EXPECT_NEAR(moment.norm(), 0.0, 1e-10 * weight);
  }
}

// Asymmetric stances of the whole body (leaning over the right leg, trunk flexed forward, an arm out), no
// external load: each foot's centre of pressure lies on its foot, 0.152 H long and 0.055 H wide (Drillis &
// Contini's fractions, docs/sources.md), centred on its contact point; both lie the same distance ahead as
// the whole body's centre of mass; the body balances (force and moment) to 1e-10 of its weight.
TEST(StandingSupport, AsymmetricStancesKeepEachCentreOfPressureOnItsFoot) {
  const double h = 1.75;
  const BodyModel body = BodyModel::build({h, 89.0});
  for (const double lean_deg : {-25.0, 12.0, 25.0}) {
    JointVector angle = JointVector::Zero();
    angle(joint_index("lumbar_lateral_bending")) = lean_deg * testing::kRadPerDeg;
    angle(joint_index("thoracic_flexion")) = 15.0 * testing::kRadPerDeg;
    angle(joint_index("right_shoulder_abduction")) = 80.0 * testing::kRadPerDeg;
    angle(joint_index("right_hip_abduction")) = 8.0 * testing::kRadPerDeg;
    const JointVector q = q_from_anatomical(angle);
    InverseDynamicsWorkspace ws(body);
    const JointVector zero = JointVector::Zero();
    inverse_dynamics(body, q, zero, zero, {}, ws, kGravityWorld, BodySupport::standing);
    const GroundReaction& r = ws.ground_reaction();
    const double weight = body.total_mass_kg() * kGravity_m_s2;
    EXPECT_NEAR(r.right.force_n.z() + r.left.force_n.z(), weight, 1e-9 * weight);
    EXPECT_GT(std::abs(r.right.force_n.z() - r.left.force_n.z()), 0.1 * weight) << lean_deg;  // asymmetric
    const Vector3d cop_right = centre_of_pressure(r.right);
    const Vector3d cop_left = centre_of_pressure(r.left);
    for (const FootReaction* foot : {&r.right, &r.left}) {
      const Vector3d offset = centre_of_pressure(*foot) - foot->contact_world_m;
      EXPECT_LE(std::abs(offset.x()), 0.5 * 0.152 * h) << lean_deg;
      EXPECT_LE(std::abs(offset.y()), 0.5 * 0.055 * h) << lean_deg;
    }
    EXPECT_NEAR((cop_right - r.right.contact_world_m).x(), (cop_left - r.left.contact_world_m).x(), 1e-12);
    // Whole body: weights and ground reactions balance about the origin.
    const FramePoses poses = forward_kinematics(body, q);
    Vector3d force = Vector3d::Zero();
    Vector3d moment = Vector3d::Zero();
    for (const Segment& s : body.segments()) {
      const Vector3d at = world_position(poses, testing::segment_com(body, s));
      force += s.mass_kg * kGravityWorld;
      moment += at.cross(s.mass_kg * kGravityWorld);
    }
    for (const FootReaction* foot : {&r.right, &r.left}) {
      force += foot->force_n;
      moment += foot->contact_world_m.cross(foot->force_n) + foot->couple_nm;
    }
    EXPECT_NEAR(force.norm(), 0.0, 1e-10 * weight);
    EXPECT_NEAR(moment.norm(), 0.0, 1e-10 * weight);
  }
}

// Whole-body balance: gravity of every segment, the loads and both ground reactions sum to zero, force and
// moment, about two different points (a static posture, so no momentum changes).
TEST(StandingSupport, WholeBodyBalances) {
  std::mt19937 rng(7);
  const BodyModel body = BodyModel::build({1.72, 81.0});
  const std::vector<LoadSpec> specs{{"right_hand", {-30.0, 8.0, -49.0}, Vector3d::Zero()},
                                    {"left_hand", Vector3d::Zero(), {1.5, -2.0, 0.7}},
                                    {"left_elbow", {0.0, 12.0, -5.0}, Vector3d::Zero()}};
  const std::vector<ExternalWrench> loads = resolve_loads(body, specs);
  for (int trial = 0; trial < 4; ++trial) {
    const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
    InverseDynamicsWorkspace ws(body);
    const JointVector zero = JointVector::Zero();
    const JointVector tau =
        inverse_dynamics(body, q, zero, zero, loads, ws, kGravityWorld, BodySupport::standing);
    const FramePoses poses = forward_kinematics(body, q);
    for (const Vector3d& about : {Vector3d{0.0, 0.0, 0.0}, Vector3d{0.3, -0.7, 1.1}}) {
      Vector3d force = Vector3d::Zero();
      Vector3d moment = Vector3d::Zero();
      const auto add = [&](const Vector3d& at, const Vector3d& f, const Vector3d& couple) {
        force += f;
        moment += (at - about).cross(f) + couple;
      };
      double weight = 0.0;
      for (const Segment& s : body.segments()) {
        add(world_position(poses, testing::segment_com(body, s)), s.mass_kg * kGravityWorld,
            Vector3d::Zero());
        weight += s.mass_kg * kGravity_m_s2;
      }
      for (const ExternalWrench& load : loads)
        add(world_position(poses, load.point), load.force_world_n, load.moment_world_nm);
      for (const FootReaction* foot : {&ws.ground_reaction().right, &ws.ground_reaction().left})
        add(foot->contact_world_m, foot->force_n, foot->couple_nm);
      EXPECT_NEAR(force.norm(), 0.0, 1e-10 * weight);
      EXPECT_NEAR(moment.norm(), 0.0, 1e-10 * weight);
    }
    // Nothing is left for the world at the pelvis: the root joint carries no torque.
    EXPECT_NEAR(tau(0), 0.0, 1e-10 * body.total_mass_kg());
  }
}

// Quiet upright stance (every anatomical angle 0, legs vertical, feet forward) holding a 10 kg box in front,
// 5 kg at each hand's centre, both elbows flexed 90° (upper arms hanging, forearms and hands horizontal
// forward). H = 1.75 m, M = 70 kg, segment table (models/segment_table.hpp): forearm 0.146 H = 0.2555 m,
// hand 0.108 H = 0.189 m; each arm 5.1 % of M, forearm 33.3 % and hand 11.8 % of it: m_fa = 1.18881 kg,
// m_h = 0.42126 kg. Everything but the forearms, hands, box and feet lies on the vertical line through the
// hips, knees and ankles (x = 0). By symmetry each foot carries half the weight W and half the pitch moment
// W·x̄ about the ankle line, x̄ the centre of mass: the moment each ankle must hold is ½ W x̄ less its own
// foot's weight moment, and ½ W x̄ = g [m_fa L_fa/2 + (m_h + 5)(L_fa + L_h/2)] + g m_foot L_foot/2, so
//   |τ_ankle| = g [m_fa L_fa/2 + (m_h + 5)(L_fa + L_h/2)]
//             = 9.81 × [1.18881 × 0.12775 + 5.42126 × 0.35] = 9.81 × 2.049311 = 20.1037 N·m,
// the moment of one arm with its half box about the ankle. The knee and the hip hold the same moment (the
// shank and thigh are on the line; the leg below the hip adds only the foot, which cancels again).
// The box in front tips the body forward: plantarflexors at the ankle, hip extensors; the ground reaction
// passes in front of the straight knee, which must hold it with a flexor moment.
TEST(StandingSupport, UprightStanceWithABoxMatchesTheHandCalculation) {
  const double h = 1.75;
  const double m = 70.0;
  const double l_fa = 0.146 * h;
  const double l_h = 0.108 * h;
  const double m_fa = m * 0.051 * 0.333;
  const double m_h = m * 0.051 * 0.118;
  const double box_half_kg = 5.0;
  const double expected = 9.81 * (m_fa * l_fa / 2.0 + (m_h + box_half_kg) * (l_fa + l_h / 2.0));
  EXPECT_NEAR(expected, 20.1037, 5e-4);

  JointVector angle = JointVector::Zero();
  angle(joint_index("right_elbow_flexion")) = 90.0 * testing::kRadPerDeg;
  angle(joint_index("left_elbow_flexion")) = 90.0 * testing::kRadPerDeg;
  const BodyModel body = BodyModel::build({h, m});
  const Vector3d box_half{0.0, 0.0, -box_half_kg * 9.81};
  const std::vector<LoadSpec> specs{{"right_hand", box_half, Vector3d::Zero()},
                                    {"left_hand", box_half, Vector3d::Zero()}};
  const std::vector<ExternalWrench> loads = resolve_loads(body, specs);
  InverseDynamicsWorkspace ws(body);
  const JointVector zero = JointVector::Zero();
  const JointVector tau = anatomical_torque(inverse_dynamics(
      body, q_from_anatomical(angle), zero, zero, loads, ws, kGravityWorld, BodySupport::standing));
  for (const char* side : {"right_", "left_"}) {
    const std::string s(side);
    EXPECT_NEAR(tau(joint_index(s + "ankle_dorsiflexion")), -expected, 1e-9) << s;  // plantarflexor
    EXPECT_NEAR(tau(joint_index(s + "knee_flexion")), expected, 1e-9) << s;         // flexor
    EXPECT_NEAR(tau(joint_index(s + "hip_flexion")), -expected, 1e-9) << s;         // extensor
  }
  // Each foot carries half the weight of body and box.
  const double weight = (m + 2.0 * box_half_kg) * 9.81;
  EXPECT_NEAR(ws.ground_reaction().right.force_n.z(), weight / 2.0, 1e-9);
  EXPECT_NEAR(ws.ground_reaction().left.force_n.z(), weight / 2.0, 1e-9);
}

}  // namespace
}  // namespace ergopop::models
