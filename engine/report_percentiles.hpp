#pragma once
// The percentiles every population table reports (docs/architecture.md, "What flows through it"), as
// probabilities.
#include <array>

namespace ergopop::engine {

inline constexpr std::array<double, 9> kReportPercentiles = {0.01, 0.05, 0.10, 0.25, 0.50,
                                                             0.75, 0.90, 0.95, 0.99};

// One value per report percentile, in the order of kReportPercentiles.
using ReportQuantiles = std::array<double, kReportPercentiles.size()>;

}  // namespace ergopop::engine
