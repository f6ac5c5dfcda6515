#pragma once
// Names of the reported percentiles in outputs: "p1", "p5", …, "p99" (engine::kReportPercentiles).
#include <cmath>
#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "engine/report_percentiles.hpp"

namespace ergopop::reports {

inline std::string percentile_key(std::size_t index) {
  return fmt::format("p{}", std::lround(engine::kReportPercentiles[index] * 100.0));
}

}  // namespace ergopop::reports
