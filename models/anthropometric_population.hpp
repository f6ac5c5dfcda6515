#pragma once
// Stature and body-mass percentiles of working populations, per sex: data, with their source.
//
// Source: the 5th/50th/95th percentile sets of the University of Michigan 3D Static Strength
// Prediction Program (3DSSPP), read in its source file AnthroPercentiles.h (public mirror
// github.com/SammyEngima/3DSSPP, commit 1240f5c1). The file names the population "NHANES II"
// (US civilian adults) and keeps four sets, each dated by a comment:
//   * "OLD NHANES" values, retired on Feb. 4, 2005 and kept "for archival purposes only";
//   * an undated set that follows them (in use, by the file's order, from 2005 to 2010);
//   * "new values from Chuck 2/8/2010";
//   * "new values from Chuck 2/24/2016", the set 3DSSPP uses by default.
// Printed in cm and kg; stored here in SI (m, kg) through from_cm() so the printed digits stay
// visible.
//
// 3DSSPP itself treats stature and weight as normal: its population dialog converts mean and SD
// to the 5th/95th percentiles as mean ∓ 1.64485·SD (Dg_PopulationEdit.cpp). The printed stature
// percentiles are nearly symmetric about the median (within 0.8 cm); the masses are not (the
// 95th is 4 to 22 kg further from the median than the 5th), so normal_fit() of a mass is a
// simplification that lognormal_fit() reduces but does not remove.
#include <span>
#include <string_view>

#include "models/sex.hpp"

namespace ergopop::models {

struct PercentileTriple {
  double p5 = 0.0;
  double p50 = 0.0;
  double p95 = 0.0;
};

struct SexAnthropometry {
  PercentileTriple stature_m;
  PercentileTriple mass_kg;
};

struct AnthropometricSet {
  std::string_view name;        // key a study file uses, e.g. "3dsspp_2016"
  std::string_view provenance;  // citation for reports
  SexAnthropometry male;
  SexAnthropometry female;
};

constexpr double from_cm(double centimetres) { return centimetres / 100.0; }

inline constexpr std::string_view k3dssppSource =
    "3DSSPP (University of Michigan Center for Ergonomics), AnthroPercentiles.h, population \"NHANES II\"";

inline constexpr AnthropometricSet k3dssppLegacyNhanes{
    "3dsspp_legacy_nhanes",
    "3DSSPP (University of Michigan Center for Ergonomics), AnthroPercentiles.h: \"OLD NHANES\" values "
    "(NHANES II), retired Feb. 4, 2005",
    {{from_cm(164.5), from_cm(175.9), from_cm(187.1)}, {58.5, 78.9, 103.2}},
    {{from_cm(151.4), from_cm(162.2), from_cm(172.8)}, {47.7, 62.5, 95.3}},
};

inline constexpr AnthropometricSet k3dsspp2005{
    "3dsspp_2005",
    "3DSSPP (University of Michigan Center for Ergonomics), AnthroPercentiles.h: the undated set between the "
    "Feb. 2005 and Feb. 2010 entries (population \"NHANES II\")",
    {{from_cm(163.5), from_cm(175.5), from_cm(187.7)}, {59.7, 80.0, 110.8}},
    {{from_cm(150.4), from_cm(161.7), from_cm(173.1)}, {47.9, 65.6, 102.5}},
};

inline constexpr AnthropometricSet k3dsspp2010{
    "3dsspp_2010",
    "3DSSPP (University of Michigan Center for Ergonomics), AnthroPercentiles.h: \"new values from Chuck "
    "2/8/2010\" (population \"NHANES II\")",
    {{from_cm(162.0), from_cm(175.1), from_cm(187.9)}, {60.1, 83.9, 126.2}},
    {{from_cm(149.9), from_cm(161.6), from_cm(172.7)}, {50.3, 72.7, 115.0}},
};

inline constexpr AnthropometricSet k3dsspp2016{
    "3dsspp_2016",
    "3DSSPP (University of Michigan Center for Ergonomics), AnthroPercentiles.h: \"new values from Chuck "
    "2/24/2016\", the program's default (population \"NHANES II\")",
    {{from_cm(163.64), from_cm(176.36), from_cm(188.34)}, {62.32, 86.36, 125.02}},
    {{from_cm(151.44), from_cm(162.72), from_cm(173.76)}, {50.84, 72.08, 115.08}},
};

// Every set above, oldest first.
std::span<const AnthropometricSet> anthropometric_sets();

// The set called `name`; throws std::invalid_argument listing the known names otherwise.
const AnthropometricSet& anthropometric_set(std::string_view name);

const SexAnthropometry& for_sex(const AnthropometricSet& set, Sex sex);

// Stature–mass correlation within one sex. ASSUMPTION, not a sourced figure: no printed
// coefficient could be confirmed (the US Army's 1988 anthropometric survey published one in
// Cheverud et al., 1990, "Correlation coefficients and regression equations", but its tables were
// not readable here). 0.5 is a round value chosen for adult stature and weight; a study may
// override it, and reports must say which value they used.
inline constexpr double kAssumedStatureMassCorrelation = 0.5;

// The paper's reference body: a 50th-percentile man. The paper prints no stature or mass; the
// project takes the medians of 3DSSPP's NHANES II set (175.9 cm, 78.9 kg), the set of the
// Chaffin, Andersson & Martin (1999) book the paper cites for its body tables. It is the default
// of `ergopop body` and the reference body of the shipped studies.
struct ReferenceBody {
  double stature_m;
  double mass_kg;
};
// 1.759 m as the shipped studies write it (reference_body): from_cm(175.9) is 1.7590000000000001, one ulp
// away, which the defaults of `ergopop body`, `strength` and `torques` would otherwise print and use.
inline constexpr ReferenceBody kProjectReferenceMale{1.759, k3dssppLegacyNhanes.male.mass_kg.p50};
static_assert(kProjectReferenceMale.stature_m - k3dssppLegacyNhanes.male.stature_m.p50 < 1e-12 &&
              k3dssppLegacyNhanes.male.stature_m.p50 - kProjectReferenceMale.stature_m < 1e-12);

// Normal law matching a percentile triple as 3DSSPP does: mean = 50th percentile,
// SD = (95th − 5th) / (2·z₀.₉₅).
struct NormalFit {
  double mean = 0.0;
  double sd = 0.0;
};
NormalFit normal_fit(const PercentileTriple& percentiles);

// Lognormal law matching the same triple: ln X normal with mean ln(50th) and
// SD (ln 95th − ln 5th) / (2·z₀.₉₅). Needs all three percentiles > 0 (else std::invalid_argument).
struct LognormalFit {
  double log_mean = 0.0;
  double log_sd = 0.0;
};
LognormalFit lognormal_fit(const PercentileTriple& percentiles);

}  // namespace ergopop::models
