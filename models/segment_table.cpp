#include "models/segment_table.hpp"

namespace ergopop::models {
namespace {

constexpr std::array<double, 3> kUp{0.0, 0.0, 1.0};
constexpr std::array<double, 3> kDown{0.0, 0.0, -1.0};
constexpr std::array<double, 3> kForward{1.0, 0.0, 0.0};
constexpr double kNoWidth = 0.0;
constexpr double kNoDensity = 0.0;  // the head's density follows from its mass and diameter

// Attachment choices [choice]: each segment rides on the last joint that moves it. The pelvis moves with
// joint 1 only (the legs hang from frame 1 in Table 1); the lumbar block with the pelvis-level trunk
// joints (frame 3); the thorax with frame 5; neck and head with the last neck joint. The forearm hangs
// from the elbow flexion frame and the hand from the pronation frame (the hand turns with the forearm
// bones; the paper's model has no wrist joint, so the hand is rigid with it and continues the forearm's
// axis). The upper arm hangs from the shoulder's axial rotation frame, the thigh from the hip's.
// The pelvis block spans R_lb downward from the root, the lumbar block R_lb upward to the lumbar
// joints, the thorax D_ub from there to the shoulder line; the three share the shoulder width.
constexpr std::array<SegmentSpec, kSegmentCount> kSegments{{
    {"pelvis", "pelvis_rotation", kTorsoGroupPercent, kPelvisInGroupPercent, SegmentShape::cuboid,
     "pelvis_rotation", kDown, 0.0, kLowerBackPerH, kShoulderWidthPerH, kTorsoDensity},
    {"lumbar", "lumbar_flexion", kTorsoGroupPercent, kLumbarInGroupPercent, SegmentShape::cuboid,
     "lumbar_flexion", kUp, 0.0, kLowerBackPerH, kShoulderWidthPerH, kTorsoDensity},
    {"thorax", "thoracic_flexion", kTorsoGroupPercent, kThoraxInGroupPercent, SegmentShape::cuboid,
     "thoracic_flexion", kUp, 0.0, kTorsoLowerPerH, kShoulderWidthPerH, kTorsoDensity},
    {"neck", "neck_flexion", kHeadNeckGroupPercent, kNeckInGroupPercent, SegmentShape::cylinder,
     "neck_flexion", kUp, 0.0, kNeckPerH, kNoWidth, kNeckDensity},
    {"head", "neck_flexion", kHeadNeckGroupPercent, kHeadInGroupPercent, SegmentShape::sphere, "neck_flexion",
     kUp, kNeckPerH, kHeadPerH, kNoWidth, kNoDensity},
    {"right_upper_arm", "right_shoulder_rotation", kArmGroupPercent, kUpperArmInGroupPercent,
     SegmentShape::cylinder, "right_shoulder_flexion", kDown, 0.0, kUpperArmPerH, kNoWidth, kUpperArmDensity},
    {"right_forearm", "right_elbow_flexion", kArmGroupPercent, kForearmInGroupPercent, SegmentShape::cylinder,
     "right_elbow_flexion", kDown, 0.0, kForearmPerH, kNoWidth, kForearmDensity},
    {"right_hand", "right_forearm_pronation", kArmGroupPercent, kHandInGroupPercent, SegmentShape::cylinder,
     "right_forearm_pronation", kDown, 0.0, kHandPerH, kNoWidth, kHandDensity},
    {"left_upper_arm", "left_shoulder_rotation", kArmGroupPercent, kUpperArmInGroupPercent,
     SegmentShape::cylinder, "left_shoulder_flexion", kDown, 0.0, kUpperArmPerH, kNoWidth, kUpperArmDensity},
    {"left_forearm", "left_elbow_flexion", kArmGroupPercent, kForearmInGroupPercent, SegmentShape::cylinder,
     "left_elbow_flexion", kDown, 0.0, kForearmPerH, kNoWidth, kForearmDensity},
    {"left_hand", "left_forearm_pronation", kArmGroupPercent, kHandInGroupPercent, SegmentShape::cylinder,
     "left_forearm_pronation", kDown, 0.0, kHandPerH, kNoWidth, kHandDensity},
    {"right_thigh", "right_hip_rotation", kLegGroupPercent, kThighInGroupPercent, SegmentShape::cylinder,
     "right_hip_flexion", kDown, 0.0, kThighPerH, kNoWidth, kThighDensity},
    {"right_shank", "right_knee_flexion", kLegGroupPercent, kShankInGroupPercent, SegmentShape::cylinder,
     "right_knee_flexion", kDown, 0.0, kShankPerH, kNoWidth, kShankDensity},
    // The foot runs forward from the ankle centre [choice: the paper gives no foot geometry].
    {"right_foot", "right_ankle_dorsiflexion", kLegGroupPercent, kFootInGroupPercent, SegmentShape::cylinder,
     "right_ankle_dorsiflexion", kForward, 0.0, kFootPerH, kNoWidth, kFootDensity},
    {"left_thigh", "left_hip_rotation", kLegGroupPercent, kThighInGroupPercent, SegmentShape::cylinder,
     "left_hip_flexion", kDown, 0.0, kThighPerH, kNoWidth, kThighDensity},
    {"left_shank", "left_knee_flexion", kLegGroupPercent, kShankInGroupPercent, SegmentShape::cylinder,
     "left_knee_flexion", kDown, 0.0, kShankPerH, kNoWidth, kShankDensity},
    {"left_foot", "left_ankle_dorsiflexion", kLegGroupPercent, kFootInGroupPercent, SegmentShape::cylinder,
     "left_ankle_dorsiflexion", kForward, 0.0, kFootPerH, kNoWidth, kFootDensity},
}};

}  // namespace

const std::array<SegmentSpec, kSegmentCount>& segment_table() { return kSegments; }

}  // namespace ergopop::models
