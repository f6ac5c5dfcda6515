#pragma once
// Parameters of the three-compartment controller model (3CC) of Xia & Frey-Law (2008), J Biomech
// 41:3046-3052, per joint region: the one home of these coefficients (docs/architecture.md, "Provenance in
// one place"; how firmly each was read: docs/sources.md, "Three-compartment model").
//
//  F, R  fatigue and recovery rates, s⁻¹: Frey-Law, Looft & Heitsman (2012), "A three-compartment muscle
//        fatigue model accurately predicts joint-specific maximum endurance times for sustained isometric
//        tasks", J Biomech 45:1803-1808, Table 1 (fitted to the intensity-endurance curves of Frey-Law &
//        Avin 2010). The abstract's own labels are garbled (it pairs 0.00589 with "F_ankle" and 0.0182 with
//        "R_ankle"); the pairings below are those of Table 1 as quoted by two independent sources, and they
//        reproduce the shoulder being the fastest-fatiguing region, as the 2010 power models have it.
//  r     rest multiplier of R (3CC-r): Looft, Herkert & Frey-Law (2018), "Modification of a three-compartment
//        muscle fatigue model to predict peak torque decline during intermittent tasks", J Biomech 77:16-25:
//        during rest the recovery rate is R·r, with r = 15 for every region but hand/grip (r = 30).
//  L_D, L_R  controller gains, s⁻¹ (force development and relaxation). Documented choice: 10 s⁻¹ each, the
//        value Xia & Frey-Law (2008) simulated with and common implementations keep; Frey-Law et al. 2012
//        fitted only F and R. The gains set how fast M_A tracks the target load (time constant ~0.1 s), so
//        they matter only on sub-second time scales and shift a sustained endurance by ~F/L_D (< 0.2 %).
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ergopop::models {

enum class ThreeCompartmentRegion { shoulder, elbow, knee, trunk, hand_grip, ankle };

struct ThreeCompartmentParameters {
  double fatigue_rate_per_s = 0.0;        // F, s⁻¹
  double recovery_rate_per_s = 0.0;       // R, s⁻¹
  double rest_recovery_multiplier = 1.0;  // r (3CC-r), dimensionless; 1 = the original 3CC
  double development_gain_per_s = 10.0;   // L_D, s⁻¹ (documented choice, see above)
  double relaxation_gain_per_s = 10.0;    // L_R, s⁻¹ (documented choice, see above)
};

struct ThreeCompartmentRegionEntry {
  ThreeCompartmentRegion region;
  std::string_view name;
  double fatigue_rate_per_s;        // F, Frey-Law et al. 2012 Table 1, s⁻¹
  double recovery_rate_per_s;       // R, Frey-Law et al. 2012 Table 1, s⁻¹
  double rest_recovery_multiplier;  // r, Looft et al. 2018
};

inline constexpr double kControllerGainPerS = 10.0;      // L_D = L_R, s⁻¹ (documented choice)
inline constexpr double kRestMultiplierDefault = 15.0;   // Looft et al. 2018, all regions but hand/grip
inline constexpr double kRestMultiplierHandGrip = 30.0;  // Looft et al. 2018, hand/grip

inline constexpr std::array<ThreeCompartmentRegionEntry, 6> kThreeCompartmentRegions{{
    {ThreeCompartmentRegion::shoulder, "shoulder", 0.01820, 0.00168, kRestMultiplierDefault},
    {ThreeCompartmentRegion::elbow, "elbow", 0.00912, 0.00094, kRestMultiplierDefault},
    {ThreeCompartmentRegion::knee, "knee", 0.01500, 0.00149, kRestMultiplierDefault},
    {ThreeCompartmentRegion::trunk, "trunk", 0.00755, 0.00075, kRestMultiplierDefault},
    {ThreeCompartmentRegion::hand_grip, "hand_grip", 0.00980, 0.00064, kRestMultiplierHandGrip},
    {ThreeCompartmentRegion::ankle, "ankle", 0.00589, 0.00058, kRestMultiplierDefault},
}};

// The published parameters of a region (r included; the plain 3CC ignores it).
[[nodiscard]] inline ThreeCompartmentParameters three_compartment_parameters(ThreeCompartmentRegion region) {
  for (const auto& entry : kThreeCompartmentRegions) {
    if (entry.region == region) {
      return {entry.fatigue_rate_per_s, entry.recovery_rate_per_s, entry.rest_recovery_multiplier,
              kControllerGainPerS, kControllerGainPerS};
    }
  }
  throw std::invalid_argument("three_compartment_parameters: unknown region");
}

// Region by its table name ("shoulder", "elbow", "knee", "trunk", "hand_grip", "ankle"); throws
// std::invalid_argument listing the valid names otherwise.
[[nodiscard]] inline ThreeCompartmentRegion three_compartment_region(std::string_view name) {
  std::string valid;
  for (const auto& entry : kThreeCompartmentRegions) {
    if (entry.name == name) return entry.region;
    valid += valid.empty() ? "" : ", ";
    valid += entry.name;
  }
  throw std::invalid_argument("unknown three-compartment region '" + std::string(name) +
                              "'; expected one of: " + valid);
}

// Throws std::invalid_argument unless F, R, r, L_D and L_R are all finite and > 0.
inline void validate(const ThreeCompartmentParameters& p) {
  const auto require_positive = [](double value, const char* what) {
    if (!std::isfinite(value) || value <= 0.0) {
      throw std::invalid_argument(std::string("three-compartment parameter ") + what +
                                  " must be finite and > 0");
    }
  };
  require_positive(p.fatigue_rate_per_s, "F (s^-1)");
  require_positive(p.recovery_rate_per_s, "R (s^-1)");
  require_positive(p.rest_recovery_multiplier, "r");
  require_positive(p.development_gain_per_s, "L_D (s^-1)");
  require_positive(p.relaxation_gain_per_s, "L_R (s^-1)");
}

}  // namespace ergopop::models
