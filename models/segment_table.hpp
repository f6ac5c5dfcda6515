#pragma once
// Segment dimensions and masses of the paper's body model (Ma, Chablat, Bennis et al., Tables 2 and 3),
// as fractions of stature H and of total body mass M, plus the few numbers the paper does not give.
// Every number below says where it comes from: [paper] read in the paper's tables, [lit] a published
// source named beside it, [choice] our reading where the sources are silent, with its reason.
#include <array>
#include <string_view>

namespace ergopop::models {

// --- Table 2: segment lengths as fractions of stature H [paper; Drillis & Contini via Chaffin 1999] ---
inline constexpr double kUpperArmPerH = 0.186;       // R_ua, shoulder to elbow
inline constexpr double kForearmPerH = 0.146;        // R_la, elbow to wrist
inline constexpr double kHandPerH = 0.108;           // R_h, wrist to fingertip
inline constexpr double kThighPerH = 0.245;          // R_ul, hip to knee
inline constexpr double kShankPerH = 0.246;          // D_ll, knee to ankle
inline constexpr double kShoulderWidthPerH = 0.204;  // W_s, between the shoulder joint centres
inline constexpr double kWaistWidthPerH = 0.100;  // W_w, used by Table 1 as the distance between hip centres
inline constexpr double kTorsoLowerPerH = 0.198;  // D_ub = L_ub, torso L5-L1
inline constexpr double kTorsoUpperPerH = 0.090;  // R_ub, torso L1-T1

// R_lb (Table 1, row 4: pelvis centre to the lumbar joints) is not in Table 2 [choice]. The hip centres
// sit at the root (rows 19 and 24 have no vertical offset) and the shoulders R_lb + D_ub above them.
// Drillis & Contini's shoulder height 0.818H and hip height 0.530H (as reproduced in Winter,
// Biomechanics and Motor Control of Human Movement, Fig. 4.1; recalled, not re-read) differ by 0.288H,
// so R_lb = 0.288H - D_ub = 0.090H, which is Table 2's R_ub: we read the "R_lb" of row 4 as R_ub.
inline constexpr double kLowerBackPerH = kTorsoUpperPerH;

// Lengths Table 2 does not list [choice, Drillis & Contini fractions as recalled from Winter Fig. 4.1,
// not re-read]: the neck from the shoulder line to the chin (0.870H - 0.818H) and the head from chin
// to vertex, which we use as the head sphere's diameter; the foot (heel to toe) length.
inline constexpr double kNeckPerH = 0.052;
inline constexpr double kHeadPerH = 0.130;
inline constexpr double kFootPerH = 0.152;

// --- Table 3: Chaffin's distribution of total body weight, percent [paper; Chaffin 1999] ---
// Grouped segments in percent of total body weight; individual segments in percent of their group.
// The printed table lists "Thigh = 63.7 %" twice under "Total leg"; 63.7 + 27.4 + 8.9 = 100, so the
// second row is a duplicate and the leg is thigh, shank and foot.
inline constexpr double kHeadNeckGroupPercent = 8.4;
inline constexpr double kHeadInGroupPercent = 73.8;
inline constexpr double kNeckInGroupPercent = 26.2;
inline constexpr double kTorsoGroupPercent = 50.0;
inline constexpr double kThoraxInGroupPercent = 43.8;
inline constexpr double kLumbarInGroupPercent = 29.4;
inline constexpr double kPelvisInGroupPercent = 26.8;
inline constexpr double kArmGroupPercent = 5.1;  // each arm
inline constexpr double kUpperArmInGroupPercent = 54.9;
inline constexpr double kForearmInGroupPercent = 33.3;
inline constexpr double kHandInGroupPercent = 11.8;
inline constexpr double kLegGroupPercent = 15.7;  // each leg
inline constexpr double kThighInGroupPercent = 63.7;
inline constexpr double kShankInGroupPercent = 27.4;
inline constexpr double kFootInGroupPercent = 8.9;

// --- Densities for the shapes' cross-sections, kg/m³ ---
// The paper takes limbs as cylinders, the head as a ball and the torso as a cube of uniform density; it
// does not give the cylinders' radii or the torso's depth. We derive them from the segment's mass, its
// length and a density: Dempster's densities as tabulated by Winter (Table 4.1) [lit]. Densities only
// set the inertias, never a centre of mass, so static torques do not depend on them.
inline constexpr double kUpperArmDensity = 1070.0;
inline constexpr double kForearmDensity = 1130.0;
inline constexpr double kHandDensity = 1160.0;
inline constexpr double kThighDensity = 1050.0;
inline constexpr double kShankDensity = 1090.0;
inline constexpr double kFootDensity = 1100.0;
inline constexpr double kNeckDensity = 1110.0;  // Dempster's head-and-neck value
// Torso [choice]: Winter's table as quoted gives no single torso value we could confirm; 1000 kg/m³
// (water) sets the cuboids' depth. The head's density follows from its mass and diameter.
inline constexpr double kTorsoDensity = 1000.0;

enum class SegmentShape { cylinder, sphere, cuboid };

// A segment at the reference posture (q = q_ini: standing, arms hanging, world axes X forward, Y left,
// Z up). Its long axis starts `start_per_h` along `direction` from the origin of `from_joint`'s frame
// and runs `length_per_h` further. Its centre of mass is the middle of that axis: the paper's shapes
// have uniform density [paper]. It is rigidly attached to `attached_joint`'s frame.
struct SegmentSpec {
  std::string_view name;
  std::string_view attached_joint;
  double group_percent;
  double individual_percent;
  SegmentShape shape;
  std::string_view from_joint;
  std::array<double, 3> direction;
  double start_per_h;
  double length_per_h;
  double width_per_h;  // cuboids only: lateral width; depth follows from mass and density
  double density_kg_m3;
};

inline constexpr int kSegmentCount = 17;

// The 17 segments (Table 3's individual segments) of the 28-joint body, trunk first, then right and left
// arms, then right and left legs.
const std::array<SegmentSpec, kSegmentCount>& segment_table();

}  // namespace ergopop::models
