#pragma once
// One worker's fatigue at one joint over a whole task of phases (studies/pipeline/phase_task_model.hpp),
// under "ma" or "ma_recovery", without expanding the shift: the cycle's steps map the capacity affinely
// (models/cyclic_capacity.hpp), so one pass over the cycle gives
//   - the cycle's map c ↦ A·c + B,
//   - its critical capacity: a cycle exhausts the worker iff it starts at c ≤ c_crit, where
//     c_crit = max over work steps k of (f_k − b_k)/a_k, (a_k, b_k) the map from the cycle's start to the end
//     of step k (the capacity falls during a work step, so it is lowest at the step's end),
//   - the map from the cycle's start to every reporting time's offset within the cycle;
// then the exhausted cycle follows in closed form (models::first_exhausted_cycle), one exact pass inside it
// finds the time (τ* = 60·m·ln(c₀/f)/f in the exhausting step), and every reported capacity is
// a(offset)·c_q + b(offset) with c_q the closed-form capacity at its cycle's start.
//
// Within a run of work steps the map is a product: a_k = a_run·exp(−ΔI_k / (60 m)), ΔI_k = Σ f·Δt, so
// c_crit of the run is (max_k f_k·exp(ΔI_k/(60 m)) − b_run)/a_run, and exp(f·Δt/(60 m)) of a motion frame
// (an argument below 2⁻⁶) is a degree-7 Taylor polynomial, exact to rounding: no transcendental per frame.
//
// The relative load of step k is f_k = |τ_k|/S: one strength per worker (calibrated, harbo_2012, and
// harbo_2012_angle folded into the terms), or for anderson_2007 the worker's strength S_k at that step's
// angle and rate (studies/pipeline/phase_step_strength.hpp); the kernels are one template over the two
// (studies/pipeline/strength_lanes.hpp, shared with the 3CC kernel), so the single-strength route keeps its
// arithmetic.
//
// Exhausted, the probes and the reporting times: studies/pipeline/cycle_reporting.hpp.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "models/cyclic_capacity.hpp"
#include "studies/input/study.hpp"
#include "studies/pipeline/cycle_reporting.hpp"
#include "studies/pipeline/phase_step_strength.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

class PhaseFatigueEvaluator : public CycleReporting {
 public:
  // `times_s`: the reporting times (studies/input/reporting_times.hpp). `model` must outlive this.
  PhaseFatigueEvaluator(const Study& study, const PhaseTaskModel& model, std::span<const double> times_s);

  [[nodiscard]] const PhaseTaskModel& model() const { return *model_; }

  // Joint j of `worker`: endurance, exhausted cycle, and its capacity at each reporting time (size
  // time_count(), kExhaustedCapacity once exhausted). `probes`: the caller's scratch, size ≥ probe_count().
  // Allocation-free.
  ShiftOutcome evaluate(std::size_t j, const WorkerDraws& worker, std::span<CycleProbe> probes,
                        std::span<double> capacity_out) const noexcept;

  // The same for a worker of strength `strength_nm`, fatigue resistance `resistance_min` and body factors
  // `body` (phase_task_model.hpp, body_factors): the route the tests hold against the expanded history.
  ShiftOutcome evaluate(std::size_t j, const TorqueCoefficients& body, double strength_nm,
                        double resistance_min, std::span<CycleProbe> probes,
                        std::span<double> capacity_out) const noexcept;

  // The same for a worker whose strength changes with the step (an anderson_2007 joint,
  // PhaseTaskModel::step_strength): the route the tests hold against the expanded history.
  ShiftOutcome evaluate(std::size_t j, const TorqueCoefficients& body, const WorkerStepStrength& strength,
                        double resistance_min, std::span<CycleProbe> probes,
                        std::span<double> capacity_out) const noexcept;

  // The relative load f = |τ|/S of `worker` at joint j in loaded step `step`, as the kernels compute it (∞
  // when the strength is not positive).
  [[nodiscard]] double relative_load(std::size_t j, std::size_t step,
                                     const WorkerDraws& worker) const noexcept;

  // The eight workers of `batch` at once (the first `lanes` of them reported), bitwise as evaluate() gives
  // each: every step's coefficients are read once per batch rather than once per worker, and the lanes'
  // computations interleave. probes: kWorkerBatch × probe_count(), capacity_out kWorkerBatch × time_count()
  // (lane-major), out kWorkerBatch. Allocation-free. `capable_per_step` (size PhaseTaskModel::step_count(),
  // or empty for none): adds, per loaded step, how many of the `lanes` workers are capable of it (f < 1:
  // strength above the torque, as 3DSSPP's percent capable, studies/runs/percent_capable.hpp).
  void evaluate_batch(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                      std::span<CycleProbe> probes, std::span<double> capacity_out,
                      std::span<ShiftOutcome> out,
                      std::span<std::uint64_t> capable_per_step = {}) const noexcept;

 private:
  // `Strength` gives f = strength.relative_load(|τ|, step) for one worker (SingleStrength or
  // WorkerStepStrength); `Lanes` the same for the eight lanes of a batch (strength_lanes.hpp).
  template <class Strength>
  [[nodiscard]] ShiftOutcome evaluate_with(std::size_t j, const TorqueCoefficients& body,
                                           const Strength& strength, double resistance_min,
                                           std::span<CycleProbe> probes,
                                           std::span<double> capacity_out) const noexcept;
  // One pass over the cycle: its map and critical capacity, and the probes.
  template <class Strength>
  [[nodiscard]] CycleProbe cycle_pass(std::size_t j, const TorqueCoefficients& body, const Strength& strength,
                                      double inv_m_s, double recovery_per_s,
                                      std::span<CycleProbe> probes) const noexcept;
  // From the cycle pass to the outcome: the exhausted cycle, the exact time within it, the capacities.
  template <class Strength>
  [[nodiscard]] ShiftOutcome finish(std::size_t j, const TorqueCoefficients& body, const Strength& strength,
                                    double inv_m_s, double recovery_per_s, const CycleProbe& cycle,
                                    std::span<const CycleProbe> probes,
                                    std::span<double> capacity_out) const noexcept;
  // The exact time of exhaustion within a cycle that starts at capacity c and lasts `limit_s`, or ∞.
  template <class Strength>
  [[nodiscard]] double exhaustion_in_cycle(std::size_t j, const TorqueCoefficients& body,
                                           const Strength& strength, double inv_m_s, double recovery_per_s,
                                           double c, double limit_s) const noexcept;
  template <class Lanes>
  void evaluate_lanes(std::size_t j, const WorkerBatch& batch, std::size_t lanes, const Lanes& strength,
                      std::span<CycleProbe> probes, std::span<double> capacity_out,
                      std::span<ShiftOutcome> out, std::span<std::uint64_t> capable_per_step) const noexcept;

  const PhaseTaskModel* model_;
};

}  // namespace ergopop::studies
