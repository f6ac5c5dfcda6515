// The per-group defaults (paper, Table "Fatigue resistance m̄ for different muscle groups") and
// the group-key parser.
#include "models/fatigue_resistance.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ergopop::models {
namespace {

TEST(FatigueResistance, DefaultsAreThePaperTable) {
  // Values as printed in the paper's table (minutes).
  EXPECT_EQ(default_fatigue_resistance(MuscleGroup::general).mean_min, 0.8135);
  EXPECT_EQ(default_fatigue_resistance(MuscleGroup::general).sd_min, 0.2320);
  EXPECT_EQ(default_fatigue_resistance(MuscleGroup::shoulder).mean_min, 0.7562);
  EXPECT_EQ(default_fatigue_resistance(MuscleGroup::shoulder).sd_min, 0.4347);
  EXPECT_EQ(default_fatigue_resistance(MuscleGroup::elbow).mean_min, 0.8609);
  EXPECT_EQ(default_fatigue_resistance(MuscleGroup::elbow).sd_min, 0.4079);
  EXPECT_EQ(default_fatigue_resistance(MuscleGroup::hip_back).mean_min, 1.9701);
  EXPECT_EQ(default_fatigue_resistance(MuscleGroup::hip_back).sd_min, 1.1476);
}

TEST(FatigueResistance, ModelCountsAddUpToTheTwentyThreeGroupedModels) {
  // The paper: "6 general MET models, 6 elbow models, 5 shoulder models, and 6 hip/back models",
  // 23 in all, although it says it compared 24; and its shoulder table lists only 4 of the 5
  // (the 4 printed m reproduce its shoulder mean and SD, see the regression test).
  int total = 0;
  for (const auto& row : kPaperFatigueResistance) total += row.model_count;
  EXPECT_EQ(total, 23);
}

TEST(FatigueResistance, ParserRoundTripsAndAcceptsAliases) {
  for (const MuscleGroup group : kAllMuscleGroups) EXPECT_EQ(parse_muscle_group(to_string(group)), group);
  EXPECT_EQ(parse_muscle_group("hip"), MuscleGroup::hip_back);
  EXPECT_EQ(parse_muscle_group("hip_back"), MuscleGroup::hip_back);
}

TEST(FatigueResistance, ParserRejectsUnknownKeys) {
  EXPECT_THROW((void)parse_muscle_group("Shoulder"), std::invalid_argument);
  EXPECT_THROW((void)parse_muscle_group("knee"), std::invalid_argument);
  EXPECT_THROW((void)parse_muscle_group(""), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
