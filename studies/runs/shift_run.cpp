#include "studies/runs/shift_run.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "engine/outcome_buffer.hpp"
#include "engine/quantile_sketch.hpp"
#include "engine/reduce_workers.hpp"
#include "engine/type7_quantiles.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/phase_task_evaluators.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/worker_sampler.hpp"
#include "studies/runs/capacity_sketch.hpp"
#include "studies/runs/exhausted_percentiles.hpp"
#include "studies/runs/joint_tally.hpp"

namespace ergopop::studies {

namespace {

// Per joint, beyond the exact limit: the endurance, the cycle of exhaustion and the capacity at each time
// (kExhaustedCapacity for the exhausted, which sort first: studies/runs/capacity_sketch.hpp).
struct ShiftSketches {
  ShiftSketches(std::size_t times, std::uint64_t expected)
      : endurance(engine::kDefaultSketchCapacity, expected), cycle(engine::kDefaultSketchCapacity, expected) {
    for (std::size_t t = 0; t < times; ++t) capacity.emplace_back(expected);
  }
  engine::QuantileSketch endurance;
  engine::QuantileSketch cycle;
  std::vector<CapacitySketch> capacity;
  void merge(const ShiftSketches& other) {
    endurance.merge(other.endurance);
    cycle.merge(other.cycle);
    for (std::size_t t = 0; t < capacity.size(); ++t) capacity[t].merge(other.capacity[t]);
  }
  void seal() {
    endurance.seal();
    cycle.seal();
    for (CapacitySketch& s : capacity) s.seal();
  }
};

struct ShiftTally {
  std::vector<JointTally> joints;       // met_s: endurance of the exhausted; end_outcome: capacity at end
  std::vector<ShiftSketches> sketches;  // empty in exact mode
  std::uint64_t meeting_target = 0;
  // Per joint with a published strength, per step: the workers capable of it (empty otherwise).
  std::vector<std::vector<std::uint64_t>> capable;
  void merge(const ShiftTally& other) {
    meeting_target += other.meeting_target;
    for (std::size_t j = 0; j < capable.size(); ++j)
      for (std::size_t s = 0; s < capable[j].size(); ++s) capable[j][s] += other.capable[j][s];
    for (std::size_t j = 0; j < joints.size(); ++j) joints[j].merge(other.joints[j]);
    for (std::size_t j = 0; j < sketches.size(); ++j) sketches[j].merge(other.sketches[j]);
  }
};

// Exact mode: every worker's outcome at its own index (the capacity at time t of worker i at [t·N + i]).
struct StoredShift {
  StoredShift(std::uint64_t workers, std::size_t times)
      : endurance(workers), cycle(workers), capacity(workers * times) {}
  engine::OutcomeBuffer endurance;
  engine::OutcomeBuffer cycle;
  engine::OutcomeBuffer capacity;
};

PercentileValues sketch_values(const engine::QuantileSketch& sketch) {
  PercentileValues out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = sketch.quantile(engine::kReportPercentiles[i]);
  return out;
}

class ShiftRun {
 public:
  ShiftRun(const Study& study, const PopulationEvaluator& evaluator, std::uint64_t workers,
           const engine::RunOptions& options, std::uint64_t exact_value_limit)
      : evaluator_(evaluator),
        phases_(*evaluator.phases()),
        sampler_(study, evaluator.model()),
        options_(options),
        workers_(workers),
        seed_(study.seed),
        target_fraction_(study.task.work_rest_target ? study.task.work_rest_target->strength_fraction : 0.0),
        times_(reporting_times(study.task)) {
    // The endurance, the cycle of exhaustion and the capacity at each reporting time.
    exact_ = stored_values_fit(workers, evaluator.joint_count() * (times_.size() + 2), exact_value_limit);
    if (exact_)
      for (std::size_t j = 0; j < evaluator.joint_count(); ++j) stored_.emplace_back(workers, times_.size());
  }

  ShiftSummary run() {
    const ShiftTally total = engine::reduce_blocks(
        workers_, options_, [this] { return make_tally(); },
        [this](std::uint64_t first, std::uint64_t end, ShiftTally& tally) { accumulate(first, end, tally); });
    return assemble(total);
  }

 private:
  [[nodiscard]] ShiftTally make_tally() const {
    ShiftTally tally;
    tally.joints.assign(evaluator_.joint_count(), JointTally(times_.size()));
    tally.capable.resize(evaluator_.joint_count());
    for (std::size_t j = 0; j < evaluator_.joint_count(); ++j)
      if (evaluator_.model().joints()[j].published) tally.capable[j].assign(phases_.model().step_count(), 0);
    if (!exact_)
      for (std::size_t j = 0; j < evaluator_.joint_count(); ++j)
        tally.sketches.emplace_back(times_.size(), options_.block_size);
    return tally;
  }

  // Eight workers at a time (PhaseFatigueEvaluator::evaluate_batch, or
  // PhaseCompartmentFatigueEvaluator::evaluate_batch for a three-compartment joint); each joint's tally and
  // sketches still take the workers in index order.
  void accumulate(std::uint64_t first, std::uint64_t end, ShiftTally& tally) {
    // The block's scratch, allocated before its loop.
    const std::size_t time_count = times_.size();
    std::vector<CycleProbe> probes(kWorkerBatch * phases_.probe_count());
    std::vector<double> capacity(kWorkerBatch * time_count);
    std::array<ShiftOutcome, kWorkerBatch> outcomes;
    WorkerBatch batch;
    const std::span<const double> times(times_);
    const double duration_s = phases_.duration_s();
    const std::uint64_t workers = workers_;
    for (std::uint64_t batch_first = first; batch_first < end; batch_first += kWorkerBatch) {
      sampler_.draw_batch(batch_first, batch);
      const std::size_t lanes = std::min<std::uint64_t>(end - batch_first, kWorkerBatch);
      std::array<bool, kWorkerBatch> meets;
      meets.fill(true);
      for (std::size_t j = 0; j < evaluator_.joint_count(); ++j) {
        evaluator_.evaluate_shift_batch(j, batch, lanes, probes, capacity, outcomes, tally.capable[j]);
        JointTally& t = tally.joints[j];
        for (std::size_t l = 0; l < lanes; ++l) {
          const ShiftOutcome& out = outcomes[l];
          const double* lane_capacity = &capacity[l * time_count];
          const double at_end = lane_capacity[time_count - 1];
          meets[l] = meets[l] && out.endurance_s >= duration_s && at_end >= target_fraction_;
          if (out.endurance_s < duration_s) {
            t.met_s.add(out.endurance_s);
            t.add_not_sustaining(out.endurance_s, times);
          } else {
            t.end_outcome.add(at_end);
          }
          const std::uint64_t i = batch_first + l;
          if (exact_) {
            StoredShift& s = stored_[j];
            s.endurance[i] = out.endurance_s;
            s.cycle[i] = out.exhausted_cycle;
            for (std::size_t c = 0; c < time_count; ++c) s.capacity[c * workers + i] = lane_capacity[c];
          } else {
            ShiftSketches& s = tally.sketches[j];
            s.endurance.add(out.endurance_s);
            s.cycle.add(out.exhausted_cycle);
            for (std::size_t c = 0; c < time_count; ++c) s.capacity[c].add(lane_capacity[c]);
          }
        }
      }
      for (std::size_t l = 0; l < lanes; ++l) tally.meeting_target += meets[l] ? 1U : 0U;
    }
    for (ShiftSketches& s : tally.sketches) s.seal();
  }

  // Exact mode: per joint the endurance, the cycle and each time's capacity, all selected in parallel.
  [[nodiscard]] std::vector<PercentileValues> select_exact() const {
    const std::size_t columns = times_.size() + 2;
    std::vector<PercentileValues> out(columns * evaluator_.joint_count());
    engine::for_each_index(out.size(), options_, [&](std::size_t k) {
      const StoredShift& s = stored_[k / columns];
      const std::size_t c = k % columns;
      std::span<const double> values = c == 0   ? s.endurance.values()
                                       : c == 1 ? s.cycle.values()
                                                : s.capacity.values().subspan((c - 2) * workers_, workers_);
      out[k] = engine::Type7Selection(values, 0, workers_, false, engine::SelectOrder::value).percentiles();
    });
    return out;
  }

  [[nodiscard]] ShiftSummary assemble(const ShiftTally& total) const {
    ShiftSummary summary;
    summary.workers = workers_;
    summary.seed = seed_;
    summary.cycle_s = phases_.model().cycle_s();
    summary.duration_s = phases_.duration_s();
    summary.cycles = static_cast<std::uint64_t>(std::ceil(summary.duration_s / summary.cycle_s - 1e-9));
    summary.time_s = times_;
    summary.quantile_method =
        exact_ ? "exact (Hyndman-Fan type 7)" : "streaming sketch (engine/quantile_sketch.hpp)";
    if (workers_ == 0) return summary;
    summary.meeting_target = total.meeting_target;
    const std::vector<PercentileValues> exact = exact_ ? select_exact() : std::vector<PercentileValues>();
    const std::size_t columns = times_.size() + 2;
    for (std::size_t j = 0; j < evaluator_.joint_count(); ++j) {
      const JointTally& tally = total.joints[j];
      ShiftJoint& out = summary.joints.emplace_back();
      out.label = evaluator_.model().joints()[j].label;
      out.exhausted = tally.not_sustaining;
      out.endurance_of_exhausted = moments_summary(tally.met_s);
      out.capacity_at_end = moments_summary(tally.end_outcome);
      if (!total.capable[j].empty()) {
        // The loaded steps only (a rest or unloaded step is capable by everyone); 1 if none is loaded.
        std::uint64_t least = workers_;
        const PhaseTaskModel& model = phases_.model();
        for (const CycleSegment& segment : model.segments(j)) {
          if (segment.rest) continue;
          for (std::size_t s = segment.first_step; s < segment.end_step; ++s)
            if (total.capable[j][s] < least) {
              least = total.capable[j][s];
              out.min_capable_at_s = model.step_start_s()[s];
            }
        }
        out.min_fraction_capable = static_cast<double>(least) / static_cast<double>(workers_);
      }
      for (std::uint64_t count : tally.exhausted)
        out.fraction_exhausted.push_back(static_cast<double>(count) / static_cast<double>(workers_));
      for (std::size_t t = 0; t < times_.size(); ++t)
        out.capacity.push_back(exact_
                                   ? with_exhausted(exact[columns * j + 2 + t], workers_, tally.exhausted[t])
                                   : total.sketches[j].capacity[t].percentiles(workers_, tally.exhausted[t]));
      if (exact_) {
        out.endurance_s = exact[columns * j];
        out.exhausted_cycle = exact[columns * j + 1];
      } else {
        const ShiftSketches& s = total.sketches[j];
        out.endurance_s = sketch_values(s.endurance);
        out.exhausted_cycle = sketch_values(s.cycle);
        summary.quantile_rank_error_bound = std::max(
            {summary.quantile_rank_error_bound, s.endurance.rank_error_bound(), s.cycle.rank_error_bound()});
        for (const CapacitySketch& c : s.capacity)
          summary.quantile_rank_error_bound =
              std::max(summary.quantile_rank_error_bound, c.rank_error_bound());
      }
    }
    return summary;
  }

  const PopulationEvaluator& evaluator_;
  const PhaseFatigueEvaluator& phases_;
  const WorkerSampler sampler_;
  const engine::RunOptions options_;
  const std::uint64_t workers_;
  const std::uint64_t seed_;
  const double target_fraction_;
  const std::vector<double> times_;
  bool exact_ = true;
  std::vector<StoredShift> stored_;
};

}  // namespace

ShiftSummary run_shift_population(const Study& study, const PopulationEvaluator& evaluator,
                                  std::uint64_t workers, const engine::RunOptions& options,
                                  std::uint64_t exact_value_limit) {
  if (evaluator.form() != OutcomeForm::phases)
    throw std::invalid_argument("run_shift_population: the evaluator is not of a task of phases");
  return ShiftRun(study, evaluator, workers, options, exact_value_limit).run();
}

ShiftSummary run_shift_study(const Study& study, std::uint64_t workers, const engine::RunOptions& options) {
  const PhaseTaskEvaluators task(study);
  return run_shift_population(study, task.population, workers, options);
}

}  // namespace ergopop::studies
