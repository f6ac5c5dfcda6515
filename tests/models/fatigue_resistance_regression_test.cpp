// The paper's regression m = Σ p f / Σ p² over x = 0.16 … 0.99 (eq. 7), against the paper's
// printed m values and analytic identities.
#include "models/fatigue_resistance_regression.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "models/fatigue_resistance.hpp"
#include "models/met_models.hpp"

namespace ergopop::models {
namespace {

TEST(FatigueResistanceRegression, GridHas84Points) { EXPECT_EQ(kRegressionPointCount, 84); }

TEST(FatigueResistanceRegression, RecoversTheMOfAMaLaw) {
  // Identity: a law that is exactly m·p(x) regresses to m.
  EXPECT_NEAR(regress_fatigue_resistance([](double x) { return 1.32 * ma_met_shape(x); }), 1.32, 1e-14);
}

TEST(FatigueResistanceRegression, SatoGivesThePapersValue) {
  // Paper, Table "Fatigue resistances of shoulder MET models": Sato et al. 1984, m = 0.427.
  const auto m = regress_fatigue_resistance(find_met_model("sato_1984"));
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(*m, 0.427, 0.0005);
}

TEST(FatigueResistanceRegression, MathiassenDisagreesWithThePrintedValue) {
  // The regression gives 0.660 where the paper prints 0.698; the paper's own shoulder mean and
  // SD are reproduced with 0.660 (next test), so the printed 0.698 is the paper's slip.
  const auto m = regress_fatigue_resistance(find_met_model("mathiassen_ahsberg_1999"));
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(*m, 0.6598, 0.0005);
  EXPECT_GT(std::fabs(*m - 0.698), 0.03);
}

TEST(FatigueResistanceRegression, ShoulderGroupReproducesThePaperTable) {
  // 0.427, 0.545 and 1.393 as printed, Mathiassen & Åhsberg as regressed (0.6598):
  // mean 0.7562, sample SD 0.4350 vs the paper's 0.7562 ± 0.4347.
  const std::array<double, 4> values = {
      0.427, 0.545, *regress_fatigue_resistance(find_met_model("mathiassen_ahsberg_1999")), 1.393};
  const SampleStatistics stats = sample_statistics(values);
  const FatigueResistance paper = default_fatigue_resistance(MuscleGroup::shoulder);
  EXPECT_EQ(stats.count, 4u);
  EXPECT_NEAR(*stats.mean, paper.mean_min, 0.0005);
  EXPECT_NEAR(*stats.sample_sd, paper.sd_min, 0.0005);
  // With the printed 0.698 instead the mean moves to 0.7658: the table cannot have used it.
  const std::array<double, 4> printed = {0.427, 0.545, 0.698, 1.393};
  EXPECT_GT(std::fabs(*sample_statistics(printed).mean - paper.mean_min), 0.005);
}

TEST(FatigueResistanceRegression, OtherConfirmedModels) {
  // Values on the paper's grid, computed independently (docs/sources.md, "Fatigue resistance and MET
  // models").
  const std::vector<std::pair<const char*, double>> expected = {
      {"rohmert_1960", 0.8328},
      {"sjogaard_1986", 1.147},
      {"frey_law_avin_2010_general", 1.094},
      {"frey_law_avin_2010_ankle", 1.958},
      {"frey_law_avin_2010_trunk", 1.768},
      {"frey_law_avin_2010_elbow", 1.277},
      {"frey_law_avin_2010_hand_grip", 0.960},
      {"frey_law_avin_2010_knee", 0.831},
      {"frey_law_avin_2010_shoulder", 0.591},
  };
  for (const auto& [key, m] : expected) {
    const auto computed = regress_fatigue_resistance(find_met_model(key));
    ASSERT_TRUE(computed.has_value()) << key;
    EXPECT_NEAR(*computed, m, 0.0015) << key;
  }
}

TEST(FatigueResistanceRegression, ModelWithoutFormulaHasNoM) {
  EXPECT_FALSE(regress_fatigue_resistance(find_met_model("garg_2002")).has_value());
}

TEST(FatigueResistanceRegression, SampleStatisticsByHand) {
  // {1, 2, 4}: mean 7/3, sample variance ((4/3)² + (1/3)² + (5/3)²)/2 = 7/3.
  const std::array<double, 3> v = {1.0, 2.0, 4.0};
  const SampleStatistics s = sample_statistics(v);
  EXPECT_NEAR(*s.mean, 7.0 / 3.0, 1e-15);
  EXPECT_NEAR(*s.sample_sd, std::sqrt(7.0 / 3.0), 1e-15);
  const std::array<double, 1> one = {0.5};
  EXPECT_FALSE(sample_statistics(one).sample_sd.has_value());
  EXPECT_FALSE(sample_statistics({}).mean.has_value());
}

TEST(FatigueResistanceRegression, RejectsANonFiniteLaw) {
  EXPECT_THROW((void)regress_fatigue_resistance([](double) { return std::nan(""); }), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
