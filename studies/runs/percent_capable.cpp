#include "studies/runs/percent_capable.hpp"

#include <algorithm>
#include <cmath>

#include "engine/type7_quantiles.hpp"
#include "models/joint_strength.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

namespace {

// Type-7 quantile of sorted values (engine::type7_point, the project's one definition).
double quantile_of_sorted(const std::vector<double>& sorted, double p) {
  const engine::Type7Point at = engine::type7_point(sorted.size(), p);
  return engine::type7_interpolate(sorted[at.low_rank], sorted[at.high_rank], at.fraction);
}

// The joints with a published strength, and per worker and joint the strength and required torque, stored
// for the exact percentiles; `evaluate(i, k, strength, torque)` gives worker i's at the k-th.
template <typename Evaluate>
std::vector<CapableJoint> summarize(const Study& study, const std::vector<std::size_t>& published,
                                    std::uint64_t workers, Evaluate evaluate) {
  std::vector<CapableJoint> out;
  std::vector<std::vector<double>> strength(published.size(), std::vector<double>(workers));
  std::vector<std::vector<double>> torque(published.size(), std::vector<double>(workers));
  std::vector<std::uint64_t> capable(published.size(), 0);
  for (std::uint64_t i = 0; i < workers; ++i) {
    for (std::size_t k = 0; k < published.size(); ++k) {
      if (evaluate(i, k, strength[k][i], torque[k][i])) ++capable[k];
    }
  }
  for (std::size_t k = 0; k < published.size(); ++k) {
    const OutcomeJointSpec& spec = study.joints[published[k]];
    // Two-pass mean and SD, in worker order (before sorting), so the sums do not depend on the sort.
    double sum = 0.0;
    for (double x : strength[k]) sum += x;
    const double mean = sum / static_cast<double>(workers);
    double squares = 0.0;
    for (double x : strength[k]) squares += (x - mean) * (x - mean);
    std::sort(strength[k].begin(), strength[k].end());
    std::sort(torque[k].begin(), torque[k].end());
    CapableJoint c;
    c.label = spec.label;
    c.action = spec.strength.action;
    c.model = spec.strength.model;
    c.fraction_capable = static_cast<double>(capable[k]) / static_cast<double>(workers);
    c.strength_mean_nm = mean;
    c.strength_sd_nm = workers > 1 ? std::sqrt(squares / static_cast<double>(workers - 1)) : 0.0;
    c.strength_p5_nm = quantile_of_sorted(strength[k], 0.05);
    c.strength_p50_nm = quantile_of_sorted(strength[k], 0.50);
    c.strength_p95_nm = quantile_of_sorted(strength[k], 0.95);
    c.torque_p50_nm = quantile_of_sorted(torque[k], 0.50);
    c.torque_p95_nm = quantile_of_sorted(torque[k], 0.95);
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::size_t> published_joints(const StaticTaskModel& model) {
  std::vector<std::size_t> published;
  for (std::size_t j = 0; j < model.joints().size(); ++j)
    if (model.joints()[j].published) published.push_back(j);
  return published;
}

}  // namespace

std::vector<CapableJoint> percent_capable(const Study& study, const StaticTaskModel& model,
                                          std::uint64_t workers) {
  const std::vector<std::size_t> published = published_joints(model);
  if (published.empty() || workers == 0) return {};
  const WorkerSampler sampler(study, model);
  WorkerDraws w;
  std::uint64_t drawn = workers;  // the worker in `w`
  return summarize(study, published, workers, [&](std::uint64_t i, std::size_t k, double& s, double& t) {
    if (drawn != i) sampler.draw(i, w);
    drawn = i;
    const ReportedJoint& joint = model.joints()[published[k]];
    s = models::strength_at_percentile(joint.worker_strength(w.sex, w.age_years, w.stature_m, w.mass_kg),
                                       w.strength_z[joint.action_slot]);
    t = std::abs(joint.torque_nm(w.stature_m, w.mass_kg));
    return s > t;
  });
}

std::vector<CapableJoint> percent_capable_over_cycle(const Study& study, const PhaseFatigueEvaluator& phases,
                                                     std::uint64_t workers) {
  const PhaseTaskModel& model = phases.model();
  const std::vector<std::size_t> published = published_joints(model.strengths());
  if (published.empty() || workers == 0) return {};
  const WorkerSampler sampler(study, model.strengths());
  WorkerDraws w;
  std::uint64_t drawn = workers;
  return summarize(study, published, workers, [&](std::uint64_t i, std::size_t k, double& s, double& t) {
    if (drawn != i) sampler.draw(i, w);
    drawn = i;
    const std::size_t j = published[k];
    const TorqueCoefficients body = body_factors(w.stature_m, w.mass_kg);
    double worst_f = 0.0;
    s = 0.0;
    t = 0.0;
    for (const CycleSegment& segment : model.segments(j)) {
      if (segment.rest) continue;
      for (std::size_t step = segment.first_step; step < segment.end_step; ++step) {
        const double f = phases.relative_load(j, step, w);
        if (f <= worst_f) continue;  // a loaded step of joint j has f > 0 (PhaseTaskModel::segments(j))
        worst_f = f;
        t = std::abs(model.torque_nm(j, step, body));
        s = std::isinf(f) ? 0.0 : t / f;
      }
    }
    return worst_f < 1.0;
  });
}

}  // namespace ergopop::studies
