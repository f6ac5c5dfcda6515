#pragma once
// One worker's fatigue at one joint over a whole task of phases (studies/pipeline/phase_task_model.hpp)
// under "three_compartment" or "three_compartment_r" (models/three_compartment_model.hpp), without expanding
// the shift and without integrating the 3CC per worker: its ideal-gain reduction, whose steps map the
// capacity affinely, evaluated cycle by cycle as the Ma kernel does (studies/pipeline/phase_fatigue.hpp;
// reporting: studies/pipeline/cycle_reporting.hpp).
//
// The reduction (the one models::three_compartment_sustained_endurance_s rests on): with large controller
// gains M_A tracks the target load TL = f while resting units remain (M_R > 0, i.e. the capacity
// c = M_A + M_R = 1 − M_F above f), so dM_F/dt = F·f − R_eff·M_F with R_eff = R in work (f > 0) and R·r in
// rest (f = 0; r = 1 for the original 3CC). Over a step of constant f and length Δt:
//     c' = g·c + (1 − g)·c*,   g = exp(−R_eff·Δt),   c* = 1 − F·f/R_eff,
// g the same for every worker (precomputed per step and joint). Within the step c moves monotonically from
// its start toward c* (it can rise: the 3CC recovers during light work, unlike Ma), so a work step exhausts
// the worker iff c_start ≤ f or c_end ≤ f; when c_start > f ≥ c_end the crossing is at
//     t = ln((c_start − c*)/(f − c*))/R   (c* < c_end ≤ f there; c* ≥ f never crosses within the step).
// The start condition is implied by the end one on every state reachable from a fresh muscle: with
// θ = R/(F + R) (c* = θ at f = θ; the sustained threshold), a worker not yet exhausted has c > θ (a work
// step of f ≥ θ keeps c > f ≥ θ until exhaustion, one of f < θ and a rest move c toward c* > θ), so
// c_start ≤ f means f > θ, c* < θ < c_start and c falling: c_end < c_start ≤ f. The cycle pass therefore
// takes the steps' ends only; the exact pass still returns a step's start when c_start ≤ f.
// Every step map is increasing in c, so a cycle exhausts iff it starts at or below its critical capacity,
// the largest over work steps of the end condition mapped back to the cycle's start, and the cycle map has
// 0 < A < 1 (A = 1 only without any time) with its fixed point ≤ 1 (every c* ≤ 1): the assumptions of
// models::first_exhausted_cycle. Within a run of work steps the run's map x ↦ α·x + β (x the capacity at the
// run's start) is kept as u = 1/α, v = β/α, so that a condition c ≤ f reads x ≤ f·u − v and u is the same
// for every worker (a run is closed and a new one begun before u passes 1e100, so it never overflows):
// per frame a few multiply-adds, no division or transcendental.
//
// Validity and error: exact for the 3CC's equations in the limit of infinite gains L_D, L_R (the reduction
// holds while M_R > 0, i.e. until exhaustion). With the repository's finite gains (10 s⁻¹,
// models/three_compartment_parameters.hpp) M_A follows f ~1/L_D = 0.1 s late and settles at f·L_D/(L_D + F),
// so the full model fatigues less by about (F/L_D)·(f + M_F) of MVC (F/L_D = 0.18 % at the shoulder).
// Measured against CVODE on the expanded history: capacities within 1.6e-3 of MVC over a motion-and-rest
// cycle (the gap shrinks as 1/L_D), endurances 0.1 s + 0.28–0.36 % shorter for a held phase
// (tests/studies/pipeline/phase_compartment_fatigue_test.cpp,
// tests/studies/runs/phase_compartment_run_test.cpp). Parameters F, R, r belong to the joint's region
// (three_compartment_region_of, as the held route), so workers differ by f alone.
//
// Strength (studies/pipeline/strength_lanes.hpp, as the Ma kernel): f_k = |τ_k|/S, one strength per worker,
// or for anderson_2007 the worker's S_k at step k's angle and rate
// (studies/pipeline/phase_step_strength.hpp). Nothing above needs f constant across steps. A step with S_k ≤
// 0 has f = ∞ (c* = −∞): the worker cannot hold it and is exhausted at its start; its bounds are +∞ (critical
// capacity ∞: the first cycle exhausts, at that step's start at the latest), and a probe at its start maps
// the capacity there without the step.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "studies/input/study.hpp"
#include "studies/pipeline/cycle_reporting.hpp"
#include "studies/pipeline/phase_step_strength.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

// Whether `fatigue_model` is one this evaluator runs ("three_compartment", "three_compartment_r").
[[nodiscard]] bool is_three_compartment(const std::string& fatigue_model);

class PhaseCompartmentFatigueEvaluator : public CycleReporting {
 public:
  // For the joints of `study` whose fatigue model is a 3CC (the others are left to PhaseFatigueEvaluator and
  // must not be evaluated here). Throws InputError naming the joint when its muscle group has no 3CC region.
  // `model` must outlive this.
  PhaseCompartmentFatigueEvaluator(const Study& study, const PhaseTaskModel& model,
                                   std::span<const double> times_s);

  [[nodiscard]] const PhaseTaskModel& model() const { return *model_; }
  // Joint j runs under a 3CC here.
  [[nodiscard]] bool evaluates(std::size_t j) const { return !joints_[j].steps.empty(); }

  // Joint j of `worker`: as PhaseFatigueEvaluator::evaluate. Allocation-free.
  ShiftOutcome evaluate(std::size_t j, const WorkerDraws& worker, std::span<CycleProbe> probes,
                        std::span<double> capacity_out) const noexcept;
  // The same for a worker of strength `strength_nm` and body factors `body` (phase_task_model.hpp).
  ShiftOutcome evaluate(std::size_t j, const TorqueCoefficients& body, double strength_nm,
                        std::span<CycleProbe> probes, std::span<double> capacity_out) const noexcept;
  // The same for a worker whose strength changes with the step (an anderson_2007 joint,
  // PhaseTaskModel::step_strength).
  ShiftOutcome evaluate(std::size_t j, const TorqueCoefficients& body, const WorkerStepStrength& strength,
                        std::span<CycleProbe> probes, std::span<double> capacity_out) const noexcept;
  // The eight workers of `batch`, bitwise as evaluate() gives each; arguments as
  // PhaseFatigueEvaluator::evaluate_batch. Allocation-free.
  void evaluate_batch(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                      std::span<CycleProbe> probes, std::span<double> capacity_out,
                      std::span<ShiftOutcome> out,
                      std::span<std::uint64_t> capable_per_step = {}) const noexcept;

 private:
  // A step's map, per joint. Work (R_eff = R): growth = exp(R·Δt), lift = expm1(R·Δt), load_lift =
  // lift·F/R, so that the run's scaled map moves u ← u·growth, v ← v + u·(lift − load_lift·f).
  // Rest (R_eff = R·r): keep = exp(−R_eff·Δt), c ← keep·c + (1 − keep).
  struct Step {
    double growth = 1.0;
    double lift = 0.0;
    double load_lift = 0.0;
    double keep = 1.0;
  };
  struct Joint {
    double fatigue_per_s = 0.0;         // F
    double work_recovery_per_s = 0.0;   // R
    double rest_recovery_per_s = 0.0;   // R·r (R for the original 3CC)
    double fatigue_per_recovery = 0.0;  // F/R
    std::vector<Step> steps;            // empty: not a 3CC joint
  };
  // One pass over the cycle for L lanes at once (L = 1: evaluate, L = kWorkerBatch: evaluate_batch, the
  // same arithmetic per lane; `strength`: strength_lanes.hpp's Lanes of L): each lane's cycle map and
  // critical capacity, its probes (lane-major, L × probe_count()), and per step the capable among the first
  // `lanes` lanes with strength.
  template <std::size_t L, class Lanes>
  void cycle_pass(std::size_t j, const std::array<std::array<double, L>, 6>& body, const Lanes& strength,
                  std::size_t lanes, std::span<CycleProbe> probes, std::array<CycleProbe, L>& cycle,
                  std::span<std::uint64_t> capable_per_step) const noexcept;
  // `Strength`: one worker's (SingleStrength or WorkerStepStrength).
  template <class Strength>
  [[nodiscard]] ShiftOutcome evaluate_with(std::size_t j, const TorqueCoefficients& body,
                                           const Strength& strength, std::span<CycleProbe> probes,
                                           std::span<double> capacity_out) const noexcept;
  template <class Strength>
  [[nodiscard]] double exhaustion_in_cycle(std::size_t j, const TorqueCoefficients& body,
                                           const Strength& strength, double c, double limit_s) const noexcept;
  template <class Strength>
  [[nodiscard]] ShiftOutcome finish(std::size_t j, const TorqueCoefficients& body, const Strength& strength,
                                    const CycleProbe& cycle, std::span<const CycleProbe> probes,
                                    std::span<double> capacity_out) const noexcept;
  template <class Lanes>
  void evaluate_lanes(std::size_t j, const WorkerBatch& batch, std::size_t lanes, const Lanes& strength,
                      std::span<CycleProbe> probes, std::span<double> capacity_out,
                      std::span<ShiftOutcome> out, std::span<std::uint64_t> capable_per_step) const noexcept;

  const PhaseTaskModel* model_;
  std::vector<Joint> joints_;
};

}  // namespace ergopop::studies
