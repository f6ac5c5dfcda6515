#include "models/ma_fatigue_model.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "models/ma_endurance.hpp"
#include "models/ma_fatigue.hpp"
#include "models/output_times.hpp"

namespace ergopop::models {

void validate_load_history(LoadHistory history) {
  for (std::size_t i = 0; i < history.size(); ++i) {
    const LoadSegment& segment = history[i];
    if (!std::isfinite(segment.duration_s) || segment.duration_s < 0.0) {
      throw std::invalid_argument("load segment " + std::to_string(i) + ": duration " +
                                  std::to_string(segment.duration_s) +
                                  " s; expected a finite duration ≥ 0 s");
    }
    if (!std::isfinite(segment.relative_load) || segment.relative_load < 0.0) {
      throw std::invalid_argument("load segment " + std::to_string(i) + ": relative load " +
                                  std::to_string(segment.relative_load) +
                                  "; expected a finite fraction of MVC ≥ 0");
    }
  }
}

MaFatigueModel::MaFatigueModel(double fatigue_resistance_min)
    : fatigue_resistance_min_(fatigue_resistance_min) {
  ma::require_resistance(fatigue_resistance_min_);
}

void MaFatigueModel::capacity(LoadHistory history, std::span<const double> times_s,
                              std::span<double> out) const {
  validate_load_history(history);
  validate_output_times(times_s, out.size());
  const double scale_s = fatigue_resistance_min_ * ma::kSecondsPerMinute;
  // Walk the segments and the (ascending) times together, carrying ∫f du up to each segment start.
  std::size_t segment = 0;
  double segment_start_s = 0.0;
  double integral_at_start = 0.0;
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    const double t = times_s[i];
    while (segment + 1 < history.size() && t > segment_start_s + history[segment].duration_s) {
      integral_at_start += history[segment].relative_load * history[segment].duration_s;
      segment_start_s += history[segment].duration_s;
      ++segment;
    }
    // Past the last segment's end the last load continues (interface contract).
    const double load = history.empty() ? 0.0 : history[segment].relative_load;
    out[i] = std::exp(-(integral_at_start + load * (t - segment_start_s)) / scale_s);
  }
}

double MaFatigueModel::endurance_s(LoadHistory history) const {
  validate_load_history(history);
  const double scale_s = fatigue_resistance_min_ * ma::kSecondsPerMinute;
  return ma_endurance_s(history, scale_s, [scale_s](double capacity, double f, double duration_s) {
    return capacity * std::exp(-f * duration_s / scale_s);
  });
}

}  // namespace ergopop::models
