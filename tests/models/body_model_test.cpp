// The body scaled to a person: Table 2 and 3 numbers, and scaling that moves lengths, masses, centres of
// mass and inertias together.
#include "models/body_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "models/body_point.hpp"

namespace ergopop::models {
namespace {

TEST(BodyModel, SegmentMassesFollowChaffinTable3AndSumToBodyMass) {
  const double m = 78.0;
  const BodyModel body = BodyModel::build({1.755, m});
  EXPECT_NEAR(body.total_mass_kg(), m, 1e-12);
  // Table 3, group % × individual %: head 8.4 × 73.8, thorax 50 × 43.8, upper arm 5.1 × 54.9,
  // hand 5.1 × 11.8, thigh 15.7 × 63.7, foot 15.7 × 8.9.
  EXPECT_NEAR(body.segment("head").mass_kg, 0.084 * 0.738 * m, 1e-12);
  EXPECT_NEAR(body.segment("thorax").mass_kg, 0.50 * 0.438 * m, 1e-12);
  EXPECT_NEAR(body.segment("right_upper_arm").mass_kg, 0.051 * 0.549 * m, 1e-12);
  EXPECT_NEAR(body.segment("left_hand").mass_kg, 0.051 * 0.118 * m, 1e-12);
  EXPECT_NEAR(body.segment("left_thigh").mass_kg, 0.157 * 0.637 * m, 1e-12);
  EXPECT_NEAR(body.segment("right_foot").mass_kg, 0.157 * 0.089 * m, 1e-12);
}

TEST(BodyModel, SegmentLengthsFollowTable2) {
  const double h = 1.80;
  const BodyModel body = BodyModel::build({h, 80.0});
  EXPECT_NEAR(body.segment("right_upper_arm").length_m, 0.186 * h, 1e-12);
  EXPECT_NEAR(body.segment("left_forearm").length_m, 0.146 * h, 1e-12);
  EXPECT_NEAR(body.segment("right_hand").length_m, 0.108 * h, 1e-12);
  EXPECT_NEAR(body.segment("left_thigh").length_m, 0.245 * h, 1e-12);
  EXPECT_NEAR(body.segment("right_shank").length_m, 0.246 * h, 1e-12);
  EXPECT_NEAR(body.segment("thorax").length_m, 0.198 * h, 1e-12);
  EXPECT_NEAR(body.segment("thorax").width_m, 0.204 * h, 1e-12);
  // Uniform shapes: the forearm's centre of mass is halfway down, 0.146H/2 below the elbow at 0.102H
  // (shoulder 0.288H above the root, minus the upper arm 0.186H).
  EXPECT_NEAR(body.segment("right_forearm").com_reference_m.z(), (0.102 - 0.073) * h, 1e-12);
}

TEST(BodyModel, ShapesGiveUniformDensityInertias) {
  const BodyModel body = BodyModel::build({1.75, 75.0});
  // Cylinder radius from its mass, length and Dempster's density (1070 kg/m³ for the upper arm).
  const Segment& arm = body.segment("left_upper_arm");
  EXPECT_NEAR(arm.mass_kg, 1070.0 * std::numbers::pi * arm.radius_m * arm.radius_m * arm.length_m, 1e-12);
  // Hanging vertically: I_xx = m (3r² + L²)/12 about a horizontal axis, m r²/2 about the vertical.
  EXPECT_NEAR(arm.inertia_com_reference_kg_m2(0, 0),
              arm.mass_kg * (3 * arm.radius_m * arm.radius_m + arm.length_m * arm.length_m) / 12.0, 1e-12);
  EXPECT_NEAR(arm.inertia_com_reference_kg_m2(2, 2), arm.mass_kg * arm.radius_m * arm.radius_m / 2.0, 1e-12);
  // Head: a ball of diameter 0.130H, I = 2/5 m r².
  const Segment& head = body.segment("head");
  EXPECT_NEAR(head.radius_m, 0.065 * 1.75, 1e-12);
  EXPECT_NEAR(head.inertia_com_reference_kg_m2(1, 1), 0.4 * head.mass_kg * head.radius_m * head.radius_m,
              1e-12);
}

TEST(BodyModel, ScalingChangesLengthsMassesComsAndInertiasTogether) {
  // Scaling H by s and M by k, predicted from the shapes: lengths and centres of mass by s, masses by k; a
  // cylinder's radius² by k/s (fixed density), so its transverse inertia m(3r² + L²)/12 becomes
  // k m (3 r² k/s + L² s²)/12; a torso cuboid's depth m/(ρ h w) by k/s²; the head ball (diameter ∝ H) by k
  // s².
  const double s = 1.2, k = 1.5;
  const BodyModel a = BodyModel::build({1.6, 60.0});
  const BodyModel b = BodyModel::build({1.6 * s, 60.0 * k});
  for (int i = 0; i < kSegmentCount; ++i) {
    const Segment& sa = a.segments()[i];
    const Segment& sb = b.segments()[i];
    EXPECT_NEAR(sb.length_m, s * sa.length_m, 1e-12) << sa.name;
    EXPECT_NEAR(sb.mass_kg, k * sa.mass_kg, 1e-12) << sa.name;
    EXPECT_LT((sb.com_reference_m - s * sa.com_reference_m).norm(), 1e-12) << sa.name;
    EXPECT_LT((sb.com_local_m - s * sa.com_local_m).norm(), 1e-12) << sa.name;
    if (sa.shape == SegmentShape::cylinder) {
      const double r2 = sa.radius_m * sa.radius_m, l2 = sa.length_m * sa.length_m;
      const double transverse_b = k * sa.mass_kg * (3 * r2 * k / s + l2 * s * s) / 12.0;
      // At the reference posture each cylinder's axis is a world axis: the diagonal holds its principal
      // moments.
      const auto& dir = segment_table()[i].direction;
      const int along = dir[0] != 0.0 ? 0 : (dir[1] != 0.0 ? 1 : 2);
      const int across = (along + 1) % 3;
      EXPECT_NEAR(sb.inertia_com_reference_kg_m2(across, across), transverse_b, 1e-12) << sa.name;
      EXPECT_NEAR(sb.inertia_com_reference_kg_m2(along, along), k * sa.mass_kg * r2 * k / s / 2.0, 1e-12)
          << sa.name;
    }
    if (sa.shape == SegmentShape::cuboid) {
      EXPECT_NEAR(sb.depth_m, sa.depth_m * k / (s * s), 1e-12) << sa.name;
    }
  }
  EXPECT_NEAR(b.segment("head").inertia_com_reference_kg_m2(0, 0),
              k * s * s * a.segment("head").inertia_com_reference_kg_m2(0, 0), 1e-12);
}

TEST(BodyModel, RejectsNonPositiveOrNonFiniteAnthropometry) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(BodyModel::build({1.75, -70.0}), std::invalid_argument);
  EXPECT_THROW(BodyModel::build({0.0, 70.0}), std::invalid_argument);
  EXPECT_THROW(BodyModel::build({nan, 70.0}), std::invalid_argument);
  EXPECT_THROW(BodyModel::build({1.75, inf}), std::invalid_argument);
  try {
    (void)BodyModel::build({1.75, -70.0});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass"), std::string::npos);
  }
}

TEST(BodyPoint, NamesResolveAndUnknownNamesListTheValidOnes) {
  const BodyModel body = BodyModel::build({1.75, 75.0});
  const BodyPoint hand = body_point(body, "right_hand");
  EXPECT_EQ(hand.frame, joint_index("right_forearm_pronation"));
  EXPECT_LT((hand.position - body.segment("right_hand").com_local_m).norm(), 1e-15);
  EXPECT_EQ(body_point(body, "left_elbow").frame, joint_index("left_elbow_flexion"));
  try {
    (void)body_point(body, "right_paw");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("right_wrist"), std::string::npos);
  }
}

}  // namespace
}  // namespace ergopop::models
