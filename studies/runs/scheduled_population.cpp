#include "studies/runs/scheduled_population.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/order_statistics.hpp"
#include "engine/outcome_buffer.hpp"
#include "engine/reduce_workers.hpp"
#include "engine/running_stats.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/runs/percentile_grid.hpp"
#include "studies/pipeline/worker_outcome.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

namespace {

struct JointMoments {
  engine::RunningStats finite_met_s;
  engine::RunningStats reduction;  // workers with endurance ≥ T
  std::uint64_t not_sustaining = 0;
  std::vector<std::uint64_t> exhausted;  // per reporting time t: endurance < t
};

struct BlockAccumulator {
  std::vector<JointMoments> moments;
  void merge(const BlockAccumulator& other) {
    for (std::size_t j = 0; j < moments.size(); ++j) {
      moments[j].finite_met_s.merge(other.moments[j].finite_met_s);
      moments[j].reduction.merge(other.moments[j].reduction);
      moments[j].not_sustaining += other.moments[j].not_sustaining;
      for (std::size_t t = 0; t < moments[j].exhausted.size(); ++t)
        moments[j].exhausted[t] += other.moments[j].exhausted[t];
    }
  }
};

// Type-7 quantiles (Hyndman & Fan 1996) at kReportPercentiles by selection; ∞ allowed (it sorts last and
// interpolates to ∞, as engine::sorted_quantile). Reorders `values`, which must not be empty.
PercentileValues type7_percentiles(std::span<double> values) {
  const std::size_t n = values.size();
  std::vector<std::size_t> ranks;
  std::vector<double> fractions;
  for (double p : engine::kReportPercentiles) {
    const double h = static_cast<double>(n - 1) * p;
    const auto low = static_cast<std::size_t>(std::floor(h));
    ranks.push_back(low);
    ranks.push_back(std::min(low + 1, n - 1));
    fractions.push_back(h - std::floor(h));
  }
  const std::vector<double> at = engine::select_order_statistics(values, ranks);
  PercentileValues out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double low = at[2 * i];
    const double high = at[2 * i + 1];
    out[i] = fractions[i] == 0.0 || high == low || std::isinf(low) ? low : low + fractions[i] * (high - low);
  }
  return out;
}

}  // namespace

void check_scheduled_run_size(const Study& study, const StaticTaskModel& model, std::uint64_t workers) {
  const std::size_t joint_count = model.joints().size();
  const std::size_t time_count = reporting_times(study.task).size();
  const std::uint64_t stored = workers * joint_count * (time_count + 1);
  if ((workers != 0 && stored / workers != joint_count * (time_count + 1)) ||
      stored > kScheduledStoredValueLimit)
    throw std::runtime_error(study.source +
                             ": a scheduled run stores every worker's endurance and capacities; " +
                             std::to_string(workers) + " workers × " + std::to_string(joint_count) +
                             " joints × " + std::to_string(time_count + 1) + " values exceed the limit of " +
                             std::to_string(kScheduledStoredValueLimit) + "; run fewer workers");
}

PopulationSummary run_scheduled_population(const Study& study, const StaticTaskModel& model,
                                           std::uint64_t workers, const engine::RunOptions& options) {
  check_scheduled_run_size(study, model, workers);  // before integrating any 3CC table
  return run_scheduled_population(study, model, make_joint_fatigue_evaluators(study, model), workers,
                                  options);
}

PopulationSummary run_scheduled_population(const Study& study, const StaticTaskModel& model,
                                           std::span<const JointFatigueEvaluator> evaluators,
                                           std::uint64_t workers, const engine::RunOptions& options) {
  const std::vector<ReportedJoint>& joints = model.joints();
  const std::size_t joint_count = joints.size();
  const std::vector<double> times = reporting_times(study.task);
  const std::size_t time_count = times.size();
  const double duration_s = study.task.duration_s;
  check_scheduled_run_size(study, model, workers);

  if (evaluators.size() != joint_count)
    throw std::invalid_argument("run_scheduled_population: expected one fatigue evaluator per joint (" +
                                std::to_string(joint_count) + "), got " + std::to_string(evaluators.size()));
  const WorkerSampler sampler(study, model);

  // Every worker's endurance [j][i] and capacity [j][t·N + i], at the worker's own index, in
  // uninitialised huge-page buffers (engine/outcome_buffer.hpp): the parallel loop writes every
  // element first, and a zero fill here was serial.
  std::vector<engine::OutcomeBuffer> met_s;
  std::vector<engine::OutcomeBuffer> capacity;
  for (std::size_t j = 0; j < joint_count; ++j) {
    met_s.emplace_back(workers);
    capacity.emplace_back(workers * time_count);
  }

  const auto make = [&] {
    BlockAccumulator acc;
    acc.moments.resize(joint_count);
    for (JointMoments& m : acc.moments) m.exhausted.assign(time_count, 0);
    return acc;
  };
  const auto per_block = [&](std::uint64_t first, std::uint64_t end, BlockAccumulator& acc) {
    // Scratch for the block, allocated before the per-worker loop.
    std::size_t history_size = 0;
    for (const JointFatigueEvaluator& e : evaluators) history_size = std::max(history_size, e.history_size());
    std::vector<models::LoadSegment> history(history_size);
    std::vector<double> worker_capacity(time_count);
    WorkerDraws worker;
    for (std::uint64_t i = first; i < end; ++i) {
      sampler.draw(i, worker);
      for (std::size_t j = 0; j < joint_count; ++j) {
        const JointFatigueEvaluator& e = evaluators[j];
        const double f = evaluate_joint(joints[j], worker).relative_load;
        const double m_min = worker.resistance_min[joints[j].group_slot];
        const double endurance_s =
            e.evaluate(f, m_min, std::span(history).first(e.history_size()), worker_capacity);
        JointMoments& m = acc.moments[j];
        if (std::isfinite(endurance_s)) m.finite_met_s.add(endurance_s);
        if (endurance_s >= duration_s) {
          m.reduction.add(1.0 - worker_capacity.back());
        } else {
          ++m.not_sustaining;
          for (std::size_t t = 0; t < time_count; ++t) m.exhausted[t] += endurance_s < times[t] ? 1U : 0U;
        }
        met_s[j][i] = endurance_s;
        for (std::size_t t = 0; t < time_count; ++t) capacity[j][t * workers + i] = worker_capacity[t];
      }
    }
  };
  const BlockAccumulator total = engine::reduce_blocks(workers, options, make, per_block);

  PopulationSummary summary;
  summary.workers = workers;
  summary.seed = study.seed;
  summary.time_s = times;
  summary.quantile_method = "exact (Hyndman-Fan type 7)";
  if (workers == 0) return summary;
  const int concurrency =
      options.threads == 0 ? tbb::task_arena::automatic : static_cast<int>(options.threads);
  tbb::task_arena arena(concurrency);
  for (std::size_t j = 0; j < joint_count; ++j) {
    JointPopulation& out = summary.joints.emplace_back();
    out.label = joints[j].label;
    const JointMoments& m = total.moments[j];
    out.met_s = moments_summary(m.finite_met_s);
    out.reduction_at_end = moments_summary(m.reduction);
    out.not_sustaining = m.not_sustaining;
    out.fraction_not_sustaining = static_cast<double>(m.not_sustaining) / static_cast<double>(workers);
    for (std::size_t t = 0; t < time_count; ++t)
      out.fraction_exhausted.push_back(static_cast<double>(m.exhausted[t]) / static_cast<double>(workers));
    std::vector<double> sustained_reduction;
    sustained_reduction.reserve(workers - m.not_sustaining);
    for (std::uint64_t i = 0; i < workers; ++i)
      if (met_s[j][i] >= duration_s)
        sustained_reduction.push_back(1.0 - capacity[j][(time_count - 1) * workers + i]);
    out.normalized_strength.resize(time_count);
    // Columns 0…time_count−1: HS(t); then MET; then the reduction. Each selection reorders its own column.
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, time_count + 2, [&](std::size_t c) {
        if (c < time_count) {
          out.normalized_strength[c] = type7_percentiles(capacity[j].values().subspan(c * workers, workers));
        } else if (c == time_count) {
          out.met_s.percentiles = type7_percentiles(met_s[j].values());
        } else if (!sustained_reduction.empty()) {
          out.reduction_at_end.percentiles = type7_percentiles(sustained_reduction);
        }
      });
    });
  }
  return summary;
}

}  // namespace ergopop::studies
