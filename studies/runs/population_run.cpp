#include "studies/runs/population_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "engine/outcome_buffer.hpp"
#include "engine/quantile_sketch.hpp"
#include "engine/reduce_workers.hpp"
#include "engine/type7_quantiles.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/pipeline/population_workspace.hpp"
#include "studies/runs/capacity_sketch.hpp"
#include "studies/runs/exhausted_percentiles.hpp"
#include "studies/runs/held_capacity_percentiles.hpp"
#include "studies/runs/joint_tally.hpp"

namespace ergopop::studies {

namespace {

// Per joint, the sketches used beyond kExactQuantileWorkerLimit (closed form): MET, the decay rate of every
// worker (HS(t) is a decreasing function of it) and of the sustaining workers (reduction at T is an
// increasing one).
struct JointSketches {
  explicit JointSketches(std::uint64_t expected)
      : met_s(engine::kDefaultSketchCapacity, expected),
        rate(engine::kDefaultSketchCapacity, expected),
        sustained_rate(engine::kDefaultSketchCapacity, expected) {}
  engine::QuantileSketch met_s;
  engine::QuantileSketch rate;
  engine::QuantileSketch sustained_rate;
};

// Per joint, the sketches used beyond kExactValueLimit (load history): the endurance of every
// worker (∞ included), the reduction 1 − HS(T)/HS_max of the sustaining workers, and HS(t)/HS_max at each
// reporting time with the exhausted as kExhaustedCapacity (studies/runs/capacity_sketch.hpp).
struct HistorySketches {
  HistorySketches(std::size_t times, std::uint64_t expected)
      : met_s(engine::kDefaultSketchCapacity, expected), reduction(engine::kDefaultSketchCapacity, expected) {
    for (std::size_t t = 0; t < times; ++t) capacity.emplace_back(expected);
  }
  engine::QuantileSketch met_s;
  engine::QuantileSketch reduction;
  std::vector<CapacitySketch> capacity;
  void merge(const HistorySketches& other) {
    met_s.merge(other.met_s);
    reduction.merge(other.reduction);
    for (std::size_t t = 0; t < capacity.size(); ++t) capacity[t].merge(other.capacity[t]);
  }
  void seal() {
    met_s.seal();
    reduction.seal();
    for (CapacitySketch& c : capacity) c.seal();
  }
  [[nodiscard]] double rank_error_bound() const {
    double bound = std::max(met_s.rank_error_bound(), reduction.rank_error_bound());
    for (const CapacitySketch& c : capacity) bound = std::max(bound, c.rank_error_bound());
    return bound;
  }
};

struct BlockTally {
  std::vector<JointTally> joints;
  std::vector<JointSketches> sketches;            // closed form beyond the exact limit, else empty
  std::vector<HistorySketches> history_sketches;  // load history beyond the exact limit, else empty

  void merge(const BlockTally& other) {
    for (std::size_t j = 0; j < joints.size(); ++j) joints[j].merge(other.joints[j]);
    for (std::size_t j = 0; j < sketches.size(); ++j) {
      sketches[j].met_s.merge(other.sketches[j].met_s);
      sketches[j].rate.merge(other.sketches[j].rate);
      sketches[j].sustained_rate.merge(other.sketches[j].sustained_rate);
    }
    for (std::size_t j = 0; j < history_sketches.size(); ++j)
      history_sketches[j].merge(other.history_sketches[j]);
  }
};

// Every worker's outcome at one joint, at the worker's own index, so the content does not depend on which
// thread evaluated it. Uninitialised huge-page buffers (engine/outcome_buffer.hpp): the parallel loop
// writes every element first.
//   closed form       met_s, and the decay rate signed by whether the worker sustains the task (+rate if
//                     MET ≥ T, −rate otherwise; a non-sustaining rate is > 0, so the sign is never lost):
//                     the HS(t) percentiles order the magnitudes (every worker), the reduction percentiles
//                     the non-negative values, which sort after the non-sustaining workers' negative ones.
//   load history      met_s, and the capacity at reporting time t of worker i at [t·N + i].
struct StoredJointOutcomes {
  StoredJointOutcomes(std::uint64_t workers, std::size_t per_worker)
      : met_s(workers), curve(workers * per_worker) {}
  engine::OutcomeBuffer met_s;
  engine::OutcomeBuffer curve;
};

template <class Transform>
PercentileValues sketch_percentiles(const engine::QuantileSketch& sketch, bool decreasing,
                                    Transform transform) {
  PercentileValues out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double p = engine::kReportPercentiles[i];
    out[i] = transform(sketch.quantile(decreasing ? 1.0 - p : p));
  }
  return out;
}

// A histogram of stored outcomes counted in parallel: `count` makes the histogram of one fixed chunk, on any
// thread; the chunks' integer counts are summed in chunk order, so the result is the same for any thread
// count.
template <class Count>
OutcomeHistogram parallel_histogram(std::span<const double> values, double lower, double upper, Count count,
                                    const engine::RunOptions& options) {
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  const std::size_t chunks = (values.size() + kChunk - 1) / kChunk;
  std::vector<OutcomeHistogram> parts(chunks);
  engine::for_each_index(chunks, options, [&](std::size_t c) {
    const std::size_t first = c * kChunk;
    parts[c] = count(values.subspan(first, std::min(kChunk, values.size() - first)));
  });
  OutcomeHistogram total = histogram_of(std::span<const double>(), lower, upper, kHistogramBins);
  for (const OutcomeHistogram& part : parts) {
    for (std::size_t b = 0; b < kHistogramBins; ++b) total.counts[b] += part.counts[b];
    total.above += part.above;
    total.below += part.below;
  }
  return total;
}

class PopulationRun {
 public:
  PopulationRun(const Study& study, const PopulationEvaluator& evaluator, std::uint64_t workers,
                const engine::RunOptions& options, bool figure_histograms,
                std::uint64_t load_history_exact_values)
      : evaluator_(evaluator),
        sampler_(study, evaluator.model()),
        options_(options),
        workers_(workers),
        seed_(study.seed),
        duration_s_(study.task.duration_s),
        times_(reporting_times(study.task)),
        closed_form_(evaluator.form() == OutcomeForm::decay_rate),
        exact_(population_run_is_exact(evaluator.form(), workers, evaluator.joint_count(), times_.size(),
                                       load_history_exact_values)),
        figure_histograms_(figure_histograms) {
    if (exact_)
      for (std::size_t j = 0; j < evaluator.joint_count(); ++j)
        stored_.emplace_back(workers, closed_form_ ? 1 : times_.size());
  }

  PopulationSummary run() {
    const BlockTally total = engine::reduce_blocks(
        workers_, options_, [this] { return make_tally(); },
        [this](std::uint64_t first, std::uint64_t end, BlockTally& tally) {
          if (closed_form_)
            accumulate_closed_form(first, end, tally);
          else
            accumulate_load_history(first, end, tally);
        });
    return assemble(total, select(total));
  }

 private:
  // Selections per joint: closed form MET, sustained rate (HS(t) is held_capacity_percentiles'); load
  // history the capacity at each reporting time, MET, sustained reduction.
  [[nodiscard]] std::size_t columns() const { return closed_form_ ? 2 : times_.size() + 2; }

  [[nodiscard]] BlockTally make_tally() const {
    BlockTally tally;
    tally.joints.assign(evaluator_.joint_count(), JointTally(times_.size()));
    if (!exact_)
      for (std::size_t j = 0; j < evaluator_.joint_count(); ++j) {
        if (closed_form_)
          tally.sketches.emplace_back(options_.block_size);
        else
          tally.history_sketches.emplace_back(times_.size(), options_.block_size);
      }
    return tally;
  }

  // The closed form, eight workers at a time.
  void accumulate_closed_form(std::uint64_t first, std::uint64_t end, BlockTally& tally) {
    PopulationWorkspace ws(evaluator_);
    // Locals, not members: the stores into the outcome buffers (doubles) could otherwise alias
    // duration_s_ for the compiler, which would then reload it for every worker.
    const std::size_t joint_count = evaluator_.joint_count();
    const double duration_s = duration_s_;
    const bool exact = exact_;
    const std::span<const double> times(times_);
    for (std::uint64_t batch_first = first; batch_first < end; batch_first += kWorkerBatch) {
      sampler_.draw_batch(batch_first, ws.batch);
      const std::size_t batch_size = std::min<std::uint64_t>(end - batch_first, kWorkerBatch);
      for (std::size_t j = 0; j < joint_count; ++j) {
        evaluator_.evaluate_batch(j, ws.batch, ws.lanes);
        JointTally& t = tally.joints[j];
        for (std::size_t l = 0; l < batch_size; ++l) {
          const double met_s = ws.lanes.met_s[l];
          const double rate = ws.lanes.decay_rate_per_s[l];
          ws.met_sums[j].add(met_s);
          const bool sustains = met_s >= duration_s;
          if (sustains)
            ws.capacity_at_end_sums[j].add(std::exp(-rate * duration_s));
          else
            t.add_not_sustaining(met_s, times);
          if (exact) {
            StoredJointOutcomes& s = stored_[j];
            s.met_s[batch_first + l] = met_s;
            s.curve[batch_first + l] = sustains ? rate : -rate;
          } else {
            JointSketches& s = tally.sketches[j];
            s.met_s.add(met_s);
            s.rate.add(rate);
            if (sustains) s.sustained_rate.add(rate);
          }
        }
      }
    }
    for (std::size_t j = 0; j < joint_count; ++j) {
      tally.joints[j].met_s = ws.met_sums[j].to_running_stats();
      tally.joints[j].end_outcome = ws.capacity_at_end_sums[j].to_running_stats();
    }
    // Sort the sketches' staging runs here, in the block's own task, so that the serial block-order fold
    // only merges sorted runs (the result is the same either way, engine/quantile_sketch.hpp).
    for (JointSketches& s : tally.sketches) {
      s.met_s.seal();
      s.rate.seal();
      s.sustained_rate.seal();
    }
  }

  // A load history, one worker at a time.
  void accumulate_load_history(std::uint64_t first, std::uint64_t end, BlockTally& tally) {
    PopulationWorkspace ws(evaluator_);
    const std::size_t time_count = times_.size();
    const double duration_s = duration_s_;  // locals, as in accumulate_closed_form
    const std::uint64_t workers = workers_;
    const bool exact = exact_;
    const std::span<const double> times(times_);
    for (std::uint64_t i = first; i < end; ++i) {
      sampler_.draw(i, ws.worker);
      for (std::size_t j = 0; j < evaluator_.joint_count(); ++j) {
        const double endurance_s = evaluator_.evaluate_worker(j, ws.worker, ws.history, ws.capacity);
        JointTally& t = tally.joints[j];
        if (std::isfinite(endurance_s)) t.met_s.add(endurance_s);
        const bool sustains = endurance_s >= duration_s;
        if (sustains)
          t.end_outcome.add(1.0 - ws.capacity.back());
        else
          t.add_not_sustaining(endurance_s, times);
        // A worker exhausted by t sorts below every capacity (exhausted_percentiles.hpp): the model's value
        // past exhaustion is not a strength.
        if (exact) {
          StoredJointOutcomes& s = stored_[j];
          s.met_s[i] = endurance_s;
          for (std::size_t c = 0; c < time_count; ++c)
            s.curve[c * workers + i] = endurance_s < times[c] ? kExhaustedCapacity : ws.capacity[c];
        } else {
          HistorySketches& s = tally.history_sketches[j];
          s.met_s.add(endurance_s);
          if (sustains) s.reduction.add(1.0 - ws.capacity.back());
          for (std::size_t c = 0; c < time_count; ++c)
            s.capacity[c].add(endurance_s < times[c] ? kExhaustedCapacity : ws.capacity[c]);
        }
      }
    }
    for (HistorySketches& s : tally.history_sketches) s.seal();  // as in accumulate_closed_form
  }

  // Column c of joint j (see columns()); empty when it has no values (no worker sustains the task).
  [[nodiscard]] std::optional<engine::Type7Selection> select_column(std::size_t j, std::size_t c,
                                                                    const JointTally& tally) const {
    const std::uint64_t not_sustaining = tally.not_sustaining;
    using engine::SelectOrder;
    using engine::Type7Selection;
    const StoredJointOutcomes& s = stored_[j];
    const std::uint64_t sustaining = workers_ - not_sustaining;
    if (closed_form_) {
      if (c == 0) return Type7Selection(s.met_s.values(), 0, workers_, false, SelectOrder::value);
      if (sustaining == 0) return std::nullopt;
      return Type7Selection(s.curve.values(), not_sustaining, sustaining, false, SelectOrder::value);
    }
    const std::size_t time_count = times_.size();
    if (c < time_count)
      return Type7Selection(s.curve.values().subspan(c * workers_, workers_), 0, workers_, false,
                            SelectOrder::value);
    if (c == time_count) return Type7Selection(s.met_s.values(), 0, workers_, false, SelectOrder::value);
    if (sustaining == 0) return std::nullopt;
    std::vector<double> reduction;
    reduction.reserve(sustaining);
    const std::span<const double> at_end = s.curve.values().subspan((time_count - 1) * workers_, workers_);
    for (std::uint64_t i = 0; i < workers_; ++i)
      if (s.met_s.values()[i] >= duration_s_) reduction.push_back(1.0 - at_end[i]);
    return Type7Selection(reduction, 0, reduction.size(), false, SelectOrder::value);
  }

  // Every joint's columns, in parallel (each is independent of the others and of the thread count).
  [[nodiscard]] std::vector<std::optional<engine::Type7Selection>> select(const BlockTally& total) const {
    std::vector<std::optional<engine::Type7Selection>> selections;
    if (!exact_ || workers_ == 0) return selections;
    selections.resize(columns() * evaluator_.joint_count());
    engine::for_each_index(selections.size(), options_, [&](std::size_t k) {
      const std::size_t j = k / columns();
      selections[k] = select_column(j, k % columns(), total.joints[j]);
    });
    return selections;
  }

  [[nodiscard]] PopulationSummary assemble(
      const BlockTally& total, const std::vector<std::optional<engine::Type7Selection>>& selections) const {
    PopulationSummary summary;
    summary.workers = workers_;
    summary.seed = seed_;
    summary.time_s = times_;
    summary.quantile_method =
        exact_ ? "exact (Hyndman-Fan type 7)" : "streaming sketch (engine/quantile_sketch.hpp)";
    if (workers_ == 0) return summary;
    const auto reduction = [this](double rate) { return -std::expm1(-rate * duration_s_); };
    const auto hs_at = [](double t) { return [t](double rate) { return std::exp(-rate * t); }; };
    // The closed form's HS(t) percentiles, one joint per task (each a pass per reporting time).
    std::vector<std::vector<engine::ReportQuantiles>> held_capacities(evaluator_.joint_count());
    if (exact_ && closed_form_)
      engine::for_each_index(held_capacities.size(), options_, [&](std::size_t j) {
        held_capacities[j] =
            held_capacity_percentiles(stored_[j].met_s.values(), stored_[j].curve.values(), times_);
      });
    for (std::size_t j = 0; j < evaluator_.joint_count(); ++j) {
      JointPopulation& out = summary.joints.emplace_back();
      out.label = evaluator_.model().joints()[j].label;
      summarise_tally(total.joints[j], closed_form_ ? EndOutcome::capacity : EndOutcome::reduction, workers_,
                      out);
      if (exact_) {
        const std::optional<engine::Type7Selection>* column = &selections[columns() * j];
        if (closed_form_) {
          out.met_s.percentiles = column[0]->percentiles();
          if (column[1]) out.reduction_at_end.percentiles = column[1]->percentiles(reduction);
          out.normalized_strength = std::move(held_capacities[j]);
        } else {
          for (std::size_t c = 0; c < times_.size(); ++c)
            out.normalized_strength.push_back(column[c]->percentiles());
          out.met_s.percentiles = column[times_.size()]->percentiles();
          if (column[times_.size() + 1])
            out.reduction_at_end.percentiles = column[times_.size() + 1]->percentiles();
        }
        apply_exhausted_rule(total.joints[j], out);
        if (figure_histograms_) add_histograms(j, out);
        continue;
      }
      const auto identity = [](double x) { return x; };
      if (!closed_form_) {
        const HistorySketches& s = total.history_sketches[j];
        out.met_s.percentiles = sketch_percentiles(s.met_s, false, identity);
        if (s.reduction.count() > 0)
          out.reduction_at_end.percentiles = sketch_percentiles(s.reduction, false, identity);
        for (std::size_t t = 0; t < times_.size(); ++t)
          out.normalized_strength.push_back(
              s.capacity[t].percentiles(workers_, total.joints[j].exhausted[t]));
        summary.quantile_rank_error_bound = std::max(summary.quantile_rank_error_bound, s.rank_error_bound());
        continue;
      }
      const JointSketches& s = total.sketches[j];
      out.met_s.percentiles = sketch_percentiles(s.met_s, false, identity);
      if (s.sustained_rate.count() > 0)
        out.reduction_at_end.percentiles = sketch_percentiles(s.sustained_rate, false, reduction);
      for (double t : times_) out.normalized_strength.push_back(sketch_percentiles(s.rate, true, hs_at(t)));
      apply_exhausted_rule(total.joints[j], out);
      summary.quantile_rank_error_bound =
          std::max({summary.quantile_rank_error_bound, s.met_s.rank_error_bound(), s.rate.rank_error_bound(),
                    s.sustained_rate.rank_error_bound()});
    }
    return summary;
  }

  // Exhausted workers are reported as exhausted (studies/runs/exhausted_percentiles.hpp): the HS(t)
  // percentiles that fall among the workers exhausted by t become NaN. The load-history form stores the
  // exhausted as kExhaustedCapacity, so the others are the non-exhausted workers' HS at that rank; the exact
  // closed form ranks the non-exhausted alone (studies/runs/held_capacity_percentiles.hpp), so the rule only
  // confirms its NaNs. The closed form's sketch (beyond kExactQuantileWorkerLimit) ranks every worker's
  // exp(−rate·t) from one sketch of the rates: there the exhausted workers' model values, each below its own
  // load, can still interleave with the non-exhausted ones at the low ranks past the exhausted share.
  void apply_exhausted_rule(const JointTally& tally, JointPopulation& out) const {
    for (std::size_t t = 0; t < out.normalized_strength.size(); ++t)
      out.normalized_strength[t] = with_exhausted(out.normalized_strength[t], workers_, tally.exhausted[t]);
  }

  // The report's histograms from the stored outcomes (exact mode, in parallel): MET up to its 99th percentile
  // (or its largest finite value when that is endless), the sustaining workers' reduction from 0 to its
  // largest.
  void add_histograms(std::size_t j, JointPopulation& out) const {
    const std::span<const double> met = stored_[j].met_s.values();
    double met_upper = out.met_s.percentiles.back();
    if (!std::isfinite(met_upper)) met_upper = out.met_s.max;
    const auto plain = [](double lower, double upper) {
      return [lower, upper](std::span<const double> chunk) {
        return histogram_of(
            chunk, lower, upper, kHistogramBins, [](double) { return true; }, [](double x) { return x; });
      };
    };
    if (std::isfinite(met_upper) && met_upper > 0.0)
      out.met_histogram = parallel_histogram(met, 0.0, met_upper, plain(0.0, met_upper), options_);
    const DistributionSummary& r = out.reduction_at_end;
    if (r.count == 0) return;
    // From 0 (a reduction is never negative) to just above the largest, so that every sustaining worker falls
    // inside however its reduction is rounded.
    const double lower = 0.0;
    const double upper = r.max > 0.0 ? r.max * (1.0 + 1e-9) : 1e-9;
    if (closed_form_) {
      // Sustaining workers carry +rate (see StoredJointOutcomes), the reduction is 1 − exp(−rate·T),
      // increasing in the rate: the rates are placed among the rates of the bin edges, −ln(1 − r)/T, rather
      // than each turned into a reduction.
      std::vector<double> rate_edges;
      for (std::size_t b = 0; b <= kHistogramBins; ++b) {
        const double edge = lower + (upper - lower) * static_cast<double>(b) / kHistogramBins;
        rate_edges.push_back(edge < 1.0 ? -std::log1p(-edge) / duration_s_
                                        : std::numeric_limits<double>::infinity());
      }
      out.reduction_histogram = parallel_histogram(
          stored_[j].curve.values(), lower, upper,
          [&](std::span<const double> chunk) {
            return histogram_by_edges(chunk, lower, upper, rate_edges,
                                      [](double signed_rate) { return signed_rate >= 0.0; });
          },
          options_);
      return;
    }
    const std::span<const double> at_end =
        stored_[j].curve.values().subspan((times_.size() - 1) * workers_, workers_);
    std::vector<double> reduction;
    reduction.reserve(r.count);
    for (std::uint64_t i = 0; i < workers_; ++i)
      if (met[i] >= duration_s_) reduction.push_back(1.0 - at_end[i]);
    out.reduction_histogram = parallel_histogram(reduction, lower, upper, plain(lower, upper), options_);
  }

  const PopulationEvaluator& evaluator_;
  const WorkerSampler sampler_;
  const engine::RunOptions options_;
  const std::uint64_t workers_;
  const std::uint64_t seed_;
  const double duration_s_;
  const std::vector<double> times_;
  const bool closed_form_;
  const bool exact_;
  const bool figure_histograms_;
  std::vector<StoredJointOutcomes> stored_;  // per joint, in exact mode
};

}  // namespace

bool population_run_is_exact(OutcomeForm form, std::uint64_t workers, std::size_t joints,
                             std::size_t reporting_times, std::uint64_t load_history_exact_values) {
  if (form == OutcomeForm::decay_rate) return workers <= kExactQuantileWorkerLimit;
  // The endurance and the capacity at each reporting time.
  return stored_values_fit(workers, joints * (reporting_times + 1), load_history_exact_values);
}

PopulationSummary run_population(const Study& study, const PopulationEvaluator& evaluator,
                                 std::uint64_t workers, const engine::RunOptions& options,
                                 bool figure_histograms, std::uint64_t load_history_exact_values) {
  return PopulationRun(study, evaluator, workers, options, figure_histograms, load_history_exact_values)
      .run();
}

PopulationSummary run_population(const Study& study, const StaticTaskModel& model, std::uint64_t workers,
                                 const engine::RunOptions& options) {
  if (!needs_general_fatigue_path(study))
    return run_population(study, PopulationEvaluator(model), workers, options);
  const std::vector<JointFatigueEvaluator> histories = make_joint_fatigue_evaluators(study, model);
  return run_population(study, PopulationEvaluator(model, histories), workers, options);
}

}  // namespace ergopop::studies
