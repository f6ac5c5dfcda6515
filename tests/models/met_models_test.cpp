// The MET model library: every formula against a hand calculation in its published units (so
// a %MVC/fraction or minutes/seconds slip shows), and the metadata every model must carry.
#include "models/met_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace ergopop::models {
namespace {

TEST(MetModels, SatoAtHalfLoad) {
  // 0.398 · 0.5^-1.29 = 0.398 · 2.44531 = 0.97323 min (hand calculation).
  EXPECT_NEAR(met_min(find_met_model("sato_1984"), 0.5), 0.97323, 1e-5);
}

TEST(MetModels, RohmertAtHalfLoad) {
  // -1.5 + 2.1/0.5 - 0.6/0.25 + 0.1/0.125 = -1.5 + 4.2 - 2.4 + 0.8 = 1.1 min.
  EXPECT_NEAR(met_min(find_met_model("rohmert_1960"), 0.5), 1.1, 1e-12);
  // At f = 1 the curve gives 0.1 min (the four coefficients sum).
  EXPECT_NEAR(met_min(find_met_model("rohmert_1960"), 1.0), 0.1, 1e-12);
}

TEST(MetModels, MathiassenTakesPercentMvc) {
  // 20 %MVC: 40.609 · exp(-0.097 · 20) = 40.609 · 0.143704 = 5.8357 min; with f = 0.2 taken
  // as the load it would be 39.83 min, so this also guards the unit conversion.
  EXPECT_NEAR(met_min(find_met_model("mathiassen_ahsberg_1999"), 0.2), 5.8357, 1e-4);
}

TEST(MetModels, SjogaardTakesPercentMvc) {
  // 30 %MVC: 5710 · 30^-2.14 = 5710 / 1448.90 = 3.9409 min.
  EXPECT_NEAR(met_min(find_met_model("sjogaard_1986"), 0.3), 3.9409, 1e-4);
}

TEST(MetModels, FreyLawAvinIsInSeconds) {
  // Shoulder: 14.86 · 0.5^-1.83 s = 14.86 · 3.5554 = 52.833 s = 0.88055 min.
  EXPECT_NEAR(met_min(find_met_model("frey_law_avin_2010_shoulder"), 0.5), 0.88055, 1e-4);
}

TEST(MetModels, PaperPrintsMForTheFourShoulderModels) {
  // The paper's Table "Fatigue resistances of shoulder MET models".
  EXPECT_EQ(find_met_model("sato_1984").paper_m_min, 0.427);
  EXPECT_EQ(find_met_model("rohmert_1986").paper_m_min, 0.545);
  EXPECT_EQ(find_met_model("mathiassen_ahsberg_1999").paper_m_min, 0.698);
  EXPECT_EQ(find_met_model("garg_2002").paper_m_min, 1.393);
  EXPECT_FALSE(find_met_model("rohmert_1960").paper_m_min.has_value());
}

TEST(MetModels, EveryModelCarriesItsMetadata) {
  std::set<std::string> keys;
  for (const MetModel& model : met_models()) {
    EXPECT_TRUE(keys.insert(std::string(model.key)).second) << "duplicate key " << model.key;
    EXPECT_FALSE(model.citation.empty()) << model.key;
    EXPECT_FALSE(model.subjects.empty()) << model.key;
    EXPECT_FALSE(model.provenance.empty()) << model.key;
    EXPECT_FALSE(model.group.empty()) << model.key;
    EXPECT_EQ(model.set == MetModelSet::ma_pool, model.muscle_group.has_value()) << model.key;
    if (model.muscle_group) {
      EXPECT_EQ(model.group, to_string(*model.muscle_group)) << model.key;
    }
    if (model.valid_range) {
      EXPECT_LT(model.valid_range->min_fraction, model.valid_range->max_fraction) << model.key;
      EXPECT_LE(model.valid_range->max_fraction, 1.0) << model.key;
    }
  }
  EXPECT_EQ(find_met_model("sato_1984").citation, "Sato et al. 1984");
}

TEST(MetModels, FormulaTextShowsPublishedUnits) {
  EXPECT_EQ(formula_text(*find_met_model("sato_1984").formula), "MET[min] = 0.398*f^-1.29");
  EXPECT_EQ(formula_text(*find_met_model("mathiassen_ahsberg_1999").formula),
            "MET[min] = 40.609*exp(-0.097*%MVC)");
  EXPECT_EQ(formula_text(*find_met_model("rohmert_1960").formula),
            "MET[min] = -1.5 + 2.1/f - 0.6/f^2 + 0.1/f^3");
  EXPECT_EQ(formula_text(*find_met_model("frey_law_avin_2010_elbow").formula), "MET[s] = 17.98*f^-2.21");
}

TEST(MetModels, ErrorsNameTheProblem) {
  EXPECT_THROW((void)find_met_model("no_such_model"), std::invalid_argument);
  EXPECT_THROW((void)met_min(find_met_model("garg_2002"), 0.3), std::invalid_argument);  // no formula
  EXPECT_THROW((void)met_min(find_met_model("sato_1984"), 0.0), std::invalid_argument);
  EXPECT_THROW((void)met_min(find_met_model("sato_1984"), 30.0), std::invalid_argument);  // %MVC passed
  EXPECT_THROW((void)met_min(find_met_model("sato_1984"), std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
