#include "studies/pipeline/phase_compartment_fatigue.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "models/three_compartment_model.hpp"
#include "models/three_compartment_parameters.hpp"
#include "studies/input/input_error.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/pipeline/strength_lanes.hpp"

namespace ergopop::studies {

namespace {

// The largest R_eff·Δt of one step's map: exp(−700) ≈ 1e-304 is already nothing beside any capacity, and
// exp(700) stays finite (a hold of more than ~5 days at the shoulder's R would otherwise overflow).
constexpr double kLargestStepExponent = 700.0;
// A run's scale u = Π exp(R·Δt) is worker-independent; past this the run is closed and a new one started,
// so that u never overflows whatever the run's length.
constexpr double kLargestRunScale = 1e100;

inline double larger(double current, double candidate) noexcept {
  return candidate > current ? candidate : current;  // NaN candidates (0·∞) leave current
}

}  // namespace

bool is_three_compartment(const std::string& fatigue_model) {
  return fatigue_model == models::ThreeCompartmentModel::kName ||
         fatigue_model == models::ThreeCompartmentModel::kNameWithRestMultiplier;
}

PhaseCompartmentFatigueEvaluator::PhaseCompartmentFatigueEvaluator(const Study& study,
                                                                   const PhaseTaskModel& model,
                                                                   std::span<const double> times_s)
    : CycleReporting(study.task.duration_s, model, times_s), model_(&model), joints_(model.joint_count()) {
  const std::vector<double>& dt = model.step_duration_s();
  for (std::size_t j = 0; j < model.joint_count(); ++j) {
    const OutcomeJointSpec& spec = study.joints[j];
    if (!is_three_compartment(spec.fatigue_model)) continue;
    const ReportedJoint& reported = model.strengths().joints()[j];
    models::ThreeCompartmentParameters parameters;
    try {
      // The held route's regions (joint_fatigue_evaluator.hpp): the parameters are the region's.
      parameters = models::three_compartment_parameters(
          three_compartment_region_of(model.strengths().groups()[reported.group_slot]));
    } catch (const std::invalid_argument& e) {
      throw InputError(spec.source_location + ": joint '" + spec.label + "': fatigue_model '" +
                       spec.fatigue_model + "': " + e.what());
    }
    Joint& joint = joints_[j];
    joint.fatigue_per_s = parameters.fatigue_rate_per_s;
    joint.work_recovery_per_s = parameters.recovery_rate_per_s;
    joint.rest_recovery_per_s = parameters.recovery_rate_per_s *
                                (spec.fatigue_model == models::ThreeCompartmentModel::kNameWithRestMultiplier
                                     ? parameters.rest_recovery_multiplier
                                     : 1.0);
    joint.fatigue_per_recovery = parameters.fatigue_rate_per_s / parameters.recovery_rate_per_s;
    joint.steps.resize(model.step_count());
    for (const CycleSegment& segment : model.segments(j)) {
      const double rate = segment.rest ? joint.rest_recovery_per_s : joint.work_recovery_per_s;
      for (std::size_t s = segment.first_step; s < segment.end_step; ++s) {
        const double x = std::min(rate * dt[s], kLargestStepExponent);
        Step& step = joint.steps[s];
        step.keep = std::exp(-x);
        step.growth = std::exp(x);
        step.lift = std::expm1(x);
        step.load_lift = step.lift * joint.fatigue_per_recovery;
      }
    }
  }
}

template <std::size_t L, class Lanes>
void PhaseCompartmentFatigueEvaluator::cycle_pass(std::size_t j,
                                                  const std::array<std::array<double, L>, 6>& body,
                                                  const Lanes& strength, std::size_t lanes,
                                                  std::span<CycleProbe> probes,
                                                  std::array<CycleProbe, L>& cycle,
                                                  std::span<std::uint64_t> capable_per_step) const noexcept {
  const Joint& joint = joints_[j];
  const std::vector<TorqueCoefficients>& k = model_->coefficients(j);
  const std::vector<double>& start = model_->step_start_s();
  const std::size_t probe_count = probe_offset_s_.size();
  const auto load_of = [&](std::size_t s, std::size_t l) {
    const TorqueCoefficients& c = k[s];
    const double tau = c[0] * body[0][l] + c[1] * body[1][l] + c[2] * body[2][l] + c[3] * body[3][l] +
                       c[4] * body[4][l] + c[5] * body[5][l];
    return strength.relative_load(l, std::abs(tau), s);
  };
  // The map from the cycle's start, c ↦ a·c + b, and the critical start capacity so far.
  std::array<double, L> a;
  std::array<double, L> b{};
  std::array<double, L> critical;
  a.fill(1.0);
  critical.fill(-std::numeric_limits<double>::infinity());
  std::size_t p = 0;
  for (const CycleSegment& segment : model_->segments(j)) {
    std::size_t s = segment.first_step;
    if (segment.rest) {
      for (; p < probe_count && probe_step_[p] == s; ++p) {
        const double g = std::exp(-joint.rest_recovery_per_s * (probe_offset_s_[p] - start[s]));
        for (std::size_t l = 0; l < L; ++l)
          probes[l * probe_count + p] = {{a[l] * g, b[l] * g + (1.0 - g)}, critical[l]};
      }
      const double g = joint.steps[s].keep;
      for (std::size_t l = 0; l < L; ++l) {
        a[l] *= g;
        b[l] = b[l] * g + (1.0 - g);
      }
      continue;
    }
    // A run of work steps from the map (a0, b0), scaled: the capacity x at the run's start becomes
    // (x + v)/u, and a condition c ≤ f reads x ≤ f·u − v; run_max is the largest such bound over the steps'
    // ends (a step's start never exhausts unless its end does: phase_compartment_fatigue.hpp).
    std::array<double, L> a0 = a;
    std::array<double, L> b0 = b;
    double u = 1.0;
    std::array<double, L> v{};
    std::array<double, L> run_max;
    run_max.fill(-std::numeric_limits<double>::infinity());
    const auto close_run = [&] {
      for (std::size_t l = 0; l < L; ++l) {
        critical[l] = larger(critical[l], (run_max[l] - b0[l]) / a0[l]);
        a[l] = a0[l] / u;
        b[l] = (b0[l] + v[l]) / u;
      }
    };
    while (s < segment.end_step) {
      for (; p < probe_count && probe_step_[p] == s; ++p) {
        const double into_s = probe_offset_s_[p] - start[s];
        const double growth = std::exp(joint.work_recovery_per_s * into_s);
        const double lift = std::expm1(joint.work_recovery_per_s * into_s);
        const double up = u * growth;
        for (std::size_t l = 0; l < L; ++l) {
          const double f = load_of(s, l);
          // At the step's start nothing of it has acted (f may be ∞ there: lift·f would be 0·∞).
          const double vp = into_s > 0.0 ? v[l] + u * (lift - lift * joint.fatigue_per_recovery * f) : v[l];
          const double bound = larger(run_max[l], f * up - vp);
          probes[l * probe_count + p] = {{a0[l] / up, (b0[l] + vp) / up},
                                         larger(critical[l], (bound - b0[l]) / a0[l])};
        }
      }
      const std::size_t next =
          p < probe_count && probe_step_[p] < segment.end_step ? probe_step_[p] : segment.end_step;
      for (std::size_t step = s; step < next; ++step) {
        const Step& map = joint.steps[step];
        std::array<double, L> f;
        for (std::size_t l = 0; l < L; ++l) {
          f[l] = load_of(step, l);
          v[l] += u * (map.lift - map.load_lift * f[l]);
          const double bound =
              f[l] * (u * map.growth) - v[l];  // the step's end (phase_compartment_fatigue.hpp)
          run_max[l] = bound > run_max[l] ? bound : run_max[l];
        }
        u *= map.growth;
        if (!capable_per_step.empty()) {
          std::uint64_t capable = 0;
          for (std::size_t l = 0; l < lanes; ++l) capable += strength.has_strength(l) && f[l] < 1.0 ? 1U : 0U;
          capable_per_step[step] += capable;
        }
        if (u > kLargestRunScale) {
          close_run();
          a0 = a;
          b0 = b;
          u = 1.0;
          v.fill(0.0);
          run_max.fill(-std::numeric_limits<double>::infinity());
        }
      }
      s = next;
    }
    close_run();
  }
  for (; p < probe_count; ++p)
    for (std::size_t l = 0; l < L; ++l) probes[l * probe_count + p] = {{a[l], b[l]}, critical[l]};
  for (std::size_t l = 0; l < L; ++l) cycle[l] = {{a[l], b[l]}, critical[l]};
}

template <class Strength>
double PhaseCompartmentFatigueEvaluator::exhaustion_in_cycle(std::size_t j, const TorqueCoefficients& body,
                                                             const Strength& strength, double c,
                                                             double limit_s) const noexcept {
  const Joint& joint = joints_[j];
  const std::vector<TorqueCoefficients>& k = model_->coefficients(j);
  const std::vector<double>& dt = model_->step_duration_s();
  const std::vector<double>& start = model_->step_start_s();
  for (const CycleSegment& segment : model_->segments(j)) {
    const double rate = segment.rest ? joint.rest_recovery_per_s : joint.work_recovery_per_s;
    for (std::size_t s = segment.first_step; s < segment.end_step; ++s) {
      if (start[s] >= limit_s) return std::numeric_limits<double>::infinity();
      const double step_s = std::min(dt[s], limit_s - start[s]);
      const double keep = step_s == dt[s] ? joint.steps[s].keep : std::exp(-rate * step_s);
      if (segment.rest) {
        c = keep * c + (1.0 - keep);
        continue;
      }
      const TorqueCoefficients& kk = k[s];
      const double tau = kk[0] * body[0] + kk[1] * body[1] + kk[2] * body[2] + kk[3] * body[3] +
                         kk[4] * body[4] + kk[5] * body[5];
      const double f = strength.relative_load(std::abs(tau), s);
      if (c <= f) return start[s];                                  // f = ∞ (S ≤ 0) included
      const double settles = 1.0 - joint.fatigue_per_recovery * f;  // c*
      const double end = settles + (c - settles) * keep;
      // c falls from c > f through f toward c* < f: c(t) = c* + (c − c*)·e^{−R t} = f.
      if (end <= f) return start[s] + std::min(step_s, std::log1p((c - f) / (f - settles)) / rate);
      c = end;
    }
  }
  return std::numeric_limits<double>::infinity();
}

template <class Strength>
ShiftOutcome PhaseCompartmentFatigueEvaluator::finish(std::size_t j, const TorqueCoefficients& body,
                                                      const Strength& strength, const CycleProbe& cycle,
                                                      std::span<const CycleProbe> probes,
                                                      std::span<double> capacity_out) const noexcept {
  return outcome(cycle, probes, capacity_out, [&](double c, double limit_s) {
    return exhaustion_in_cycle(j, body, strength, c, limit_s);
  });
}

ShiftOutcome PhaseCompartmentFatigueEvaluator::evaluate(std::size_t j, const WorkerDraws& worker,
                                                        std::span<CycleProbe> probes,
                                                        std::span<double> capacity_out) const noexcept {
  const ReportedJoint& joint = model_->strengths().joints()[j];
  const TorqueCoefficients body = body_factors(worker.stature_m, worker.mass_kg);
  if (const StepStrengthTable* table = model_->step_strength(j))
    return evaluate(j, body, worker_step_strength(*table, joint, worker), probes, capacity_out);
  return evaluate(j, body, worker_strength_nm(joint, worker), probes, capacity_out);
}

ShiftOutcome PhaseCompartmentFatigueEvaluator::evaluate(std::size_t j, const TorqueCoefficients& body,
                                                        double strength_nm, std::span<CycleProbe> probes,
                                                        std::span<double> capacity_out) const noexcept {
  // No strength (the normal law's far lower tail): the first load cannot be held.
  if (!(strength_nm > 0.0)) return no_strength(capacity_out);
  return evaluate_with(j, body, SingleStrength{1.0 / strength_nm}, probes, capacity_out);
}

ShiftOutcome PhaseCompartmentFatigueEvaluator::evaluate(std::size_t j, const TorqueCoefficients& body,
                                                        const WorkerStepStrength& strength,
                                                        std::span<CycleProbe> probes,
                                                        std::span<double> capacity_out) const noexcept {
  return evaluate_with(j, body, strength, probes, capacity_out);
}

template <class Strength>
ShiftOutcome PhaseCompartmentFatigueEvaluator::evaluate_with(std::size_t j, const TorqueCoefficients& body,
                                                             const Strength& strength,
                                                             std::span<CycleProbe> probes,
                                                             std::span<double> capacity_out) const noexcept {
  std::array<std::array<double, 1>, 6> lane_body;
  for (std::size_t i = 0; i < 6; ++i) lane_body[i][0] = body[i];
  // The one-lane policy of this worker's strength, the arithmetic of evaluate_batch's lanes.
  const auto lane = [&] {
    if constexpr (std::is_same_v<Strength, SingleStrength>)
      return SingleStrengthLanes<1>{{strength.inv_strength_nm}, {true}};
    else
      return StepStrengthLanes<1>{{strength}};
  }();
  std::array<CycleProbe, 1> cycle;
  cycle_pass<1>(j, lane_body, lane, 1, probes, cycle, {});
  return finish(j, body, strength, cycle[0], probes, capacity_out);
}

void PhaseCompartmentFatigueEvaluator::evaluate_batch(
    std::size_t j, const WorkerBatch& batch, std::size_t lanes, std::span<CycleProbe> probes,
    std::span<double> capacity_out, std::span<ShiftOutcome> out,
    std::span<std::uint64_t> capable_per_step) const noexcept {
  with_strength_lanes(
      model_->step_strength(j), model_->strengths().joints()[j], batch, [&](const auto& strength) {
        evaluate_lanes(j, batch, lanes, strength, probes, capacity_out, out, capable_per_step);
      });
}

template <class Lanes>
void PhaseCompartmentFatigueEvaluator::evaluate_lanes(
    std::size_t j, const WorkerBatch& batch, std::size_t lanes, const Lanes& strength,
    std::span<CycleProbe> probes, std::span<double> capacity_out, std::span<ShiftOutcome> out,
    std::span<std::uint64_t> capable_per_step) const noexcept {
  constexpr std::size_t L = kWorkerBatch;
  const std::size_t probe_count = probe_offset_s_.size();
  const std::size_t time_count = time_cycle_.size();
  std::array<std::array<double, L>, 6> body{};
  for (std::size_t l = 0; l < L; ++l) {
    const TorqueCoefficients factors = body_factors(batch.stature_m[l], batch.mass_kg[l]);
    for (std::size_t i = 0; i < 6; ++i) body[i][l] = factors[i];
  }
  std::array<CycleProbe, L> cycle;
  cycle_pass<L>(j, body, strength, lanes, probes, cycle, capable_per_step);
  for (std::size_t l = 0; l < lanes; ++l) {
    const std::span<double> lane_capacity = capacity_out.subspan(l * time_count, time_count);
    if (!strength.has_strength(l)) {
      out[l] = no_strength(lane_capacity);
      continue;
    }
    const TorqueCoefficients lane_body{body[0][l], body[1][l], body[2][l],
                                       body[3][l], body[4][l], body[5][l]};
    out[l] = finish(j, lane_body, strength.lane(l), cycle[l], probes.subspan(l * probe_count, probe_count),
                    lane_capacity);
  }
}

}  // namespace ergopop::studies
