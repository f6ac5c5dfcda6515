#pragma once
// The ages Harbo, Brincks & Andersen 2012 (models/harbo_2012_strength.hpp) measured: 178 healthy adults,
// 93 men and 85 women aged 15 to 83 years (the article's title and abstract give the 178; the split and the
// age range as read in a secondary compilation of joint-strength sources quoting the article,
// docs/sources.md). Its equations are linear in age; outside the measured ages the age term is evaluated at
// the range's edge (the age clamped), so a published strength law (models/published_strength_law.hpp) neither
// extrapolates the trend nor its bound on Anderson 2007's strength; the run notes say what share of the
// workers is outside (studies/pipeline/published_strength_notes.hpp).
namespace ergopop::models {

inline constexpr double kHarbo2012YoungestAgeYears = 15.0;
inline constexpr double kHarbo2012OldestAgeYears = 83.0;

}  // namespace ergopop::models
