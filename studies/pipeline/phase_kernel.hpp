#pragma once
// The one cycle kernel of a task of phases (studies/pipeline/phase_task_model.hpp): one worker's fatigue at
// one joint over the whole task without expanding the shift, under any fatigue model whose steps map the
// capacity affinely (models/cyclic_capacity.hpp). The kernel owns what every such model shares: the lane
// loop (eight workers of a batch per pass over the cycle, each step's coefficients read once), the one
// torque sum, the relative load (studies/pipeline/strength_lanes.hpp), the walk over the probes, the count of
// the capable, the cycle's map and critical capacity, and the exact pass inside the exhausted cycle; from
// there studies/pipeline/cycle_reporting.hpp gives the outcome. A step law (`Law`, one per joint) supplies
// only what a work step, a rest step and a probe do to its state: Ma's (studies/pipeline/ma_step_law.hpp,
// "ma" and "ma_recovery") and the 3CC's ideal-gain reduction (studies/pipeline/compartment_step_law.hpp).
// Why this is exact and how the run state works: docs/phase_kernel.md.
//
// Within a run of work steps from the map (a0, b0) the kernel keeps per lane the run state (u, v): the
// capacity x at the run's start has become (x + v)/u, so a step ending at relative load f exhausts iff
// x ≤ f·u − v (v ≡ 0 under Ma). A law provides:
//   Worker, worker(resistance_min)  a worker's own part of the law (Ma's 1/(60 m); nothing for the 3CC);
//   kOffset                         false when v stays 0 (the kernel then never reads it);
//   kLargestRunScale                u past which a run is closed and a new one begun (∞: never); a law that
//                                   closes runs has u the same for every worker;
//   rest_keep(s, Δt), rest_keep_within(t)  g of c ↦ g·c + (1 − g) over rest step s, over its first t;
//   work_step(s, Δt), work<kExact>(step, f, worker, u, v)  a work step's worker-independent part, then its
//                                   move of (u, v) at load f, returning its reach: a lane whose largest
//                                   reach under the fast arithmetic (kExact false) is not ≤ kFastReach has
//                                   its pass run again exactly (kFastReach ∞: the fast arithmetic is exact);
//   probe_point(t), probe(point, f, worker, u, v, up, vp)  the run state t into a work step;
//   rest(s, Δt, t, c), exhaustion(s, Δt, t, f, worker, c)  the exact pass over the first t of a step:
//                                   c moved, or the offset within the step at which c reaches f (else ∞).
// Allocation-free once built; const members are safe to call from several threads.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "studies/pipeline/cycle_reporting.hpp"
#include "studies/pipeline/phase_step_strength.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/strength_lanes.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

// The body factors of L workers (phase_task_model.hpp, body_factors), factor-major.
template <std::size_t L>
using LaneBodies = std::array<std::array<double, L>, 6>;

// The torque (N·m) of lane l at a step of coefficients k: the one torque sum of the phase kernels.
template <std::size_t L>
[[nodiscard]] inline double torque_nm(const TorqueCoefficients& k, const LaneBodies<L>& body,
                                      std::size_t l) noexcept {
  return k[0] * body[0][l] + k[1] * body[1][l] + k[2] * body[2][l] + k[3] * body[3][l] + k[4] * body[4][l] +
         k[5] * body[5][l];
}

// Joint j's torque (N·m) of lane l at step s: τ₀ + s·Δτ standing (phase_task_model.hpp, CoupleShareTerms).
template <std::size_t L>
[[nodiscard]] inline double step_torque_nm(const PhaseTaskModel& model, std::size_t j, std::size_t s,
                                           const LaneBodies<L>& body, std::size_t l) noexcept {
  const double base = torque_nm<L>(model.coefficients(j)[s], body, l);
  if (!model.shares_couples()) return base;
  const CoupleShareTerms& share = model.couple_share()[s];
  return base + torque_nm<L>(share.right, body, l) / torque_nm<L>(share.total, body, l) *
                    torque_nm<L>(model.shift_coefficients(j)[s], body, l);
}

[[nodiscard]] inline LaneBodies<1> one_lane(const TorqueCoefficients& body) noexcept {
  return {{{body[0]}, {body[1]}, {body[2]}, {body[3]}, {body[4]}, {body[5]}}};
}

// What the work–rest search keeps per worker and joint of the prepared task (PhaseKernel::evaluate_batch's
// prepared_out): the
// cycle's map and critical capacity (critical NaN: no strength) and, when a cycle started at capacity 1
// exhausts (critical ≥ 1), the exact pass's offset of exhaustion in it over the whole cycle (∞: none found;
// NaN when not evaluated). A rest appended after the cycle changes neither.
struct PreparedCycle {
  CycleProbe cycle;
  double exhaustion_from_full_s = std::numeric_limits<double>::quiet_NaN();
};

template <class Law>
class PhaseKernel : public CycleReporting {
 public:
  using Worker = typename Law::Worker;

  [[nodiscard]] const PhaseTaskModel& model() const { return *model_; }

  // Joint j of `worker`: endurance, exhausted cycle, and its capacity at each reporting time (size
  // time_count(), kExhaustedCapacity once exhausted). `probes`: the caller's scratch, size ≥ probe_count().
  // Allocation-free.
  ShiftOutcome evaluate(std::size_t j, const WorkerDraws& worker, std::span<CycleProbe> probes,
                        std::span<double> capacity_out) const noexcept;

  // The eight workers of `batch` at once (the first `lanes` of them reported), bitwise as evaluate() gives
  // each. probes: kWorkerBatch × probe_count(), capacity_out kWorkerBatch × time_count() (lane-major), out
  // kWorkerBatch. Allocation-free. `capable_per_step` (size PhaseTaskModel::step_count(), or empty for
  // none): adds, per loaded step, how many of the `lanes` workers are capable of it (f < 1: strength above
  // the torque, as 3DSSPP's percent capable, studies/runs/percent_capable.hpp). `prepared_out` (size
  // `lanes`, or empty for none): each lane's PreparedCycle, for the work–rest search
  // (studies/runs/work_rest_search.hpp).
  void evaluate_batch(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                      std::span<CycleProbe> probes, std::span<double> capacity_out,
                      std::span<ShiftOutcome> out, std::span<std::uint64_t> capable_per_step = {},
                      std::span<PreparedCycle> prepared_out = {}) const noexcept;

  // The work–rest search's route: on the kernel of a task with one rest appended to its cycle
  // (PhaseTaskModel's rested constructor: the model's last step is that rest), the eight workers of `batch`
  // (the first `lanes`), whose cycles in the task without that rest are `prepared` (evaluate_batch's
  // prepared_out there), bitwise as evaluate_batch gives their outcomes
  // and their capacities at the last reporting time (capacity_out's last entry per lane; the others are left
  // as they were). The appended rest's map and probes follow from the prepared cycle as in cycle_pass's
  // rest segment (a rest moves no critical capacity); when the shift's cut end or the last reporting time
  // falls inside the prepared cycle, the pass runs up to that probe only. Sizes as evaluate_batch's.
  void evaluate_batch_after_rest(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                 std::span<const PreparedCycle> prepared, std::span<CycleProbe> probes,
                                 std::span<double> capacity_out, std::span<ShiftOutcome> out) const noexcept;

 protected:
  // `laws`: joint j's step law at j. `model` must outlive this.
  PhaseKernel(double duration_s, const PhaseTaskModel& model, std::span<const double> times_s,
              std::vector<Law> laws)
      : CycleReporting(duration_s, model, times_s), model_(&model), laws_(std::move(laws)) {
    // Whether the exact pass over a whole cycle, and over the cut one, takes every step but the last whole
    // (each step's min(Δt, limit − start) is its Δt): then a rested task's exact pass from a full capacity
    // is its prepared task's (PreparedCycle::exhaustion_from_full_s).
    const std::vector<double>& dt = model.step_duration_s();
    const std::vector<double>& start = model.step_start_s();
    for (std::size_t s = 0; s + 1 < dt.size(); ++s) {
      fits_in_cycle_ = fits_in_cycle_ && cycle_s_ - start[s] >= dt[s];
      fits_in_partial_ = fits_in_partial_ && partial_s_ - start[s] >= dt[s];
    }
  }

  // A worker of body factors `body`, one strength `strength_nm` (none when not positive: MET 0) or one per
  // step, and its own part of the law.
  [[nodiscard]] ShiftOutcome evaluate_body(std::size_t j, const TorqueCoefficients& body, double strength_nm,
                                           const Worker& worker, std::span<CycleProbe> probes,
                                           std::span<double> capacity_out) const noexcept;
  [[nodiscard]] ShiftOutcome evaluate_body(std::size_t j, const TorqueCoefficients& body,
                                           const WorkerStepStrength& strength, const Worker& worker,
                                           std::span<CycleProbe> probes,
                                           std::span<double> capacity_out) const noexcept;

  const PhaseTaskModel* model_;
  std::vector<Law> laws_;
  bool fits_in_cycle_ = true;
  bool fits_in_partial_ = true;

 private:
  // One pass over the cycle for L lanes (`strength`: strength_lanes.hpp's Lanes of L): each lane's cycle
  // map and critical capacity, its probes (lane-major, L × probe_count()), per step the capable among the
  // first `lanes` lanes with strength, and per lane the largest reach of its work steps (NaN ignored).
  // Stopped once probes [0, probe_end) are written (then `cycle` is not set and `reach` covers the steps
  // passed).
  template <bool kExact, std::size_t L, class Lanes>
  void cycle_pass(std::size_t j, const LaneBodies<L>& body, const Lanes& strength,
                  const std::array<Worker, L>& worker, std::size_t lanes, std::span<CycleProbe> probes,
                  std::array<CycleProbe, L>& cycle, std::array<double, L>& reach,
                  std::span<std::uint64_t> capable_per_step,
                  std::size_t probe_end = std::numeric_limits<std::size_t>::max()) const noexcept;
  // One worker (`Strength`: SingleStrength or WorkerStepStrength): the exact cycle pass and the outcome.
  template <class Strength>
  [[nodiscard]] ShiftOutcome evaluate_with(std::size_t j, const LaneBodies<1>& body, const Strength& strength,
                                           const Worker& worker, std::span<CycleProbe> probes,
                                           std::span<double> capacity_out) const noexcept;
  // From the cycle pass to the outcome: the exhausted cycle, the exact time within it, the capacities.
  template <class Strength>
  [[nodiscard]] ShiftOutcome finish(std::size_t j, const LaneBodies<1>& body, const Strength& strength,
                                    const Worker& worker, const CycleProbe& cycle,
                                    std::span<const CycleProbe> probes,
                                    std::span<double> capacity_out) const noexcept;
  // The exact time of exhaustion within a cycle that starts at capacity c and lasts `limit_s`, or ∞.
  template <class Strength>
  [[nodiscard]] double exhaustion_in_cycle(std::size_t j, const LaneBodies<1>& body, const Strength& strength,
                                           const Worker& worker, double c, double limit_s) const noexcept;
  // The pass over the cycle for the eight lanes of `batch`, then again exactly for a lane with strength that
  // the fast arithmetic does not cover: per lane its body factors, own law part, cycle and probes.
  template <class Lanes>
  void lane_cycles(std::size_t j, const WorkerBatch& batch, std::size_t lanes, const Lanes& strength,
                   std::span<CycleProbe> probes, LaneBodies<kWorkerBatch>& body,
                   std::array<Worker, kWorkerBatch>& worker, std::array<CycleProbe, kWorkerBatch>& cycle,
                   std::span<std::uint64_t> capable_per_step) const noexcept;
  // Per lane of `batch` its body factors and own law part.
  void lane_setup(std::size_t j, const WorkerBatch& batch, LaneBodies<kWorkerBatch>& body,
                  std::array<Worker, kWorkerBatch>& worker) const noexcept;
  // The probes [0, probe_end) by the pass (exactly again for a lane the fast arithmetic does not cover).
  template <class Lanes>
  void lane_probes(std::size_t j, std::size_t lanes, const Lanes& strength, std::size_t probe_end,
                   const LaneBodies<kWorkerBatch>& body, const std::array<Worker, kWorkerBatch>& worker,
                   std::span<CycleProbe> probes) const noexcept;
  // The probes of the prepared cycle that the target reads and the pass must give: [0, end).
  [[nodiscard]] std::size_t prepared_probe_end() const noexcept;
  template <class Lanes>
  void rested_lanes(std::size_t j, const WorkerBatch& batch, std::size_t lanes, const Lanes& strength,
                    std::span<const PreparedCycle> prepared, std::span<CycleProbe> probes,
                    std::span<double> capacity_out, std::span<ShiftOutcome> out) const noexcept;
  template <class Lanes>
  void evaluate_lanes(std::size_t j, const WorkerBatch& batch, std::size_t lanes, const Lanes& strength,
                      std::span<CycleProbe> probes, std::span<double> capacity_out,
                      std::span<ShiftOutcome> out, std::span<std::uint64_t> capable_per_step,
                      std::span<PreparedCycle> prepared_out) const noexcept;
};

namespace detail {

inline double larger(double current, double candidate) noexcept {
  return candidate > current ? candidate : current;  // NaN candidates (0·∞) leave current
}

template <std::size_t L>
[[nodiscard]] inline LaneBodies<1> lane_body(const LaneBodies<L>& body, std::size_t l) noexcept {
  return one_lane(TorqueCoefficients{body[0][l], body[1][l], body[2][l], body[3][l], body[4][l], body[5][l]});
}

}  // namespace detail

template <class Law>
template <bool kExact, std::size_t L, class Lanes>
void PhaseKernel<Law>::cycle_pass(std::size_t j, const LaneBodies<L>& body, const Lanes& strength,
                                  const std::array<Worker, L>& worker, std::size_t lanes,
                                  std::span<CycleProbe> probes, std::array<CycleProbe, L>& cycle,
                                  std::array<double, L>& reach, std::span<std::uint64_t> capable_per_step,
                                  std::size_t probe_end) const noexcept {
  using detail::larger;
  const Law& law = laws_[j];
  const std::vector<double>& dt = model_->step_duration_s();
  const std::vector<double>& start = model_->step_start_s();
  const std::size_t probe_count = probe_offset_s_.size();
  const auto load_of = [&](std::size_t s, std::size_t l) {
    return strength.relative_load(l, std::abs(step_torque_nm<L>(*model_, j, s, body, l)), s);
  };
  // x ≤ f·u − v, and the run's map (b0 + v)/u (v ≡ 0: kOffset false).
  const auto bound = [](double f, double u, double v) { return Law::kOffset ? f * u - v : f * u; };
  const auto offset = [](double b0, double v) { return Law::kOffset ? b0 + v : b0; };
  // The map from the cycle's start, c ↦ a·c + b, and the critical start capacity so far.
  std::array<double, L> a;
  std::array<double, L> b{};
  std::array<double, L> critical;
  a.fill(1.0);
  critical.fill(-std::numeric_limits<double>::infinity());
  reach.fill(0.0);
  std::size_t p = 0;
  for (const CycleSegment& segment : model_->segments(j)) {
    std::size_t s = segment.first_step;
    if (segment.rest) {
      for (; p < probe_count && probe_step_[p] == s; ++p) {
        const double g = law.rest_keep_within(probe_offset_s_[p] - start[s]);
        for (std::size_t l = 0; l < L; ++l)
          probes[l * probe_count + p] = {{a[l] * g, b[l] * g + (1.0 - g)}, critical[l]};
      }
      if (p >= probe_end) return;
      const double g = law.rest_keep(s, dt[s]);
      for (std::size_t l = 0; l < L; ++l) {
        a[l] *= g;
        b[l] = b[l] * g + (1.0 - g);
      }
      continue;
    }
    // A run of work steps (f > 0: PhaseTaskModel::segments(j)) from the map (a0, b0); run_max is the largest
    // bound over the steps' ends (a step's start never exhausts unless its end does: docs/phase_kernel.md).
    std::array<double, L> a0 = a;
    std::array<double, L> b0 = b;
    std::array<double, L> u;
    std::array<double, L> v{};
    std::array<double, L> run_max;
    u.fill(1.0);
    run_max.fill(-std::numeric_limits<double>::infinity());
    const auto close_run = [&] {
      for (std::size_t l = 0; l < L; ++l) {
        critical[l] = larger(critical[l], (run_max[l] - b0[l]) / a0[l]);
        a[l] = a0[l] / u[l];
        b[l] = offset(b0[l], v[l]) / u[l];
      }
    };
    while (s < segment.end_step) {
      for (; p < probe_count && probe_step_[p] == s; ++p) {
        const auto point = law.probe_point(probe_offset_s_[p] - start[s]);
        for (std::size_t l = 0; l < L; ++l) {
          const double f = load_of(s, l);
          double up = 0.0;
          double vp = 0.0;
          law.probe(point, f, worker[l], u[l], v[l], up, vp);
          probes[l * probe_count + p] = {
              {a0[l] / up, offset(b0[l], vp) / up},
              larger(critical[l], (larger(run_max[l], bound(f, up, vp)) - b0[l]) / a0[l])};
        }
      }
      if (p >= probe_end) return;
      const std::size_t next =
          p < probe_count && probe_step_[p] < segment.end_step ? probe_step_[p] : segment.end_step;
      for (std::size_t step = s; step < next; ++step) {
        const auto map = law.work_step(step, dt[step]);
        std::array<double, L> f;  // kept for the count of the capable
        for (std::size_t l = 0; l < L; ++l) {
          f[l] = load_of(step, l);
          const double x = law.template work<kExact>(map, f[l], worker[l], u[l], v[l]);
          reach[l] = x > reach[l] ? x : reach[l];
          const double end = bound(f[l], u[l], v[l]);  // the step's end
          run_max[l] = end > run_max[l] ? end : run_max[l];
        }
        if (!capable_per_step.empty()) {
          std::uint64_t capable = 0;
          for (std::size_t l = 0; l < lanes; ++l) capable += strength.has_strength(l) && f[l] < 1.0 ? 1U : 0U;
          capable_per_step[step] += capable;
        }
        if constexpr (Law::kLargestRunScale < std::numeric_limits<double>::infinity()) {
          if (u[0] > Law::kLargestRunScale) {
            close_run();
            a0 = a;
            b0 = b;
            u.fill(1.0);
            v.fill(0.0);
            run_max.fill(-std::numeric_limits<double>::infinity());
          }
        }
      }
      s = next;
    }
    close_run();
  }
  // Probes at the cycle's end (an offset equal to its length never occurs; kept for safety).
  for (; p < probe_count; ++p)
    for (std::size_t l = 0; l < L; ++l) probes[l * probe_count + p] = {{a[l], b[l]}, critical[l]};
  for (std::size_t l = 0; l < L; ++l) cycle[l] = {{a[l], b[l]}, critical[l]};
}

template <class Law>
template <class Strength>
double PhaseKernel<Law>::exhaustion_in_cycle(std::size_t j, const LaneBodies<1>& body,
                                             const Strength& strength, const Worker& worker, double c,
                                             double limit_s) const noexcept {
  const Law& law = laws_[j];
  const std::vector<double>& dt = model_->step_duration_s();
  const std::vector<double>& start = model_->step_start_s();
  for (const CycleSegment& segment : model_->segments(j)) {
    for (std::size_t s = segment.first_step; s < segment.end_step; ++s) {
      if (start[s] >= limit_s) return std::numeric_limits<double>::infinity();
      const double step_s = std::min(dt[s], limit_s - start[s]);
      if (segment.rest) {
        c = law.rest(s, dt[s], step_s, c);
        continue;
      }
      const double f = strength.relative_load(std::abs(step_torque_nm<1>(*model_, j, s, body, 0)), s);
      const double within = law.exhaustion(s, dt[s], step_s, f, worker, c);
      if (std::isfinite(within)) return start[s] + within;
    }
  }
  return std::numeric_limits<double>::infinity();
}

template <class Law>
template <class Strength>
ShiftOutcome PhaseKernel<Law>::finish(std::size_t j, const LaneBodies<1>& body, const Strength& strength,
                                      const Worker& worker, const CycleProbe& cycle,
                                      std::span<const CycleProbe> probes,
                                      std::span<double> capacity_out) const noexcept {
  return outcome(cycle, probes, capacity_out, [&](double c, double limit_s) {
    return exhaustion_in_cycle(j, body, strength, worker, c, limit_s);
  });
}

template <class Law>
template <class Strength>
ShiftOutcome PhaseKernel<Law>::evaluate_with(std::size_t j, const LaneBodies<1>& body,
                                             const Strength& strength, const Worker& worker,
                                             std::span<CycleProbe> probes,
                                             std::span<double> capacity_out) const noexcept {
  std::array<CycleProbe, 1> cycle;
  std::array<double, 1> reach;
  cycle_pass<true, 1>(j, body, one_lane(strength), {worker}, 1, probes, cycle, reach, {});
  return finish(j, body, strength, worker, cycle[0], probes, capacity_out);
}

template <class Law>
ShiftOutcome PhaseKernel<Law>::evaluate_body(std::size_t j, const TorqueCoefficients& body,
                                             double strength_nm, const Worker& worker,
                                             std::span<CycleProbe> probes,
                                             std::span<double> capacity_out) const noexcept {
  // No strength (the normal law's far lower tail): the first load cannot be held (f = ∞, MET 0).
  if (!(strength_nm > 0.0)) return no_strength(capacity_out);
  return evaluate_with(j, one_lane(body), SingleStrength{1.0 / strength_nm}, worker, probes, capacity_out);
}

template <class Law>
ShiftOutcome PhaseKernel<Law>::evaluate_body(std::size_t j, const TorqueCoefficients& body,
                                             const WorkerStepStrength& strength, const Worker& worker,
                                             std::span<CycleProbe> probes,
                                             std::span<double> capacity_out) const noexcept {
  return evaluate_with(j, one_lane(body), strength, worker, probes, capacity_out);
}

template <class Law>
ShiftOutcome PhaseKernel<Law>::evaluate(std::size_t j, const WorkerDraws& worker,
                                        std::span<CycleProbe> probes,
                                        std::span<double> capacity_out) const noexcept {
  const ReportedJoint& joint = model_->strengths().joints()[j];
  const TorqueCoefficients body = body_factors(worker.stature_m, worker.mass_kg);
  const Worker own = Law::worker(worker.resistance_min[joint.group_slot]);
  if (const StepStrengthTable* table = model_->step_strength(j))
    return evaluate_body(j, body, worker_step_strength(*table, joint, worker), own, probes, capacity_out);
  return evaluate_body(j, body, worker_strength_nm(joint, worker), own, probes, capacity_out);
}

template <class Law>
void PhaseKernel<Law>::evaluate_batch(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                      std::span<CycleProbe> probes, std::span<double> capacity_out,
                                      std::span<ShiftOutcome> out, std::span<std::uint64_t> capable_per_step,
                                      std::span<PreparedCycle> prepared_out) const noexcept {
  with_strength_lanes(
      model_->step_strength(j), model_->strengths().joints()[j], batch, [&](const auto& strength) {
        evaluate_lanes(j, batch, lanes, strength, probes, capacity_out, out, capable_per_step, prepared_out);
      });
}

template <class Law>
template <class Lanes>
void PhaseKernel<Law>::lane_cycles(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                   const Lanes& strength, std::span<CycleProbe> probes,
                                   LaneBodies<kWorkerBatch>& body, std::array<Worker, kWorkerBatch>& worker,
                                   std::array<CycleProbe, kWorkerBatch>& cycle,
                                   std::span<std::uint64_t> capable_per_step) const noexcept {
  constexpr std::size_t L = kWorkerBatch;
  const std::size_t probe_count = probe_offset_s_.size();
  lane_setup(j, batch, body, worker);
  std::array<double, L> reach;
  cycle_pass<false, L>(j, body, strength, worker, lanes, probes, cycle, reach, capable_per_step);
  for (std::size_t l = 0; l < lanes; ++l) {
    // A step the fast arithmetic does not cover (Ma: a long frame, a tiny m, a step that cannot be held):
    // the lane again, exactly.
    if (!strength.has_strength(l) || reach[l] <= Law::kFastReach) continue;
    std::array<CycleProbe, 1> lane_cycle{cycle[l]};
    std::array<double, 1> unused;
    cycle_pass<true, 1>(j, detail::lane_body(body, l), one_lane(strength.lane(l)), {worker[l]}, 1,
                        probes.subspan(l * probe_count, probe_count), lane_cycle, unused, {});
    cycle[l] = lane_cycle[0];
  }
}

template <class Law>
template <class Lanes>
void PhaseKernel<Law>::evaluate_lanes(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                      const Lanes& strength, std::span<CycleProbe> probes,
                                      std::span<double> capacity_out, std::span<ShiftOutcome> out,
                                      std::span<std::uint64_t> capable_per_step,
                                      std::span<PreparedCycle> prepared_out) const noexcept {
  const std::size_t probe_count = probe_offset_s_.size();
  const std::size_t time_count = time_cycle_.size();
  LaneBodies<kWorkerBatch> body{};
  std::array<Worker, kWorkerBatch> worker;
  std::array<CycleProbe, kWorkerBatch> cycle;
  lane_cycles(j, batch, lanes, strength, probes, body, worker, cycle, capable_per_step);
  // What a rest appended after the cycle leaves unchanged (PreparedCycle), the exact pass from a full
  // capacity over the whole cycle where a cycle so started exhausts.
  for (std::size_t l = 0; l < prepared_out.size(); ++l) {
    PreparedCycle& kept = prepared_out[l];
    kept = PreparedCycle{};
    if (!strength.has_strength(l)) {
      kept.cycle.critical = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    kept.cycle = cycle[l];
    if (cycle[l].critical >= 1.0)
      kept.exhaustion_from_full_s =
          exhaustion_in_cycle(j, detail::lane_body(body, l), strength.lane(l), worker[l], 1.0,
                              std::numeric_limits<double>::infinity());
  }
  for (std::size_t l = 0; l < lanes; ++l) {
    const std::span<double> lane_capacity = capacity_out.subspan(l * time_count, time_count);
    out[l] = strength.has_strength(l)
                 ? finish(j, detail::lane_body(body, l), strength.lane(l), worker[l], cycle[l],
                          probes.subspan(l * probe_count, probe_count), lane_capacity)
                 : no_strength(lane_capacity);
  }
}

template <class Law>
void PhaseKernel<Law>::lane_setup(std::size_t j, const WorkerBatch& batch, LaneBodies<kWorkerBatch>& body,
                                  std::array<Worker, kWorkerBatch>& worker) const noexcept {
  const ReportedJoint& joint = model_->strengths().joints()[j];
  for (std::size_t l = 0; l < kWorkerBatch; ++l) {
    worker[l] = Law::worker(batch.resistance_min[joint.group_slot][l]);
    const TorqueCoefficients factors = body_factors(batch.stature_m[l], batch.mass_kg[l]);
    for (std::size_t i = 0; i < 6; ++i) body[i][l] = factors[i];
  }
}

template <class Law>
template <class Lanes>
void PhaseKernel<Law>::lane_probes(std::size_t j, std::size_t lanes, const Lanes& strength,
                                   std::size_t probe_end, const LaneBodies<kWorkerBatch>& body,
                                   const std::array<Worker, kWorkerBatch>& worker,
                                   std::span<CycleProbe> probes) const noexcept {
  // A lane whose steps before the stop all stay within the fast arithmetic's reach has there the bits of
  // the exact pass (exp_small is the fast polynomial up to kFastReach), so re-passing it as lane_cycles would
  // after the whole cycle gives its probes unchanged.
  const std::size_t probe_count = probe_offset_s_.size();
  std::array<CycleProbe, kWorkerBatch> cycle;
  std::array<double, kWorkerBatch> reach;
  cycle_pass<false, kWorkerBatch>(j, body, strength, worker, lanes, probes, cycle, reach, {}, probe_end);
  for (std::size_t l = 0; l < lanes; ++l) {
    if (!strength.has_strength(l) || reach[l] <= Law::kFastReach) continue;
    std::array<CycleProbe, 1> lane_cycle;
    std::array<double, 1> unused;
    cycle_pass<true, 1>(j, detail::lane_body(body, l), one_lane(strength.lane(l)), {worker[l]}, 1,
                        probes.subspan(l * probe_count, probe_count), lane_cycle, unused, {}, probe_end);
  }
}

template <class Law>
std::size_t PhaseKernel<Law>::prepared_probe_end() const noexcept {
  const double rest_start_s = model_->step_start_s()[model_->step_count() - 1];
  std::size_t end = 0;
  const auto needs = [&](std::size_t p) {
    if (probe_offset_s_[p] > 0.0 && probe_offset_s_[p] < rest_start_s) end = std::max(end, p + 1);
  };
  if (partial_s_ > 0.0) needs(end_probe_);
  if (!time_probe_.empty()) needs(time_probe_.back());
  return end;
}

template <class Law>
void PhaseKernel<Law>::evaluate_batch_after_rest(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                                 std::span<const PreparedCycle> prepared,
                                                 std::span<CycleProbe> probes, std::span<double> capacity_out,
                                                 std::span<ShiftOutcome> out) const noexcept {
  with_strength_lanes(model_->step_strength(j), model_->strengths().joints()[j], batch,
                      [&](const auto& strength) {
                        rested_lanes(j, batch, lanes, strength, prepared, probes, capacity_out, out);
                      });
}

template <class Law>
template <class Lanes>
void PhaseKernel<Law>::rested_lanes(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                    const Lanes& strength, std::span<const PreparedCycle> prepared,
                                    std::span<CycleProbe> probes, std::span<double> capacity_out,
                                    std::span<ShiftOutcome> out) const noexcept {
  const Law& law = laws_[j];
  const std::size_t probe_count = probe_offset_s_.size();
  const std::size_t time_count = time_cycle_.size();
  const std::size_t s = model_->step_count() - 1;
  const double rest_start_s = model_->step_start_s()[s];
  const double keep = law.rest_keep(s, model_->step_duration_s()[s]);
  LaneBodies<kWorkerBatch> body{};
  std::array<Worker, kWorkerBatch> worker;
  lane_setup(j, batch, body, worker);
  const std::size_t probe_end = prepared_probe_end();
  if (probe_end > 0) lane_probes(j, lanes, strength, probe_end, body, worker, probes);
  // The probes the target reads (the cut end's, the last reporting time's) that the pass has not given:
  // in the appended rest, g of cycle_pass's rest segment at that offset, the same for every lane; at the
  // cycle's start, the identity (as the pass gives it).
  std::array<std::size_t, 2> rest_probe{};
  std::array<double, 2> rest_probe_keep{};
  std::size_t rest_probes = 0;
  const auto add_rest_probe = [&](std::size_t p) {
    if (p < probe_end || (rest_probes == 1 && rest_probe[0] == p)) return;
    rest_probe[rest_probes] = p;
    rest_probe_keep[rest_probes++] =
        probe_offset_s_[p] < rest_start_s ? 1.0 : law.rest_keep_within(probe_offset_s_[p] - rest_start_s);
  };
  if (partial_s_ > 0.0) add_rest_probe(end_probe_);
  add_rest_probe(time_probe_.back());
  for (std::size_t l = 0; l < lanes; ++l) {
    const std::span<double> lane_capacity = capacity_out.subspan(l * time_count, time_count);
    if (!strength.has_strength(l)) {
      out[l] = no_strength(lane_capacity);
      continue;
    }
    const CycleProbe& work = prepared[l].cycle;
    const std::span<CycleProbe> lane = probes.subspan(l * probe_count, probe_count);
    const double a = work.map.a;
    const double b = work.map.b;
    for (std::size_t r = 0; r < rest_probes; ++r) {
      const double g = rest_probe_keep[r];
      lane[rest_probe[r]] = probe_offset_s_[rest_probe[r]] < rest_start_s
                                ? CycleProbe{}
                                : CycleProbe{{a * g, b * g + (1.0 - g)}, work.critical};
    }
    const CycleProbe cycle{{a * keep, b * keep + (1.0 - keep)}, work.critical};
    // The exact pass is a function of the start capacity and the limit: from a full capacity over whole
    // prepared steps it is the prepared task's (the appended rest exhausts no one).
    const double from_full_s = prepared[l].exhaustion_from_full_s;
    const LaneBodies<1> one = detail::lane_body(body, l);
    out[l] = outcome(
        cycle, lane, lane_capacity,
        [&](double c, double limit_s) {
          if (c == 1.0 && !std::isnan(from_full_s) &&
              (limit_s == cycle_s_ ? fits_in_cycle_ : limit_s == partial_s_ && fits_in_partial_))
            return from_full_s;
          return exhaustion_in_cycle(j, one, strength.lane(l), worker[l], c, limit_s);
        },
        time_count - 1);
  }
}

}  // namespace ergopop::studies
