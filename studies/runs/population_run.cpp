#include "studies/runs/population_run.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "engine/bucket_select.hpp"
#include "engine/outcome_buffer.hpp"
#include "engine/quantile_sketch.hpp"
#include "engine/reduce_workers.hpp"
#include "engine/shifted_sums.hpp"
#include "studies/runs/percentile_grid.hpp"
#include "studies/pipeline/worker_outcome.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

namespace {

// Per joint, what every block accumulates whatever the quantile method.
struct JointMoments {
  engine::RunningStats met_s;
  // HS(T)/HS_max = exp(−rate·T) of the sustaining workers; their reduction at T is 1 − that, so its
  // moments follow (fill_reduction_moments) without an expm1 per worker. exp is about a third of
  // expm1's cost here; the price is an absolute rounding error ~1e-16 in the reduction (a relative
  // one only for reductions far below any reported digit).
  engine::RunningStats capacity_at_end;
  std::uint64_t not_sustaining = 0;
  std::vector<std::uint64_t> exhausted;  // per reporting time t: workers with MET < t
};

// Per joint, the sketches used beyond kExactQuantileWorkerLimit: MET, the decay rate of every
// worker (HS(t) is a decreasing function of it) and of the sustaining workers (reduction at T is
// an increasing one).
struct JointSketches {
  explicit JointSketches(std::uint64_t expected)
      : met_s(engine::kDefaultSketchCapacity, expected),
        rate(engine::kDefaultSketchCapacity, expected),
        sustained_rate(engine::kDefaultSketchCapacity, expected) {}
  engine::QuantileSketch met_s;
  engine::QuantileSketch rate;
  engine::QuantileSketch sustained_rate;
};

// A block's division-free sums (engine/shifted_sums.hpp), turned into its JointMoments at the block's end.
struct BlockSums {
  engine::ShiftedSums met_s;
  engine::ShiftedSums capacity_at_end;
};

struct BlockAccumulator {
  std::vector<JointMoments> moments;
  std::vector<JointSketches> sketches;  // empty in exact mode

  void merge(const BlockAccumulator& other) {
    for (std::size_t j = 0; j < moments.size(); ++j) {
      moments[j].met_s.merge(other.moments[j].met_s);
      moments[j].capacity_at_end.merge(other.moments[j].capacity_at_end);
      moments[j].not_sustaining += other.moments[j].not_sustaining;
      for (std::size_t t = 0; t < moments[j].exhausted.size(); ++t)
        moments[j].exhausted[t] += other.moments[j].exhausted[t];
    }
    for (std::size_t j = 0; j < sketches.size(); ++j) {
      sketches[j].met_s.merge(other.sketches[j].met_s);
      sketches[j].rate.merge(other.sketches[j].rate);
      sketches[j].sustained_rate.merge(other.sketches[j].sustained_rate);
    }
  }
};

// The order statistics that type-7 quantiles (Hyndman & Fan 1996) at kReportPercentiles need, of
// the `count` values at sorted ranks first_rank … first_rank + count − 1 of `values` (a subset that
// sorts contiguously), found by bucketed selection (engine/bucket_select.hpp) rather than a sort.
class OrderStatistics {
 public:
  OrderStatistics(std::span<const double> values, std::size_t first_rank, std::size_t count, bool mirrored,
                  engine::SelectOrder order)
      : n_(count) {
    std::vector<std::size_t> ranks;
    for (double p : engine::kReportPercentiles) {
      const std::size_t lo = low_rank(p);
      ranks.push_back(lo);
      ranks.push_back(std::min(lo + 1, n_ - 1));
    }
    for (std::size_t& r : ranks) r = first_rank + (mirrored ? n_ - 1 - r : r);
    values_ = engine::bucket_order_statistics(values, ranks, order);
  }

  // Type-7 quantile of transform(x), transform monotone (decreasing iff `mirrored`): the order
  // statistics of transform(x) are the transformed order statistics, mirrored when the transform
  // decreases, so this equals the type-7 quantile of the transformed values exactly.
  template <class Transform>
  [[nodiscard]] PercentileValues percentiles(Transform transform) const {
    PercentileValues out{};
    for (std::size_t i = 0; i < out.size(); ++i) {
      const double h = static_cast<double>(n_ - 1) * engine::kReportPercentiles[i];
      const double a = transform(values_[2 * i]);
      const double b = transform(values_[2 * i + 1]);
      out[i] = b == a ? a : a + (h - std::floor(h)) * (b - a);
    }
    return out;
  }

 private:
  [[nodiscard]] std::size_t low_rank(double p) const {
    return static_cast<std::size_t>(std::floor(static_cast<double>(n_ - 1) * p));
  }
  std::size_t n_;
  std::vector<double> values_;  // per percentile: the values at the two ranks its interpolation uses
};

// Per joint in exact mode: every worker's MET, and its decay rate signed by whether it sustains the
// task (+rate if MET ≥ T, −rate otherwise; a non-sustaining rate is > 0, so the sign is never lost),
// at the worker's own index, so the content does not depend on which thread evaluated it. The HS(t)
// percentiles order the magnitudes (every worker); the reduction percentiles the non-negative values,
// which sort after the non-sustaining workers' negative ones. Uninitialised huge-page buffers
// (engine/outcome_buffer.hpp): the parallel loop writes every element first.
struct JointOutcomeArrays {
  explicit JointOutcomeArrays(std::uint64_t workers) : met_s(workers), signed_rate(workers) {}
  engine::OutcomeBuffer met_s;
  engine::OutcomeBuffer signed_rate;
};

template <class Transform>
PercentileValues percentiles_of(const engine::QuantileSketch& sketch, bool decreasing, Transform transform) {
  PercentileValues out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double p = engine::kReportPercentiles[i];
    out[i] = transform(sketch.quantile(decreasing ? 1.0 - p : p));
  }
  return out;
}

// The moments of 1 − c from those of c: mean and bounds mirror, the SD is unchanged.
void fill_reduction_moments(DistributionSummary& d, const engine::RunningStats& capacity) {
  d.count = capacity.count();
  if (d.count == 0) return;
  d.mean = 1.0 - capacity.mean();
  d.sd = capacity.sd();
  d.min = 1.0 - capacity.max();
  d.max = 1.0 - capacity.min();
  if (d.count >= 2 && std::isfinite(d.sd)) {
    const engine::ConfidenceInterval c = engine::mean_confidence_interval(capacity);
    d.mean_ci95 = {1.0 - c.upper, 1.0 - c.lower};
  }
}

}  // namespace

PopulationSummary run_population(const Study& study, const StaticTaskModel& model, std::uint64_t workers,
                                 const engine::RunOptions& options) {
  const WorkerSampler sampler(study, model);
  const std::vector<ReportedJoint>& joints = model.joints();
  const std::size_t joint_count = joints.size();
  const double duration_s = study.task.duration_s;
  const std::vector<double> times = reporting_times(study.task);
  const bool exact = workers <= kExactQuantileWorkerLimit;

  std::vector<JointOutcomeArrays> stored;
  if (exact)
    for (std::size_t j = 0; j < joint_count; ++j) stored.emplace_back(workers);

  const auto make = [&] {
    BlockAccumulator acc;
    acc.moments.resize(joint_count);
    for (JointMoments& m : acc.moments) m.exhausted.assign(times.size(), 0);
    if (!exact)
      for (std::size_t j = 0; j < joint_count; ++j) acc.sketches.emplace_back(options.block_size);
    return acc;
  };
  const auto per_block = [&](std::uint64_t first, std::uint64_t end, BlockAccumulator& acc) {
    std::array<BlockSums, kMaxReportedJoints> sums{};
    WorkerBatch batch;
    JointOutcomeLanes lanes;
    for (std::uint64_t batch_first = first; batch_first < end; batch_first += kWorkerBatch) {
      sampler.draw_batch(batch_first, batch);
      const std::size_t batch_size = std::min<std::uint64_t>(end - batch_first, kWorkerBatch);
      for (std::size_t j = 0; j < joint_count; ++j) {
        evaluate_joint_lanes(joints[j], batch, lanes);
        BlockSums& b = sums[j];
        JointMoments& m = acc.moments[j];
        for (std::size_t l = 0; l < batch_size; ++l) {
          const double met_s = lanes.met_s[l];
          const double rate = lanes.decay_rate_per_s[l];
          b.met_s.add(met_s);
          const bool sustains = met_s >= duration_s;
          if (sustains) {
            b.capacity_at_end.add(std::exp(-rate * duration_s));
          } else {
            ++m.not_sustaining;
            for (std::size_t t = 0; t < times.size(); ++t) m.exhausted[t] += met_s < times[t] ? 1U : 0U;
          }
          if (exact) {
            JointOutcomeArrays& a = stored[j];
            a.met_s[batch_first + l] = met_s;
            a.signed_rate[batch_first + l] = sustains ? rate : -rate;
          } else {
            JointSketches& s = acc.sketches[j];
            s.met_s.add(met_s);
            s.rate.add(rate);
            if (sustains) s.sustained_rate.add(rate);
          }
        }
      }
    }
    for (std::size_t j = 0; j < joint_count; ++j) {
      acc.moments[j].met_s = sums[j].met_s.to_running_stats();
      acc.moments[j].capacity_at_end = sums[j].capacity_at_end.to_running_stats();
    }
    // Sort the sketches' staging runs here, in the block's own task, so that the serial block-order
    // fold only merges sorted runs (the result is the same either way, engine/quantile_sketch.hpp).
    for (JointSketches& s : acc.sketches) {
      s.met_s.seal();
      s.rate.seal();
      s.sustained_rate.seal();
    }
  };
  const BlockAccumulator total = engine::reduce_blocks(workers, options, make, per_block);

  PopulationSummary summary;
  summary.workers = workers;
  summary.seed = study.seed;
  summary.time_s = times;
  const int concurrency =
      options.threads == 0 ? tbb::task_arena::automatic : static_cast<int>(options.threads);
  tbb::task_arena arena(concurrency);
  // Exact mode: the three selections of every joint, in parallel (each is independent of the others
  // and of the thread count).
  constexpr std::size_t kSelectionsPerJoint = 3;
  std::vector<std::optional<OrderStatistics>> order(exact ? kSelectionsPerJoint * joint_count : 0);
  if (exact) {
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, order.size(), [&](std::size_t k) {
        const JointOutcomeArrays& a = stored[k / kSelectionsPerJoint];
        const std::uint64_t not_sustaining = total.moments[k / kSelectionsPerJoint].not_sustaining;
        using engine::SelectOrder;
        switch (k % kSelectionsPerJoint) {
          case 0:
            order[k].emplace(a.met_s.values(), 0, workers, false, SelectOrder::value);
            break;
          case 1:
            order[k].emplace(a.signed_rate.values(), 0, workers, true, SelectOrder::magnitude);
            break;
          default:
            if (not_sustaining < workers)
              order[k].emplace(a.signed_rate.values(), not_sustaining, workers - not_sustaining, false,
                               SelectOrder::value);
        }
      });
    });
  }
  for (std::size_t j = 0; j < joint_count; ++j) {
    JointPopulation& out = summary.joints.emplace_back();
    out.label = joints[j].label;
    const JointMoments& m = total.moments[j];
    out.met_s = moments_summary(m.met_s);
    fill_reduction_moments(out.reduction_at_end, m.capacity_at_end);
    out.not_sustaining = m.not_sustaining;
    out.fraction_not_sustaining = static_cast<double>(m.not_sustaining) / static_cast<double>(workers);
    const auto identity = [](double x) { return x; };
    const auto reduction = [&](double r) { return -std::expm1(-r * duration_s); };
    for (std::size_t t = 0; t < times.size(); ++t)
      out.fraction_exhausted.push_back(static_cast<double>(m.exhausted[t]) / static_cast<double>(workers));
    const auto hs_at = [](double t) { return [t](double r) { return std::exp(-r * t); }; };
    if (exact) {
      const std::optional<OrderStatistics>* joint_order = &order[kSelectionsPerJoint * j];
      out.met_s.percentiles = joint_order[0]->percentiles(identity);
      if (joint_order[2]) out.reduction_at_end.percentiles = joint_order[2]->percentiles(reduction);
      for (double t : times) out.normalized_strength.push_back(joint_order[1]->percentiles(hs_at(t)));
    } else {
      const JointSketches& s = total.sketches[j];
      out.met_s.percentiles = percentiles_of(s.met_s, false, identity);
      if (s.sustained_rate.count() > 0)
        out.reduction_at_end.percentiles = percentiles_of(s.sustained_rate, false, reduction);
      for (double t : times) out.normalized_strength.push_back(percentiles_of(s.rate, true, hs_at(t)));
      summary.quantile_rank_error_bound =
          std::max({summary.quantile_rank_error_bound, s.met_s.rank_error_bound(), s.rate.rank_error_bound(),
                    s.sustained_rate.rank_error_bound()});
    }
  }
  summary.quantile_method =
      exact ? "exact (Hyndman-Fan type 7)" : "streaming sketch (engine/quantile_sketch.hpp)";
  return summary;
}

}  // namespace ergopop::studies
