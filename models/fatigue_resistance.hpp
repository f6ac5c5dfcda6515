#pragma once
// Fatigue resistance m (minutes; m = 1/k of the Ma model) per muscle group: the defaults of the
// paper's Table "Fatigue resistance m̄ for different muscle groups" (Ma, Chablat, Bennis et al.),
// each the mean and sample SD of the m regressed from that group's published MET models.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ergopop::models {

enum class MuscleGroup { general, shoulder, elbow, hip_back };

inline constexpr std::array<MuscleGroup, 4> kAllMuscleGroups = {MuscleGroup::general, MuscleGroup::shoulder,
                                                                MuscleGroup::elbow, MuscleGroup::hip_back};

// Mean and standard deviation of the fatigue resistance in a population, minutes.
struct FatigueResistance {
  double mean_min = 0.0;
  double sd_min = 0.0;
};

// The paper's table, in minutes. It also states how many MET models each row pools:
// "6 general MET models, 6 elbow models, 5 shoulder models, and 6 hip/back models".
struct PublishedFatigueResistance {
  MuscleGroup group;
  FatigueResistance resistance;
  int model_count;
};

inline constexpr std::array<PublishedFatigueResistance, 4> kPaperFatigueResistance = {{
    {MuscleGroup::general, {0.8135, 0.2320}, 6},
    {MuscleGroup::shoulder, {0.7562, 0.4347}, 5},
    {MuscleGroup::elbow, {0.8609, 0.4079}, 6},
    {MuscleGroup::hip_back, {1.9701, 1.1476}, 6},
}};

// Canonical lower-case key of a group, as used in study files and reports.
inline constexpr std::string_view to_string(MuscleGroup group) {
  switch (group) {
    case MuscleGroup::general:
      return "general";
    case MuscleGroup::shoulder:
      return "shoulder";
    case MuscleGroup::elbow:
      return "elbow";
    case MuscleGroup::hip_back:
      return "hip/back";
  }
  return "unknown";
}

// Parses "general", "shoulder", "elbow", "hip/back" (also "hip_back", "hip", the paper's own row
// label); anything else is an error naming the accepted keys.
inline MuscleGroup parse_muscle_group(std::string_view key) {
  for (const MuscleGroup group : kAllMuscleGroups) {
    if (key == to_string(group)) return group;
  }
  if (key == "hip_back" || key == "hip") return MuscleGroup::hip_back;
  throw std::invalid_argument("unknown muscle group '" + std::string(key) +
                              "': expected one of general, shoulder, elbow, hip/back");
}

// Default fatigue resistance of a group: the paper's table row.
inline constexpr FatigueResistance default_fatigue_resistance(MuscleGroup group) {
  for (const PublishedFatigueResistance& row : kPaperFatigueResistance) {
    if (row.group == group) return row.resistance;
  }
  return {};
}

}  // namespace ergopop::models
