#pragma once
// The times at which a task's outcomes are reported: 0, Δ, 2Δ, … up to and including the task's
// duration T (T is appended when the reporting interval Δ does not divide it). A task of phases whose cycle
// repeats, reported every whole number of cycles, is also reported where that grid would hide it
// (studies/SCHEMA.md, "Tasks over time"): at the ends of cycles 1, 2, 5, 10, 20, 50, … before Δ, and, when
// the cycle ends in a rest, at the end of the work before that rest beside every reported cycle end (the
// cycle's trough beside its recovered peak). Ascending.
#include <vector>

#include "studies/input/study.hpp"

namespace ergopop::studies {

[[nodiscard]] std::vector<double> reporting_times(const TaskSpec& task);

}  // namespace ergopop::studies
