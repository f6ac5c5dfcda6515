#pragma once
// The times at which a task's outcomes are reported: 0, Δ, 2Δ, … up to and including the task's
// duration T (T is appended when the reporting interval Δ does not divide it).
#include <vector>

#include "studies/input/study.hpp"

namespace ergopop::studies {

[[nodiscard]] std::vector<double> reporting_times(const TaskSpec& task);

}  // namespace ergopop::studies
