#pragma once
// The figures of a run's report, one Plot (reports/svg_plot.hpp) each, per reported joint: the share of the
// population still holding the task against time, HS(t)/HS_max with the population's bands, MET against
// strength percentile (the paper's endurance figures), and the histograms of MET and of the reduction at
// the task's end.
#include <string>
#include <vector>

#include "reports/svg_plot.hpp"
#include "studies/runs/run_result.hpp"

namespace ergopop::reports {

// Points (t, share still holding) of the survival curve of MET: 1 at t = 0, then exact at each edge of
// the MET histogram (or, without one, at the MET percentiles) and at every reporting time.
struct SurvivalPoints {
  std::vector<double> time_s;
  std::vector<double> share;  // fraction of all workers with MET > t (≥ t at a percentile)
};
SurvivalPoints survival_points(const studies::JointPopulation& joint, const std::vector<double>& time_s,
                               std::uint64_t workers);

Plot survival_plot(const studies::RunResult& result, std::size_t joint);
Plot strength_band_plot(const studies::RunResult& result, std::size_t joint);
// A task of phases (result.shift): the HS(t)/HS_max bands over the whole task and the share exhausted by t;
// a band's edge drops to the axis where its percentile falls among the exhausted. Where the cycle ends in a
// rest, the reporting times (studies/input/reporting_times.hpp) pair each cycle's end of work (its trough)
// with its end (after the rest), so the curves draw the cycle's trough-to-peak envelope.
Plot shift_band_plot(const studies::RunResult& result, std::size_t joint);
// The same over the first reporting interval only: the first cycles, where the weakest workers exhaust.
// Empty (no series) when no time is reported inside the first interval.
Plot shift_start_plot(const studies::RunResult& result, std::size_t joint);
Plot met_by_strength_plot(const studies::RunResult& result, std::size_t joint);
// Empty (no bars) when the run kept no histogram (streaming quantiles beyond the exact limits of
// studies/runs/population_run.hpp).
Plot met_histogram_plot(const studies::RunResult& result, std::size_t joint);
Plot reduction_histogram_plot(const studies::RunResult& result, std::size_t joint);

// "right-shoulder" from "Right shoulder": lower case, runs of other characters as one '-'; for ids.
std::string slug(const std::string& label);

}  // namespace ergopop::reports
