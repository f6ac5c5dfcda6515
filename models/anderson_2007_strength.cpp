#include "models/anderson_2007_strength.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace ergopop::models {

namespace {

using Table = std::array<std::array<std::array<Anderson2007Parameters, kAnderson2007AgeGroups>, kSexCount>,
                         kAnderson2007ActionCount>;

// Anderson, Madigan & Nussbaum 2007, Table 3, as RBDL carries it (Millard2016TorqueMuscle.cc,
// Anderson2007Table3Mean and Anderson2007Table3Std): c1 per m·g·h, c2 1/rad, c3 rad, c4 and c5 rad/s, c6
// dimensionless, b1 and b2 N·m, k1 and k2 1/rad. RBDL's rows are ordered joint, direction, sex, age; here
// they are grouped [action][sex][age group].
// [action][sex][age group], actions in kAnderson2007Actions order; {c1, c2, c3, c4, c5, c6, b1, k1, b2, k2}.
constexpr Table kTable3Mean = {{
    {{
        {{
            {0.161, 0.958, 0.932, 1.578, 3.19, 0.242, -1.21, -6.351, 0.476,
             5.91},  // hip extension, male, 18-25
            {0.171, 0.922, 1.176, 1.601, 3.236, 0.32, -2.16, -8.073, 0.108,
             4.593},  // hip extension, male, 55-65
            {0.144, 0.896, 1.125, 1.561, 3.152, 0.477, -2.671, -7.85, 0.092,
             5.192},  // hip extension, male, >65
        }},
        {{
            {0.181, 0.697, 1.242, 1.567, 3.164, 0.164, -1.753, -6.358, 0.239,
             3.872},  // hip extension, female, 18-25
            {0.14, 0.83, 1.241, 1.444, 2.919, 0.317, -1.361, -7.128, 0.013,
             6.479},  // hip extension, female, 55-65
            {0.138, 0.707, 1.542, 1.613, 3.256, 0.36, -0.758, -7.545, 0.018,
             6.061},  // hip extension, female, >65
        }},
    }},
    {{
        {{
            {0.113, 0.738, -0.214, 2.095, 4.267, 0.218, 1.21, -6.351, -0.476,
             5.91},  // hip flexion, male, 18-25
            {0.107, 0.712, -0.192, 2.038, 4.145, 0.206, 2.16, -8.073, -0.108,
             4.593},  // hip flexion, male, 55-65
            {0.101, 0.762, -0.269, 1.875, 3.819, 0.296, 2.671, -7.85, -0.092,
             5.192},  // hip flexion, male, >65
        }},
        {{
            {0.127, 0.65, -0.35, 2.136, 4.349, 0.156, 1.753, -6.358, -0.239,
             3.872},  // hip flexion, female, 18-25
            {0.091, 0.812, -0.196, 2.145, 4.366, 0.186, 1.361, -7.128, -0.013,
             6.479},  // hip flexion, female, 55-65
            {0.081, 0.625, -0.422, 2.084, 4.245, 0.196, 0.758, -7.545, -0.018,
             6.061},  // hip flexion, female, >65
        }},
    }},
    {{
        {{
            {0.163, 1.258, 1.133, 1.517, 3.952, 0.095, 0, 0, -6.25, -4.521},   // knee extension, male, 18-25
            {0.156, 1.225, 1.173, 1.518, 3.954, 0.266, 0, 0, -12.83, -5.127},  // knee extension, male, 55-65
            {0.137, 1.31, 1.067, 1.141, 3.152, 0.386, 0, 0, -10.519, -5.662},  // knee extension, male, >65
        }},
        {{
            {0.159, 1.187, 1.274, 1.393, 3.623, 0.173, 0, 0, -8.033, -5.25},  // knee extension, female, 18-25
            {0.128, 1.286, 1.141, 1.332, 3.469, 0.233, 0, 0, -6.576,
             -4.466},                                                       // knee extension, female, 55-65
            {0.124, 1.347, 1.14, 1.066, 2.855, 0.464, 0, 0, -8.8, -6.763},  // knee extension, female, >65
        }},
    }},
    {{
        {{
            {0.087, 0.869, 0.522, 2.008, 5.233, 0.304, 0, 0, 6.25, -4.521},    // knee flexion, male, 18-25
            {0.081, 0.986, 0.523, 1.83, 4.777, 0.23, 0, 0, 12.83, -5.127},     // knee flexion, male, 55-65
            {0.069, 0.838, 0.437, 1.718, 4.476, 0.414, 0, 0, 10.519, -5.662},  // knee flexion, male, >65
        }},
        {{
            {0.08, 0.873, 0.635, 1.698, 4.412, 0.175, 0, 0, 8.033, -5.25},  // knee flexion, female, 18-25
            {0.06, 0.967, 0.402, 1.693, 4.41, 0.349, 0, 0, 6.576, -4.466},  // knee flexion, female, 55-65
            {0.06, 0.897, 0.445, 1.121, 2.922, 0.389, 0, 0, 8.8, -6.763},   // knee flexion, female, >65
        }},
    }},
    {{
        {{
            {0.095, 1.391, 0.408, 0.987, 3.558, 0.295, -0.0005781, -5.819, 0.967,
             6.09},  // ankle plantarflexion, male, 18-25
            {0.114, 1.444, 0.551, 0.593, 2.128, 0.35, -0.001311, -10.943, 0.377,
             8.916},  // ankle plantarflexion, male, 55-65
            {0.106, 1.465, 0.498, 0.49, 1.767, 0.571, -5.693e-05, -21.088, 0.488,
             7.309},  // ankle plantarflexion, male, >65
        }},
        {{
            {0.104, 1.399, 0.424, 0.862, 3.109, 0.189, -0.005218, -4.875, 0.47,
             6.425},  // ankle plantarflexion, female, 18-25
            {0.093, 1.504, 0.381, 0.86, 3.126, 0.349, -2.888e-05, -17.189, 0.523,
             7.888},  // ankle plantarflexion, female, 55-65
            {0.125, 1.299, 0.58, 0.587, 1.819, 0.348, -2.35e-05, -12.567, 0.331,
             6.629},  // ankle plantarflexion, female, >65
        }},
    }},
    {{
        {{
            {0.033, 1.51, -0.187, 0.699, 1.94, 0.828, 0.0005781, -5.819, -0.967,
             6.09},  // ankle dorsiflexion, male, 18-25
            {0.028, 1.293, -0.284, 0.634, 1.759, 0.999, 0.001311, -10.943, -0.377,
             8.916},  // ankle dorsiflexion, male, 55-65
            {0.029, 1.419, -0.174, 0.561, 1.558, 1.198, 5.693e-05, -21.088, -0.488,
             7.309},  // ankle dorsiflexion, male, >65
        }},
        {{
            {0.027, 1.079, -0.302, 0.864, 2.399, 0.771, 0.005218, -4.875, -0.47,
             6.425},  // ankle dorsiflexion, female, 18-25
            {0.024, 1.308, -0.254, 0.596, 1.654, 1.006, 2.888e-05, -17.189, -0.523,
             7.888},  // ankle dorsiflexion, female, 55-65
            {0.022, 1.096, -0.369, 0.458, 1.242, 1.401, 2.35e-05, -12.567, -0.331,
             6.629},  // ankle dorsiflexion, female, >65
        }},
    }},
}};

// [action][sex][age group], actions in kAnderson2007Actions order; {c1, c2, c3, c4, c5, c6, b1, k1, b2, k2}.
constexpr Table kTable3Sd = {{
    {{
        {{
            {0.049, 0.201, 0.358, 0.286, 0.586, 0.272, 0.66, 0.97, 0.547,
             4.955},  // hip extension, male, 18-25
            {0.043, 0.155, 0.195, 0.306, 0.622, 0.189, 1.297, 2.701, 0.091,
             0.854},  // hip extension, male, 55-65
            {0.039, 0.124, 0.077, 0.184, 0.372, 0.368, 0.271, 3.402, 0.111,
             1.691},  // hip extension, male, >65
        }},
        {{
            {0.047, 0.13, 0.418, 0.268, 0.542, 0.175, 1.93, 2.828, 0.292,
             1.895},  // hip extension, female, 18-25
            {0.032, 0.246, 0.365, 0.223, 0.45, 0.14, 1.294, 2.541, 0.02,
             2.924},  // hip extension, female, 55-65
            {0.003, 0.173, 0.279, 0.135, 0.273, 0.237, 0.613, 0.741, 0.031,
             2.265},  // hip extension, female, >65
        }},
    }},
    {{
        {{
            {0.025, 0.217, 0.245, 0.489, 0.995, 0.225, 0.66, 0.97, 0.547, 4.955},  // hip flexion, male, 18-25
            {0.02, 0.248, 0.274, 0.318, 0.652, 0.088, 1.297, 2.701, 0.091,
             0.854},  // hip flexion, male, 55-65
            {0.025, 0.151, 0.234, 0.164, 0.335, 0.102, 0.271, 3.402, 0.111, 1.691},  // hip flexion, male, >65
        }},
        {{
            {0.033, 0.178, 0.232, 0.345, 0.702, 0.179, 1.93, 2.828, 0.292,
             1.895},  // hip flexion, female, 18-25
            {0.016, 0.244, 0.209, 0.375, 0.765, 0.262, 1.294, 2.541, 0.02,
             2.924},  // hip flexion, female, 55-65
            {0.008, 0.062, 0.214, 0.321, 0.654, 0.28, 0.613, 0.741, 0.031,
             2.265},  // hip flexion, female, >65
        }},
    }},
    {{
        {{
            {0.04, 0.073, 0.073, 0.593, 1.546, 0.171, 0, 0, 2.617, 0.553},  // knee extension, male, 18-25
            {0.031, 0.063, 0.048, 0.363, 0.947, 0.06, 0, 0, 2.541, 2.148},  // knee extension, male, 55-65
            {0.017, 0.127, 0.024, 0.046, 0.04, 0.124, 0, 0, 1.896, 1.517},  // knee extension, male, >65
        }},
        {{
            {0.028, 0.084, 0.181, 0.38, 0.989, 0.27, 0, 0, 3.696, 1.512},    // knee extension, female, 18-25
            {0.016, 0.094, 0.077, 0.319, 0.832, 0.133, 0, 0, 1.958, 1.63},   // knee extension, female, 55-65
            {0.018, 0.044, 0.124, 0.128, 0.221, 0.129, 0, 0, 6.141, 0.742},  // knee extension, female, >65
        }},
    }},
    {{
        {{
            {0.015, 0.163, 0.317, 1.364, 3.554, 0.598, 0, 0, 2.617, 0.553},  // knee flexion, male, 18-25
            {0.017, 0.138, 0.212, 0.795, 2.067, 0.094, 0, 0, 2.541, 2.148},  // knee flexion, male, 55-65
            {0.022, 0.084, 0.357, 0.716, 1.866, 0.201, 0, 0, 1.896, 1.517},  // knee flexion, male, >65
        }},
        {{
            {0.015, 0.191, 0.287, 0.825, 2.139, 0.319, 0, 0, 3.696, 1.512},  // knee flexion, female, 18-25
            {0.015, 0.21, 0.273, 0.718, 1.871, 0.143, 0, 0, 1.958, 1.63},    // knee flexion, female, 55-65
            {0.005, 0.145, 0.21, 0.052, 0.135, 0.078, 0, 0, 6.141, 0.742},   // knee flexion, female, >65
        }},
    }},
    {{
        {{
            {0.022, 0.089, 0.083, 0.595, 2.144, 0.214, 0.001193, 7.384, 0.323,
             1.196},  // ankle plantarflexion, male, 18-25
            {0.029, 0.136, 0.103, 0.165, 0.578, 0.133, 0.003331, 10.291, 0.403,
             3.119},  // ankle plantarflexion, male, 55-65
            {0.035, 0.136, 0.132, 0.262, 0.944, 0.313, 3.164e-05, 1.786, 0.258,
             0.902},  // ankle plantarflexion, male, >65
        }},
        {{
            {0.034, 0.19, 0.186, 0.487, 1.76, 0.213, 0.01135, 6.77, 0.328,
             1.177},  // ankle plantarflexion, female, 18-25
            {0.026, 0.235, 0.143, 0.448, 1.613, 0.27, 3.562e-05, 7.848, 0.394,
             1.141},  // ankle plantarflexion, female, 55-65
            {0.006, 0.095, 0.115, 0.258, 0.423, 0.158, 2.535e-05, 10.885, 0.247,
             2.186},  // ankle plantarflexion, female, >65
        }},
    }},
    {{
        {{
            {0.005, 0.19, 0.067, 0.108, 0.301, 0.134, 0.001193, 7.384, 0.323,
             1.196},  // ankle dorsiflexion, male, 18-25
            {0.005, 0.479, 0.178, 0.216, 0.601, 0.214, 0.003331, 10.291, 0.403,
             3.119},  // ankle dorsiflexion, male, 55-65
            {0.002, 0.195, 0.056, 0.188, 0.521, 0.29, 3.164e-05, 1.786, 0.258,
             0.902},  // ankle dorsiflexion, male, >65
        }},
        {{
            {0.006, 0.271, 0.171, 0.446, 1.236, 0.206, 0.01135, 6.77, 0.328,
             1.177},  // ankle dorsiflexion, female, 18-25
            {0.002, 0.339, 0.133, 0.148, 0.41, 0.284, 3.562e-05, 7.848, 0.394,
             1.141},  // ankle dorsiflexion, female, 55-65
            {0.003, 0.297, 0.109, 0.089, 0.213, 0.427, 2.535e-05, 10.885, 0.247,
             2.186},  // ankle dorsiflexion, female, >65
        }},
    }},
}};

std::optional<std::size_t> action_row(JointAction action) {
  for (std::size_t i = 0; i < kAnderson2007ActionCount; ++i)
    if (kAnderson2007Actions[i] == action) return i;
  return std::nullopt;
}

std::size_t group_index(Anderson2007AgeGroup group) { return static_cast<std::size_t>(group); }

std::optional<Anderson2007Parameters> lookup(const Table& table, JointAction action, Sex sex,
                                             Anderson2007AgeGroup group) {
  const std::optional<std::size_t> row = action_row(action);
  if (!row) return std::nullopt;
  return table[*row][static_cast<std::size_t>(sex_index(sex))][group_index(group)];
}

const Anderson2007Parameters& entry(const Table& table, JointAction action, Sex sex, std::size_t group) {
  const std::optional<std::size_t> row = action_row(action);
  if (!row)
    throw std::invalid_argument("anderson_2007 has no strength for '" + std::string(to_string(action)) +
                                "': it covers hip, knee and ankle flexion and extension only");
  return table[*row][static_cast<std::size_t>(sex_index(sex))][group];
}

}  // namespace

std::optional<Anderson2007Parameters> anderson_2007_mean(JointAction action, Sex sex,
                                                         Anderson2007AgeGroup group) {
  return lookup(kTable3Mean, action, sex, group);
}

std::optional<Anderson2007Parameters> anderson_2007_sd(JointAction action, Sex sex,
                                                       Anderson2007AgeGroup group) {
  return lookup(kTable3Sd, action, sex, group);
}

bool anderson_2007_has(JointAction action) { return action_row(action).has_value(); }

Anderson2007AgeBlend anderson_2007_age_blend(double age_years) noexcept {
  const auto& ages = kAnderson2007GroupMidAgeYears;
  Anderson2007AgeBlend blend;
  if (!(age_years > ages.front())) return blend;  // also NaN: the youngest group
  if (age_years >= ages.back()) {
    blend.lower = blend.upper = kAnderson2007AgeGroups - 1;
    return blend;
  }
  while (age_years > ages[blend.lower + 1]) ++blend.lower;
  blend.upper = blend.lower + 1;
  blend.upper_weight = (age_years - ages[blend.lower]) / (ages[blend.upper] - ages[blend.lower]);
  return blend;
}

double anderson_2007_angle_factor(const Anderson2007Parameters& p, double angle_rad) {
  const double factor = std::cos(p.c2 * (angle_rad - p.c3_rad));
  // Beyond ±π/(2·c2) from the peak the cosine model would pull; the muscle then gives nothing. Past a
  // full period it would rise again, which the article's range of motion never reaches.
  return std::abs(p.c2 * (angle_rad - p.c3_rad)) >= std::numbers::pi / 2.0 || factor < 0.0 ? 0.0 : factor;
}

double anderson_2007_velocity_factor(const Anderson2007Parameters& p, double velocity_rad_s) {
  if (!(velocity_rad_s > 0.0)) return 1.0;  // isometric, and eccentric (see the header)
  const double c4 = p.c4_rad_s;
  const double c5 = p.c5_rad_s;
  const double numerator = 2.0 * c4 * c5 + velocity_rad_s * (c5 - 3.0 * c4);
  const double denominator = 2.0 * c4 * c5 + velocity_rad_s * (2.0 * c5 - 4.0 * c4);
  if (numerator <= 0.0 || denominator <= 0.0) return 0.0;  // beyond the maximum shortening speed
  return numerator / denominator;
}

double anderson_2007_passive_nm(const Anderson2007Parameters& p, double angle_rad) {
  double passive_nm = 0.0;
  if (p.b1_nm > 0.0) passive_nm += p.b1_nm * std::exp(p.k1_per_rad * angle_rad);
  if (p.b2_nm > 0.0) passive_nm += p.b2_nm * std::exp(p.k2_per_rad * angle_rad);
  return passive_nm;
}

Anderson2007Level anderson_2007_level(JointAction action, Sex sex, double age_years) {
  const Anderson2007AgeBlend blend = anderson_2007_age_blend(age_years);
  const double w = blend.upper_weight;
  const Anderson2007Parameters& mean_lo = entry(kTable3Mean, action, sex, blend.lower);
  const Anderson2007Parameters& mean_hi = entry(kTable3Mean, action, sex, blend.upper);
  const Anderson2007Parameters& sd_lo = entry(kTable3Sd, action, sex, blend.lower);
  const Anderson2007Parameters& sd_hi = entry(kTable3Sd, action, sex, blend.upper);
  return {(1.0 - w) * mean_lo.c1 + w * mean_hi.c1, (1.0 - w) * sd_lo.c1 + w * sd_hi.c1};
}

Anderson2007Strength anderson_2007_strength(JointAction action, Sex sex, double age_years, double stature_m,
                                            double mass_kg, double angle_rad, double velocity_rad_s) {
  if (!std::isfinite(stature_m) || stature_m <= 0.0 || !std::isfinite(mass_kg) || mass_kg <= 0.0)
    throw std::invalid_argument("anderson_2007 strength needs a positive stature and mass, got " +
                                std::to_string(stature_m) + " m and " + std::to_string(mass_kg) + " kg");
  const Anderson2007AgeBlend blend = anderson_2007_age_blend(age_years);
  const double body_nm = mass_kg * kAnderson2007GravityM_S2 * stature_m;
  Anderson2007Strength out;
  for (const auto& [group, weight] :
       {std::pair{blend.lower, 1.0 - blend.upper_weight}, std::pair{blend.upper, blend.upper_weight}}) {
    const Anderson2007Parameters& mean = entry(kTable3Mean, action, sex, group);
    const double scale_nm = body_nm * anderson_2007_angle_factor(mean, angle_rad) *
                            anderson_2007_velocity_factor(mean, velocity_rad_s);
    out.active_mean_nm += weight * mean.c1 * scale_nm;
    out.active_sd_nm += weight * entry(kTable3Sd, action, sex, group).c1 * scale_nm;
    out.passive_nm += weight * anderson_2007_passive_nm(mean, angle_rad);
  }
  return out;
}

}  // namespace ergopop::models
