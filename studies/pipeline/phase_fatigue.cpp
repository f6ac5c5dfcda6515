#include "studies/pipeline/phase_fatigue.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "studies/pipeline/strength_lanes.hpp"

namespace ergopop::studies {

namespace {

constexpr double kSecondsPerMinute = 60.0;
// exp(x) for 0 ≤ x ≤ 2⁻⁶ by its Taylor polynomial of degree 7: the remainder x⁸/8! < 9e-20 is below the
// rounding of the result. A motion frame's f·Δt/(60 m) is of order 1e-4.
constexpr double kSmallExponent = 0.015625;

inline double exp_polynomial(double x) noexcept {
  return 1.0 + x * (1.0 + x * (0.5 + x * (1.0 / 6.0 +
                                          x * (1.0 / 24.0 +
                                               x * (1.0 / 120.0 + x * (1.0 / 720.0 + x * (1.0 / 5040.0)))))));
}

inline double exp_small(double x) noexcept {
  if (!(x <= kSmallExponent)) return std::exp(x);
  return 1.0 + x * (1.0 + x * (0.5 + x * (1.0 / 6.0 +
                                          x * (1.0 / 24.0 +
                                               x * (1.0 / 120.0 + x * (1.0 / 720.0 + x * (1.0 / 5040.0)))))));
}

inline double torque_nm(const TorqueCoefficients& k, const TorqueCoefficients& body) noexcept {
  return k[0] * body[0] + k[1] * body[1] + k[2] * body[2] + k[3] * body[3] + k[4] * body[4] + k[5] * body[5];
}

inline double larger(double current, double candidate) noexcept {
  return candidate > current ? candidate : current;  // NaN candidates (0·∞) leave current
}

// The growth a·exp(f·elapsed/(60 m)) of a run's inverse map to a probe `elapsed_s` into a step; a probe at
// the step's start is not grown (f may be ∞ there: a step that cannot be held, phase_step_strength.hpp).
inline double grown(double ainv, double f, double elapsed_s, double inv_m_s) noexcept {
  return elapsed_s > 0.0 ? ainv * std::exp(f * elapsed_s * inv_m_s) : ainv;
}

}  // namespace

PhaseFatigueEvaluator::PhaseFatigueEvaluator(const Study& study, const PhaseTaskModel& model,
                                             std::span<const double> times_s)
    : CycleReporting(study.task.duration_s, model, times_s), model_(&model) {}

template <class Strength>
CycleProbe PhaseFatigueEvaluator::cycle_pass(std::size_t j, const TorqueCoefficients& body,
                                             const Strength& strength, double inv_m_s, double recovery_per_s,
                                             std::span<CycleProbe> probes) const noexcept {
  const std::vector<TorqueCoefficients>& k = model_->coefficients(j);
  const std::vector<double>& dt = model_->step_duration_s();
  const std::vector<double>& start = model_->step_start_s();
  const std::size_t probe_count = probe_offset_s_.size();
  std::size_t p = 0;
  double a = 1.0;
  double b = 0.0;
  double critical = -std::numeric_limits<double>::infinity();
  // A rest of `duration` from the current map (recovery toward 1, or nothing under "ma").
  const auto rest_map = [&](double duration, double& ra, double& rb) {
    const double g = recovery_per_s > 0.0 ? std::exp(-recovery_per_s * duration) : 1.0;
    ra = a * g;
    rb = b * g + (1.0 - g);
  };
  for (const CycleSegment& segment : model_->segments(j)) {
    std::size_t s = segment.first_step;
    if (segment.rest) {
      for (; p < probe_count && probe_step_[p] == s; ++p) {
        rest_map(probe_offset_s_[p] - start[s], probes[p].map.a, probes[p].map.b);
        probes[p].critical = critical;
      }
      rest_map(dt[s], a, b);
      continue;
    }
    // A run of work steps (f > 0: PhaseTaskModel::segments(j)) from map (a0, b0): a_k = a0/ainv,
    // b_k = b0/ainv, run_max = max f·ainv.
    {
      const double a0 = a;
      const double b0 = b;
      double ainv = 1.0;
      double run_max = -std::numeric_limits<double>::infinity();
      for (; s < segment.end_step; ++s) {
        const double f = strength.relative_load(std::abs(torque_nm(k[s], body)), s);
        for (; p < probe_count && probe_step_[p] == s; ++p) {
          const double at = grown(ainv, f, probe_offset_s_[p] - start[s], inv_m_s);
          probes[p].map = {a0 / at, b0 / at};
          probes[p].critical = larger(critical, (larger(run_max, f * at) - b0) / a0);
        }
        ainv *= exp_small(f * dt[s] * inv_m_s);
        run_max = larger(run_max, f * ainv);
      }
      critical = larger(critical, (run_max - b0) / a0);
      a = a0 / ainv;
      b = b0 / ainv;
    }
  }
  // Probes at the cycle's end (an offset equal to its length never occurs; kept for safety).
  for (; p < probe_count; ++p) probes[p] = {{a, b}, critical};
  return {{a, b}, critical};
}

template <class Strength>
double PhaseFatigueEvaluator::exhaustion_in_cycle(std::size_t j, const TorqueCoefficients& body,
                                                  const Strength& strength, double inv_m_s,
                                                  double recovery_per_s, double c,
                                                  double limit_s) const noexcept {
  const std::vector<TorqueCoefficients>& k = model_->coefficients(j);
  const std::vector<double>& dt = model_->step_duration_s();
  const std::vector<double>& start = model_->step_start_s();
  for (const CycleSegment& segment : model_->segments(j)) {
    for (std::size_t s = segment.first_step; s < segment.end_step; ++s) {
      if (start[s] >= limit_s) return std::numeric_limits<double>::infinity();
      const double step_s = std::min(dt[s], limit_s - start[s]);
      const double f = segment.rest ? 0.0 : strength.relative_load(std::abs(torque_nm(k[s], body)), s);
      if (f == 0.0) {
        if (recovery_per_s > 0.0) c = 1.0 - (1.0 - c) * std::exp(-recovery_per_s * step_s);
        continue;
      }
      if (c <= f) return start[s];
      const double end = c * std::exp(-f * step_s * inv_m_s);
      if (end <= f) return start[s] + std::min(step_s, std::log(c / f) / (f * inv_m_s));
      c = end;
    }
  }
  return std::numeric_limits<double>::infinity();
}

ShiftOutcome PhaseFatigueEvaluator::evaluate(std::size_t j, const WorkerDraws& worker,
                                             std::span<CycleProbe> probes,
                                             std::span<double> capacity_out) const noexcept {
  const ReportedJoint& joint = model_->strengths().joints()[j];
  const TorqueCoefficients body = body_factors(worker.stature_m, worker.mass_kg);
  const double resistance_min = worker.resistance_min[joint.group_slot];
  if (const StepStrengthTable* table = model_->step_strength(j))
    return evaluate(j, body, worker_step_strength(*table, joint, worker), resistance_min, probes,
                    capacity_out);
  const double strength_nm = worker_strength_nm(joint, worker);
  return evaluate(j, body, strength_nm, resistance_min, probes, capacity_out);
}

ShiftOutcome PhaseFatigueEvaluator::evaluate(std::size_t j, const TorqueCoefficients& body,
                                             double strength_nm, double resistance_min,
                                             std::span<CycleProbe> probes,
                                             std::span<double> capacity_out) const noexcept {
  // No strength (the normal law's far lower tail): the first load cannot be held (f = ∞, MET 0).
  if (!(strength_nm > 0.0)) return no_strength(capacity_out);
  return evaluate_with(j, body, SingleStrength{1.0 / strength_nm}, resistance_min, probes, capacity_out);
}

ShiftOutcome PhaseFatigueEvaluator::evaluate(std::size_t j, const TorqueCoefficients& body,
                                             const WorkerStepStrength& strength, double resistance_min,
                                             std::span<CycleProbe> probes,
                                             std::span<double> capacity_out) const noexcept {
  return evaluate_with(j, body, strength, resistance_min, probes, capacity_out);
}

template <class Strength>
ShiftOutcome PhaseFatigueEvaluator::evaluate_with(std::size_t j, const TorqueCoefficients& body,
                                                  const Strength& strength, double resistance_min,
                                                  std::span<CycleProbe> probes,
                                                  std::span<double> capacity_out) const noexcept {
  const double inv_m_s = 1.0 / (kSecondsPerMinute * resistance_min);
  const double recovery_per_s = model_->recovery_rate_per_min(j) / kSecondsPerMinute;
  const CycleProbe cycle = cycle_pass(j, body, strength, inv_m_s, recovery_per_s, probes);
  return finish(j, body, strength, inv_m_s, recovery_per_s, cycle, probes, capacity_out);
}

double PhaseFatigueEvaluator::relative_load(std::size_t j, std::size_t step,
                                            const WorkerDraws& worker) const noexcept {
  const ReportedJoint& joint = model_->strengths().joints()[j];
  const double torque_abs_nm =
      std::abs(torque_nm(model_->coefficients(j)[step], body_factors(worker.stature_m, worker.mass_kg)));
  if (const StepStrengthTable* table = model_->step_strength(j))
    return worker_step_strength(*table, joint, worker).relative_load(torque_abs_nm, step);
  const double strength_nm = worker_strength_nm(joint, worker);
  return strength_nm > 0.0 ? torque_abs_nm / strength_nm : std::numeric_limits<double>::infinity();
}

template <class Strength>
ShiftOutcome PhaseFatigueEvaluator::finish(std::size_t j, const TorqueCoefficients& body,
                                           const Strength& strength, double inv_m_s, double recovery_per_s,
                                           const CycleProbe& cycle, std::span<const CycleProbe> probes,
                                           std::span<double> capacity_out) const noexcept {
  return outcome(cycle, probes, capacity_out, [&](double c, double limit_s) {
    return exhaustion_in_cycle(j, body, strength, inv_m_s, recovery_per_s, c, limit_s);
  });
}

void PhaseFatigueEvaluator::evaluate_batch(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                           std::span<CycleProbe> probes, std::span<double> capacity_out,
                                           std::span<ShiftOutcome> out,
                                           std::span<std::uint64_t> capable_per_step) const noexcept {
  with_strength_lanes(
      model_->step_strength(j), model_->strengths().joints()[j], batch, [&](const auto& strength) {
        evaluate_lanes(j, batch, lanes, strength, probes, capacity_out, out, capable_per_step);
      });
}

template <class Lanes>
void PhaseFatigueEvaluator::evaluate_lanes(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                           const Lanes& strength, std::span<CycleProbe> probes,
                                           std::span<double> capacity_out, std::span<ShiftOutcome> out,
                                           std::span<std::uint64_t> capable_per_step) const noexcept {
  constexpr std::size_t L = kWorkerBatch;
  const ReportedJoint& joint = model_->strengths().joints()[j];
  const std::size_t probe_count = probe_offset_s_.size();
  const std::size_t time_count = time_cycle_.size();
  const double recovery_per_s = model_->recovery_rate_per_min(j) / kSecondsPerMinute;
  // Per lane: resistance and body factors.
  std::array<double, L> inv_m_s{};
  std::array<std::array<double, L>, 6> body{};
  for (std::size_t l = 0; l < L; ++l) {
    inv_m_s[l] = 1.0 / (kSecondsPerMinute * batch.resistance_min[joint.group_slot][l]);
    const TorqueCoefficients factors = body_factors(batch.stature_m[l], batch.mass_kg[l]);
    for (std::size_t i = 0; i < 6; ++i) body[i][l] = factors[i];
  }
  const std::vector<TorqueCoefficients>& k = model_->coefficients(j);
  const std::vector<double>& dt = model_->step_duration_s();
  const std::vector<double>& start = model_->step_start_s();
  // The cycle pass of cycle_pass for the eight lanes at once: each frame's coefficients are read once for
  // all of them, and the lanes' product chains interleave.
  std::array<double, L> a;
  std::array<double, L> b{};
  std::array<double, L> critical;
  std::array<double, L> largest_exponent{};
  a.fill(1.0);
  critical.fill(-std::numeric_limits<double>::infinity());
  const auto lane_body = [&](std::size_t l) {
    return TorqueCoefficients{body[0][l], body[1][l], body[2][l], body[3][l], body[4][l], body[5][l]};
  };
  std::size_t p = 0;
  for (const CycleSegment& segment : model_->segments(j)) {
    std::size_t s = segment.first_step;
    if (segment.rest) {
      for (; p < probe_count && probe_step_[p] == s; ++p) {
        const double g =
            recovery_per_s > 0.0 ? std::exp(-recovery_per_s * (probe_offset_s_[p] - start[s])) : 1.0;
        for (std::size_t l = 0; l < L; ++l)
          probes[l * probe_count + p] = {{a[l] * g, b[l] * g + (1.0 - g)}, critical[l]};
      }
      const double g = recovery_per_s > 0.0 ? std::exp(-recovery_per_s * dt[s]) : 1.0;
      for (std::size_t l = 0; l < L; ++l) {
        a[l] *= g;
        b[l] = b[l] * g + (1.0 - g);
      }
      continue;
    }
    const std::array<double, L> a0 = a;
    const std::array<double, L> b0 = b;
    std::array<double, L> ainv;
    std::array<double, L> run_max;
    ainv.fill(1.0);
    run_max.fill(-std::numeric_limits<double>::infinity());
    while (s < segment.end_step) {
      for (; p < probe_count && probe_step_[p] == s; ++p)
        for (std::size_t l = 0; l < L; ++l) {
          const double f = strength.relative_load(l, std::abs(torque_nm(k[s], lane_body(l))), s);
          const double at = grown(ainv[l], f, probe_offset_s_[p] - start[s], inv_m_s[l]);
          probes[l * probe_count + p] = {{a0[l] / at, b0[l] / at},
                                         larger(critical[l], (larger(run_max[l], f * at) - b0[l]) / a0[l])};
        }
      const std::size_t next =
          p < probe_count && probe_step_[p] < segment.end_step ? probe_step_[p] : segment.end_step;
      for (std::size_t step = s; step < next; ++step) {
        const TorqueCoefficients& c = k[step];
        const double dt_s = dt[step];
        std::array<double, L> load;  // kept for the count of the capable
        for (std::size_t l = 0; l < L; ++l) {
          const double tau = c[0] * body[0][l] + c[1] * body[1][l] + c[2] * body[2][l] + c[3] * body[3][l] +
                             c[4] * body[4][l] + c[5] * body[5][l];
          const double f = strength.relative_load(l, std::abs(tau), step);
          load[l] = f;
          const double x = f * dt_s * inv_m_s[l];
          largest_exponent[l] = x > largest_exponent[l] ? x : largest_exponent[l];
          ainv[l] *= exp_polynomial(x);
          const double scaled = f * ainv[l];
          run_max[l] = scaled > run_max[l] ? scaled : run_max[l];
        }
        if (!capable_per_step.empty()) {
          std::uint64_t capable = 0;
          for (std::size_t l = 0; l < lanes; ++l)
            capable += strength.has_strength(l) && load[l] < 1.0 ? 1U : 0U;
          capable_per_step[step] += capable;
        }
      }
      s = next;
    }
    for (std::size_t l = 0; l < L; ++l) {
      critical[l] = larger(critical[l], (run_max[l] - b0[l]) / a0[l]);
      a[l] = a0[l] / ainv[l];
      b[l] = b0[l] / ainv[l];
    }
  }
  for (; p < probe_count; ++p)
    for (std::size_t l = 0; l < L; ++l) probes[l * probe_count + p] = {{a[l], b[l]}, critical[l]};
  for (std::size_t l = 0; l < lanes; ++l) {
    const std::span<CycleProbe> lane_probes = probes.subspan(l * probe_count, probe_count);
    const std::span<double> lane_capacity = capacity_out.subspan(l * time_count, time_count);
    if (!strength.has_strength(l)) {
      out[l] = no_strength(lane_capacity);
      continue;
    }
    CycleProbe cycle{{a[l], b[l]}, critical[l]};
    // A step whose exponent the polynomial does not cover (a long frame, a tiny m, a step that cannot be
    // held): the lane again, exactly.
    if (!(largest_exponent[l] <= kSmallExponent))
      cycle = cycle_pass(j, lane_body(l), strength.lane(l), inv_m_s[l], recovery_per_s, lane_probes);
    out[l] = finish(j, lane_body(l), strength.lane(l), inv_m_s[l], recovery_per_s, cycle, lane_probes,
                    lane_capacity);
  }
}

}  // namespace ergopop::studies
