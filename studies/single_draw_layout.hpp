#pragma once
// Where each single-uniform quantity of a worker (a strength z-score per joint action, a fatigue
// resistance per muscle group) takes its uniform: all of them share one counter-based stream,
// (seed, worker, kSingleDrawVariable), at a fixed draw index 4·block + word, so one Philox call
// (four 32-bit words, distributions/worker_stream.hpp) serves four quantities. The index is fixed by
// the quantity, never by its position in a study file, so adding, removing or reordering joints never
// shifts another quantity's draw.
//
// Quantities usually sampled together share a block: block 0 holds the raised-arm work postures'
// shoulder and elbow flexion strengths and those groups' resistances (drilling and overhead
// assembly take one Philox call per worker), block 1 the other arm actions, block 2 the trunk.
#include <array>
#include <cstdint>

#include "models/fatigue_resistance.hpp"
#include "models/joint_strength.hpp"

namespace ergopop::studies {

inline constexpr std::uint32_t kSingleDrawVariable = 3;  // stream variable id (1: sex, 2: stature and mass)
inline constexpr std::uint32_t kSingleDrawBlocks = 3;

struct DrawSlot {
  std::uint32_t block = 0;  // Philox block (counter word 0) of the stream
  unsigned word = 0;        // which of its four words
};

namespace single_draw_layout {
// Indexed by models::joint_action_index.
inline constexpr std::array<DrawSlot, models::kJointActionCount> kStrength = {{
    {0, 0},  // shoulder_flexion
    {1, 0},  // shoulder_extension
    {1, 1},  // shoulder_abduction
    {1, 2},  // shoulder_adduction
    {0, 1},  // elbow_flexion
    {1, 3},  // elbow_extension
    {2, 0},  // torso_flexion
    {2, 1},  // torso_extension
}};
// Indexed by the models::MuscleGroup value.
inline constexpr std::array<DrawSlot, models::kAllMuscleGroups.size()> kResistance = {{
    {2, 2},  // general
    {0, 2},  // shoulder
    {0, 3},  // elbow
    {2, 3},  // hip/back
}};
}  // namespace single_draw_layout

[[nodiscard]] constexpr DrawSlot strength_draw(models::JointAction action) noexcept {
  return single_draw_layout::kStrength[models::joint_action_index(action)];
}
[[nodiscard]] constexpr DrawSlot resistance_draw(models::MuscleGroup group) noexcept {
  return single_draw_layout::kResistance[static_cast<std::size_t>(group)];
}

}  // namespace ergopop::studies
