// Choosing a fatigue model by name: every registered name builds its model, unknown names are refused
// with the valid ones listed, and each model answers with its own closed form.
#include <array>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "models/fatigue_model.hpp"
#include "models/fatigue_model_registry.hpp"
#include "models/ma_fatigue.hpp"
#include "models/three_compartment_model.hpp"

namespace ergopop::models {
namespace {

constexpr double kShoulderResistanceMin = 0.7562;  // the paper's shoulder fatigue resistance, minutes
constexpr double kShoulderDrillingLoad = 0.3047;   // docs/sources.md, "The drilling case"

FatigueModelParameters shoulder_worker() {
  FatigueModelParameters parameters;
  parameters.fatigue_resistance_min = kShoulderResistanceMin;
  parameters.three_compartment = three_compartment_parameters(ThreeCompartmentRegion::shoulder);
  return parameters;
}

TEST(FatigueModelRegistry, EveryNameBuildsTheModelOfThatName) {
  for (const std::string_view name : kFatigueModelNames) {
    const auto model = make_fatigue_model(name, shoulder_worker());
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->name(), name);
  }
}

TEST(FatigueModelRegistry, UnknownNameListsTheValidOnes) {
  try {
    (void)make_fatigue_model("ma_fatigue", shoulder_worker());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("ma_fatigue"), std::string::npos);
    for (const std::string_view name : kFatigueModelNames)
      EXPECT_NE(message.find(name), std::string::npos) << name;
  }
}

TEST(FatigueModelRegistry, ModelsAnswerWithTheirOwnClosedForms) {
  const std::array sustained{LoadSegment{1000.0, kShoulderDrillingLoad}};
  const double met = ma::met_s(kShoulderDrillingLoad, kShoulderResistanceMin);  // 176.97 s, eq. 3
  EXPECT_NEAR(make_fatigue_model("ma", shoulder_worker())->endurance_s(sustained), met, 1e-9);
  EXPECT_NEAR(make_fatigue_model("ma_recovery", shoulder_worker())->endurance_s(sustained), met, 1e-9);
  // 3CC with finite gains: 141.18 s (three_compartment_model.hpp); the ideal-gain form says 140.8 s.
  const double et = three_compartment_sustained_endurance_finite_gain_s(shoulder_worker().three_compartment,
                                                                        kShoulderDrillingLoad);
  EXPECT_NEAR(make_fatigue_model("three_compartment", shoulder_worker())->endurance_s(sustained), et,
              1e-4 * et);
  // Without a rest the rest multiplier changes nothing.
  EXPECT_NEAR(make_fatigue_model("three_compartment_r", shoulder_worker())->endurance_s(sustained), et,
              1e-4 * et);
}

TEST(FatigueModelRegistry, MissingFatigueResistanceIsAnError) {
  const FatigueModelParameters defaults;  // m left at 0: must be the worker's draw
  EXPECT_THROW((void)make_fatigue_model("ma", defaults), std::invalid_argument);
  EXPECT_THROW((void)make_fatigue_model("ma_recovery", defaults), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
