#pragma once
// Library of published empirical maximum-endurance-time (MET) models: MET as a function of the
// relative load, each with its citation, subjects, units, valid range and, where the paper
// (Ma, Chablat, Bennis et al., Table "Fatigue resistances of shoulder MET models") prints one,
// the fatigue resistance m it regressed from it. Two sets: the models of the paper's pool of 24
// whose formula could be confirmed in a source, and the joint-specific power models of
// Frey-Law & Avin 2010. Formulas keep their published units (%MVC or fraction, minutes or
// seconds); met_min() converts, so that callers always pass a fraction and get minutes.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "models/fatigue_resistance.hpp"

namespace ergopop::models {

enum class MetLoadUnit { fraction, percent_mvc };
enum class MetTimeUnit { minutes, seconds };

// The three shapes the confirmed models take, L being the load in the model's own unit:
//   power:              MET = c0 · L^c1
//   exponential:        MET = c0 · exp(c1 · L)
//   inverse_polynomial: MET = c0 + c1/L + c2/L² + c3/L³
enum class MetFormulaKind { power, exponential, inverse_polynomial };

struct MetFormula {
  MetFormulaKind kind;
  std::array<double, 4> coefficients;
  MetLoadUnit load_unit;
  MetTimeUnit time_unit;
};

enum class MetModelSet {
  ma_pool,            // the 24 models the paper regresses (pooled by El ahrache, Imbeau & Farbos 2006)
  frey_law_avin_2010  // joint-specific power models, Frey-Law & Avin 2010, Ergonomics 53:109
};

// Load range over which the source fitted or states the model, as fractions of MVC.
struct LoadRange {
  double min_fraction;
  double max_fraction;
};

struct MetModel {
  std::string_view key;        // stable identifier, e.g. "sato_1984"
  std::string_view citation;   // short form, e.g. "Sato et al. 1984"
  std::string_view reference;  // journal reference where confirmed
  MetModelSet set;
  std::string_view group;                   // "shoulder", …; Frey-Law & Avin: their joint name
  std::optional<MuscleGroup> muscle_group;  // the paper's group, for the ma_pool set
  std::string_view subjects;
  std::optional<MetFormula> formula;     // nullopt: no source for the formula could be confirmed
  std::optional<LoadRange> valid_range;  // nullopt: not stated in the sources consulted
  std::optional<double> paper_m_min;     // the paper's printed m, minutes
  std::string_view provenance;           // where the formula was confirmed, and how firmly
};

// All models, the paper's pool first, in a fixed order.
std::span<const MetModel> met_models();

// The model with this key; throws std::invalid_argument naming the known keys otherwise.
const MetModel& find_met_model(std::string_view key);

// MET in minutes at relative load f (a fraction in (0, 1]), whatever units the formula uses.
// Throws std::invalid_argument for a model without a confirmed formula or f outside (0, 1].
double met_min(const MetModel& model, double f);

// The formula in its published units, e.g. "MET[min] = 0.398·f^-1.29".
std::string formula_text(const MetFormula& formula);

std::string_view to_string(MetModelSet set);
std::string_view to_string(MetLoadUnit unit);
std::string_view to_string(MetTimeUnit unit);

}  // namespace ergopop::models
