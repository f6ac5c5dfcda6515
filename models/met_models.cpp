#include "models/met_models.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace ergopop::models {

namespace {

constexpr double kPercentPerFraction = 100.0;
constexpr double kSecondsPerMinute = 60.0;

constexpr MetFormula power(double c0, double c1, MetLoadUnit load, MetTimeUnit time) {
  return {MetFormulaKind::power, {c0, c1, 0.0, 0.0}, load, time};
}

// Every coefficient below is the source's, in the source's units (see each model's provenance).
const std::array<MetModel, 13> kMetModels = {{
    // ---- The paper's pool (Ma et al.; El ahrache, Imbeau & Farbos 2006 tabulate the 24) ----
    {"rohmert_1960", "Rohmert 1960",
     "Rohmert W. (1960), Int. Z. angew. Physiol. einschl. Arbeitsphysiol. 18:123-164", MetModelSet::ma_pool,
     "general", MuscleGroup::general, "not stated in the sources consulted",
     MetFormula{MetFormulaKind::inverse_polynomial,
                {-1.5, 2.1, -0.6, 0.1},
                MetLoadUnit::fraction,
                MetTimeUnit::minutes},
     LoadRange{0.15, 1.0}, std::nullopt,
     "Rohmert's curve as quoted in the literature (0.15 < f <= 1, minutes), the same in three "
     "independent public implementations; the paper prints no m for it"},
    {"sjogaard_1986", "Sjøgaard et al. 1986", "Sjøgaard G. et al. (1986)", MetModelSet::ma_pool, "general",
     MuscleGroup::general, "not stated in the sources consulted",
     power(5710.0, -2.14, MetLoadUnit::percent_mvc, MetTimeUnit::minutes), std::nullopt, std::nullopt,
     "secondary quotations only (a literature summary and the public ErgoCalc code, both "
     "5710*%MVC^-2.14 in minutes); not read in the original"},
    {"sato_1984", "Sato et al. 1984", "Sato H. et al. (1984), J. Human Ergol. (as cited by Ma et al.)",
     MetModelSet::ma_pool, "shoulder", MuscleGroup::shoulder, "5 male",
     power(0.398, -1.29, MetLoadUnit::fraction, MetTimeUnit::minutes), std::nullopt, 0.427,
     "formula not read in Sato et al. (secondary; docs/sources.md); the paper's regression reproduces its "
     "printed m 0.427"},
    {"rohmert_1986", "Rohmert et al. 1986", "Rohmert W. et al. (1986) (as cited by Ma et al.)",
     MetModelSet::ma_pool, "shoulder", MuscleGroup::shoulder, "6 male and 1 female students", std::nullopt,
     std::nullopt, 0.545, "formula not confirmed in any source consulted; only the paper's m is known"},
    {"mathiassen_ahsberg_1999", "Mathiassen & Åhsberg 1999",
     "Mathiassen S.E., Åhsberg E. (1999), Int. J. Ind. Ergon. 24(3):315-329", MetModelSet::ma_pool,
     "shoulder", MuscleGroup::shoulder, "20 male and 20 female municipal employees",
     MetFormula{MetFormulaKind::exponential,
                {40.609, -0.097, 0.0, 0.0},
                MetLoadUnit::percent_mvc,
                MetTimeUnit::minutes},
     LoadRange{0.10, 0.21}, 0.698,
     "the article's abstract: T_lim = 40.609 exp(-0.097 %MVC) minutes, loads 10-21 %MVC"},
    {"garg_2002", "Garg et al. 2002",
     "Garg A., Hegmann K.T., Schwoerer B.J., Kapellusch J.M. (2002), Int. J. Ind. Ergon. 30(2):103-113",
     MetModelSet::ma_pool, "shoulder", MuscleGroup::shoulder, "12 female college subjects", std::nullopt,
     LoadRange{0.05, 0.90}, 1.393,
     "formula not confirmed (the abstract gives the loads, 5-90 %MVC, not the fit); only the paper's m is "
     "known"},
    // ---- Frey-Law & Avin 2010, Ergonomics 53(1):109-129: ET[s] = b0 · f^b1, f a fraction ----
    {"frey_law_avin_2010_general", "Frey-Law & Avin 2010 (general)",
     "Frey-Law L.A., Avin K.G. (2010), Ergonomics 53(1):109-129", MetModelSet::frey_law_avin_2010, "general",
     std::nullopt, "meta-analysis: 194 publications, 369 data points",
     power(21.92, -1.98, MetLoadUnit::fraction, MetTimeUnit::seconds), std::nullopt, std::nullopt,
     "power-model coefficients in three agreeing quotations of the article's table"},
    {"frey_law_avin_2010_ankle", "Frey-Law & Avin 2010 (ankle)",
     "Frey-Law L.A., Avin K.G. (2010), Ergonomics 53(1):109-129", MetModelSet::frey_law_avin_2010, "ankle",
     std::nullopt, "meta-analysis: 194 publications, 369 data points",
     power(34.71, -2.06, MetLoadUnit::fraction, MetTimeUnit::seconds), std::nullopt, std::nullopt,
     "power-model coefficients in three agreeing quotations of the article's table"},
    {"frey_law_avin_2010_trunk", "Frey-Law & Avin 2010 (trunk)",
     "Frey-Law L.A., Avin K.G. (2010), Ergonomics 53(1):109-129", MetModelSet::frey_law_avin_2010, "trunk",
     std::nullopt, "meta-analysis: 194 publications, 369 data points",
     power(22.69, -2.27, MetLoadUnit::fraction, MetTimeUnit::seconds), std::nullopt, std::nullopt,
     "power-model coefficients in three agreeing quotations of the article's table"},
    {"frey_law_avin_2010_elbow", "Frey-Law & Avin 2010 (elbow)",
     "Frey-Law L.A., Avin K.G. (2010), Ergonomics 53(1):109-129", MetModelSet::frey_law_avin_2010, "elbow",
     std::nullopt, "meta-analysis: 194 publications, 369 data points",
     power(17.98, -2.21, MetLoadUnit::fraction, MetTimeUnit::seconds), std::nullopt, std::nullopt,
     "power-model coefficients in three agreeing quotations of the article's table"},
    {"frey_law_avin_2010_hand_grip", "Frey-Law & Avin 2010 (hand/grip)",
     "Frey-Law L.A., Avin K.G. (2010), Ergonomics 53(1):109-129", MetModelSet::frey_law_avin_2010,
     "hand/grip", std::nullopt, "meta-analysis: 194 publications, 369 data points",
     power(33.55, -1.61, MetLoadUnit::fraction, MetTimeUnit::seconds), std::nullopt, std::nullopt,
     "power-model coefficients in three agreeing quotations of the article's table"},
    {"frey_law_avin_2010_knee", "Frey-Law & Avin 2010 (knee)",
     "Frey-Law L.A., Avin K.G. (2010), Ergonomics 53(1):109-129", MetModelSet::frey_law_avin_2010, "knee",
     std::nullopt, "meta-analysis: 194 publications, 369 data points",
     power(19.38, -1.88, MetLoadUnit::fraction, MetTimeUnit::seconds), std::nullopt, std::nullopt,
     "power-model coefficients in three agreeing quotations of the article's table"},
    {"frey_law_avin_2010_shoulder", "Frey-Law & Avin 2010 (shoulder)",
     "Frey-Law L.A., Avin K.G. (2010), Ergonomics 53(1):109-129", MetModelSet::frey_law_avin_2010, "shoulder",
     std::nullopt, "meta-analysis: 194 publications, 369 data points",
     power(14.86, -1.83, MetLoadUnit::fraction, MetTimeUnit::seconds), std::nullopt, std::nullopt,
     "power-model coefficients in three agreeing quotations of the article's table"},
}};

double evaluate(const MetFormula& formula, double load) {
  const auto& c = formula.coefficients;
  switch (formula.kind) {
    case MetFormulaKind::power:
      return c[0] * std::pow(load, c[1]);
    case MetFormulaKind::exponential:
      return c[0] * std::exp(c[1] * load);
    case MetFormulaKind::inverse_polynomial: {
      const double u = 1.0 / load;
      return c[0] + u * (c[1] + u * (c[2] + u * c[3]));
    }
  }
  throw std::logic_error("unknown MET formula kind");
}

// Shortest decimal form of a coefficient ("0.398", "5710", "-1.29").
std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

// "+ 2.1" / "- 0.6" for a term after the first.
std::string signed_term(double value) { return (value < 0.0 ? " - " : " + ") + number(std::fabs(value)); }

}  // namespace

std::span<const MetModel> met_models() { return kMetModels; }

const MetModel& find_met_model(std::string_view key) {
  std::string known;
  for (const MetModel& model : kMetModels) {
    if (model.key == key) return model;
    known += (known.empty() ? "" : ", ") + std::string(model.key);
  }
  throw std::invalid_argument("unknown MET model '" + std::string(key) + "': expected one of " + known);
}

double met_min(const MetModel& model, double f) {
  if (!model.formula) {
    throw std::invalid_argument("MET model '" + std::string(model.key) + "' has no confirmed formula");
  }
  if (!std::isfinite(f) || f <= 0.0 || f > 1.0) {
    throw std::invalid_argument("MET model '" + std::string(model.key) + "': relative load " +
                                std::to_string(f) + " is outside (0, 1]; expected a fraction of MVC");
  }
  const MetFormula& formula = *model.formula;
  const double load = formula.load_unit == MetLoadUnit::percent_mvc ? f * kPercentPerFraction : f;
  const double met = evaluate(formula, load);
  return formula.time_unit == MetTimeUnit::seconds ? met / kSecondsPerMinute : met;
}

std::string formula_text(const MetFormula& formula) {
  const std::string load = formula.load_unit == MetLoadUnit::percent_mvc ? "%MVC" : "f";
  const std::string lhs = formula.time_unit == MetTimeUnit::seconds ? "MET[s] = " : "MET[min] = ";
  const auto& c = formula.coefficients;
  switch (formula.kind) {
    case MetFormulaKind::power:
      return lhs + number(c[0]) + "*" + load + "^" + number(c[1]);
    case MetFormulaKind::exponential:
      return lhs + number(c[0]) + "*exp(" + number(c[1]) + "*" + load + ")";
    case MetFormulaKind::inverse_polynomial:
      return lhs + number(c[0]) + signed_term(c[1]) + "/" + load + signed_term(c[2]) + "/" + load + "^2" +
             signed_term(c[3]) + "/" + load + "^3";
  }
  throw std::logic_error("unknown MET formula kind");
}

std::string_view to_string(MetModelSet set) {
  switch (set) {
    case MetModelSet::ma_pool:
      return "ma_pool";
    case MetModelSet::frey_law_avin_2010:
      return "frey_law_avin_2010";
  }
  return "unknown";
}

std::string_view to_string(MetLoadUnit unit) {
  return unit == MetLoadUnit::percent_mvc ? "%MVC" : "fraction of MVC";
}

std::string_view to_string(MetTimeUnit unit) { return unit == MetTimeUnit::seconds ? "s" : "min"; }

}  // namespace ergopop::models
