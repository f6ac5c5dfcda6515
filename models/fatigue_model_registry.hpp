#pragma once
// Picks a fatigue model by name, so that a study file can say which one to use; every model sits behind
// the one small interface of models/fatigue_model.hpp.
//
//   "ma"                   the paper's model, closed form (MaFatigueModel)
//   "ma_recovery"          Ma et al. 2010's fatigue and recovery, closed form (MaRecoveryModel)
//   "three_compartment"    Xia & Frey-Law 2008's 3CC, CVODE (ThreeCompartmentModel)
//   "three_compartment_r"  the same with Looft et al. 2018's rest multiplier r
//
// Each call builds a fresh instance for one muscle group of one worker; the CVODE-based ones must then be
// used from one thread at a time (see their headers).
#include <array>
#include <memory>
#include <string_view>

#include "models/fatigue_model.hpp"
#include "models/ma_recovery_model.hpp"
#include "models/three_compartment_parameters.hpp"

namespace ergopop::models {

struct FatigueModelParameters {
  // Ma models: fatigue resistance m, minutes (> 0). No default: it is the worker's draw.
  double fatigue_resistance_min = 0.0;
  // "ma_recovery": recovery rate R, min⁻¹ (Ma et al. 2010).
  double recovery_rate_per_min = kMaRecoveryRatePerMin;
  // 3CC models: F, R, r, L_D, L_R of the joint region (Frey-Law et al. 2012, Looft et al. 2018).
  ThreeCompartmentParameters three_compartment =
      three_compartment_parameters(ThreeCompartmentRegion::shoulder);
};

inline constexpr std::array<std::string_view, 4> kFatigueModelNames{"ma", "ma_recovery", "three_compartment",
                                                                    "three_compartment_r"};

// The model called `name` with its parameters from `parameters`. Throws std::invalid_argument for an
// unknown name (the message lists the valid ones) or parameters the model rejects.
[[nodiscard]] std::unique_ptr<FatigueModel> make_fatigue_model(std::string_view name,
                                                               const FatigueModelParameters& parameters);

}  // namespace ergopop::models
