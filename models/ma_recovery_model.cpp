#include "models/ma_recovery_model.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "models/ma_endurance.hpp"
#include "models/ma_fatigue.hpp"
#include "models/ma_fatigue_model.hpp"
#include "models/output_times.hpp"

namespace ergopop::models {
namespace {

void require_recovery_rate(double recovery_rate_per_min) {
  if (!std::isfinite(recovery_rate_per_min) || recovery_rate_per_min < 0.0) {
    throw std::invalid_argument("recovery rate R must be finite and ≥ 0 per minute, got " +
                                std::to_string(recovery_rate_per_min));
  }
}

void require_duration(double duration_s, const char* what) {
  if (!std::isfinite(duration_s) || duration_s < 0.0) {
    throw std::invalid_argument(std::string(what) + " must be finite and ≥ 0 s, got " +
                                std::to_string(duration_s));
  }
}

}  // namespace

namespace ma_recovery {

double capacity_after_rest(double c0, double rest_s, double recovery_rate_per_min) {
  require_recovery_rate(recovery_rate_per_min);
  require_duration(rest_s, "rest duration");
  return 1.0 - (1.0 - c0) * std::exp(-recovery_rate_per_min * rest_s / ma::kSecondsPerMinute);
}

double cyclic_work_start_capacity(double relative_load, double work_s, double rest_s,
                                  double fatigue_resistance_min, double recovery_rate_per_min) {
  ma::require_finite(relative_load, "relative load f");
  if (relative_load < 0.0) throw std::invalid_argument("relative load f must be ≥ 0");
  ma::require_resistance(fatigue_resistance_min);
  require_recovery_rate(recovery_rate_per_min);
  require_duration(work_s, "work duration");
  require_duration(rest_s, "rest duration");
  const double a = std::exp(-relative_load * work_s / (fatigue_resistance_min * ma::kSecondsPerMinute));
  const double b = std::exp(-recovery_rate_per_min * rest_s / ma::kSecondsPerMinute);
  // a b = 1 only if the cycle neither fatigues nor recovers: the capacity then stays fresh.
  if (a * b >= 1.0) return 1.0;
  return (1.0 - b) / (1.0 - a * b);
}

}  // namespace ma_recovery

MaRecoveryModel::MaRecoveryModel(double fatigue_resistance_min, double recovery_rate_per_min)
    : fatigue_resistance_min_(fatigue_resistance_min), recovery_rate_per_min_(recovery_rate_per_min) {
  ma::require_resistance(fatigue_resistance_min_);
  require_recovery_rate(recovery_rate_per_min_);
}

double MaRecoveryModel::evolve(double c0, double f, double elapsed_s) const {
  if (f > 0.0) return c0 * std::exp(-f * elapsed_s / (fatigue_resistance_min_ * ma::kSecondsPerMinute));
  return 1.0 - (1.0 - c0) * std::exp(-recovery_rate_per_min_ * elapsed_s / ma::kSecondsPerMinute);
}

void MaRecoveryModel::capacity(LoadHistory history, std::span<const double> times_s,
                               std::span<double> out) const {
  validate_load_history(history);
  validate_output_times(times_s, out.size());
  // Walk segments and ascending times together, carrying the capacity at the current segment's start.
  std::size_t segment = 0;
  double segment_start_s = 0.0;
  double capacity_at_start = 1.0;
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    const double t = times_s[i];
    while (segment + 1 < history.size() && t > segment_start_s + history[segment].duration_s) {
      capacity_at_start =
          evolve(capacity_at_start, history[segment].relative_load, history[segment].duration_s);
      segment_start_s += history[segment].duration_s;
      ++segment;
    }
    // Past the last segment's end its load continues (FatigueModel contract); no history is rest.
    const double f = history.empty() ? 0.0 : history[segment].relative_load;
    out[i] = evolve(capacity_at_start, f, t - segment_start_s);
  }
}

double MaRecoveryModel::endurance_s(LoadHistory history) const {
  validate_load_history(history);
  return ma_endurance_s(
      history, fatigue_resistance_min_ * ma::kSecondsPerMinute,
      [this](double capacity, double f, double duration_s) { return evolve(capacity, f, duration_s); });
}

}  // namespace ergopop::models
