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
  // the torque, as 3DSSPP's percent capable, studies/runs/percent_capable.hpp).
  void evaluate_batch(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                      std::span<CycleProbe> probes, std::span<double> capacity_out,
                      std::span<ShiftOutcome> out,
                      std::span<std::uint64_t> capable_per_step = {}) const noexcept;

 protected:
  // `laws`: joint j's step law at j. `model` must outlive this.
  PhaseKernel(double duration_s, const PhaseTaskModel& model, std::span<const double> times_s,
              std::vector<Law> laws)
      : CycleReporting(duration_s, model, times_s), model_(&model), laws_(std::move(laws)) {}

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

 private:
  // One pass over the cycle for L lanes (`strength`: strength_lanes.hpp's Lanes of L): each lane's cycle
  // map and critical capacity, its probes (lane-major, L × probe_count()), per step the capable among the
  // first `lanes` lanes with strength, and per lane the largest reach of its work steps (NaN ignored).
  template <bool kExact, std::size_t L, class Lanes>
  void cycle_pass(std::size_t j, const LaneBodies<L>& body, const Lanes& strength,
                  const std::array<Worker, L>& worker, std::size_t lanes, std::span<CycleProbe> probes,
                  std::array<CycleProbe, L>& cycle, std::array<double, L>& reach,
                  std::span<std::uint64_t> capable_per_step) const noexcept;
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
  template <class Lanes>
  void evaluate_lanes(std::size_t j, const WorkerBatch& batch, std::size_t lanes, const Lanes& strength,
                      std::span<CycleProbe> probes, std::span<double> capacity_out,
                      std::span<ShiftOutcome> out, std::span<std::uint64_t> capable_per_step) const noexcept;
};

namespace detail {

inline double larger(double current, double candidate) noexcept {
  return candidate > current ? candidate : current;  // NaN candidates (0·∞) leave current
}

}  // namespace detail

template <class Law>
template <bool kExact, std::size_t L, class Lanes>
void PhaseKernel<Law>::cycle_pass(std::size_t j, const LaneBodies<L>& body, const Lanes& strength,
                                  const std::array<Worker, L>& worker, std::size_t lanes,
                                  std::span<CycleProbe> probes, std::array<CycleProbe, L>& cycle,
                                  std::array<double, L>& reach,
                                  std::span<std::uint64_t> capable_per_step) const noexcept {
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
                                      std::span<ShiftOutcome> out,
                                      std::span<std::uint64_t> capable_per_step) const noexcept {
  with_strength_lanes(
      model_->step_strength(j), model_->strengths().joints()[j], batch, [&](const auto& strength) {
        evaluate_lanes(j, batch, lanes, strength, probes, capacity_out, out, capable_per_step);
      });
}

template <class Law>
template <class Lanes>
void PhaseKernel<Law>::evaluate_lanes(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                      const Lanes& strength, std::span<CycleProbe> probes,
                                      std::span<double> capacity_out, std::span<ShiftOutcome> out,
                                      std::span<std::uint64_t> capable_per_step) const noexcept {
  constexpr std::size_t L = kWorkerBatch;
  const ReportedJoint& joint = model_->strengths().joints()[j];
  const std::size_t probe_count = probe_offset_s_.size();
  const std::size_t time_count = time_cycle_.size();
  std::array<Worker, L> worker;
  LaneBodies<L> body{};
  for (std::size_t l = 0; l < L; ++l) {
    worker[l] = Law::worker(batch.resistance_min[joint.group_slot][l]);
    const TorqueCoefficients factors = body_factors(batch.stature_m[l], batch.mass_kg[l]);
    for (std::size_t i = 0; i < 6; ++i) body[i][l] = factors[i];
  }
  std::array<CycleProbe, L> cycle;
  std::array<double, L> reach;
  cycle_pass<false, L>(j, body, strength, worker, lanes, probes, cycle, reach, capable_per_step);
  for (std::size_t l = 0; l < lanes; ++l) {
    const std::span<CycleProbe> lane_probes = probes.subspan(l * probe_count, probe_count);
    const std::span<double> lane_capacity = capacity_out.subspan(l * time_count, time_count);
    if (!strength.has_strength(l)) {
      out[l] = no_strength(lane_capacity);
      continue;
    }
    const LaneBodies<1> lane_body =
        one_lane(TorqueCoefficients{body[0][l], body[1][l], body[2][l], body[3][l], body[4][l], body[5][l]});
    std::array<CycleProbe, 1> lane_cycle{cycle[l]};
    // A step the fast arithmetic does not cover (Ma: a long frame, a tiny m, a step that cannot be held):
    // the lane again, exactly.
    if (!(reach[l] <= Law::kFastReach)) {
      std::array<double, 1> unused;
      cycle_pass<true, 1>(j, lane_body, one_lane(strength.lane(l)), {worker[l]}, 1, lane_probes, lane_cycle,
                          unused, {});
    }
    out[l] = finish(j, lane_body, strength.lane(l), worker[l], lane_cycle[0], lane_probes, lane_capacity);
  }
}

}  // namespace ergopop::studies
