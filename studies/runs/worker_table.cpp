#include "studies/runs/worker_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/reduce_workers.hpp"
#include "studies/input/input_error.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/pipeline/population_evaluator.hpp"
#include "studies/pipeline/population_workspace.hpp"
#include "studies/pipeline/static_task_model.hpp"
#include "studies/pipeline/worker_outcome.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

namespace {

// reduce_blocks' accumulator: the columns are written at each worker's index, nothing is merged.
struct NoTally {
  void merge(const NoTally&) noexcept {}
};

class TableWriter {
 public:
  TableWriter(WorkerTable& table, double duration_s) : t_(table), duration_s_(duration_s) {}

  void body(std::uint64_t i, models::Sex sex, double age, double stature, double mass) const {
    t_.female[i] = sex == models::Sex::female ? 1 : 0;
    t_.age_years[i] = age;
    t_.stature_m[i] = stature;
    t_.mass_kg[i] = mass;
  }
  // `reduction`: 1 − HS(T)/HS_max as the driver's percentiles compute it for the form.
  void joint(std::size_t j, std::uint64_t i, double z, double m, double load, double endurance_s,
             double reduction) const {
    const std::uint64_t k = j * t_.workers + i;
    const bool sustains = endurance_s >= duration_s_;
    t_.strength_z[k] = z;
    t_.fatigue_resistance_min[k] = m;
    t_.relative_load[k] = load;
    t_.endurance_s[k] = endurance_s;
    t_.reduction_at_end[k] = sustains ? reduction : std::numeric_limits<double>::quiet_NaN();
    t_.exhausted[k] = sustains ? 0 : 1;
  }

 private:
  WorkerTable& t_;
  double duration_s_;
};

}  // namespace

WorkerTable make_worker_table(const Study& study, std::uint64_t workers, const engine::RunOptions& options) {
  if (study.task.has_phases())
    throw std::invalid_argument(study.source +
                                ": per-worker outcomes are tabulated for a held posture only, not yet for a "
                                "task of phases");
  const std::size_t joint_count = study.joints.size();
  const double values = static_cast<double>(workers) * (4.0 + 6.0 * static_cast<double>(joint_count));
  if (values > static_cast<double>(kWorkerTableValueLimit))
    throw InputError(study.source + ": per-worker outcomes of " + std::to_string(workers) + " workers at " +
                     std::to_string(joint_count) + " joints are " + std::to_string(values) +
                     " values; expected at most " + std::to_string(kWorkerTableValueLimit) +
                     " (fewer workers)");
  const StaticTaskModel model(study);
  const bool general = needs_general_fatigue_path(study);
  const std::vector<JointFatigueEvaluator> histories =
      general ? make_joint_fatigue_evaluators(study, model) : std::vector<JointFatigueEvaluator>();
  const PopulationEvaluator evaluator =
      general ? PopulationEvaluator(model, histories) : PopulationEvaluator(model);
  const WorkerSampler sampler(study, model);

  WorkerTable t;
  t.workers = workers;
  for (const ReportedJoint& joint : model.joints()) t.joints.push_back(joint.label);
  const std::size_t per_joint = workers * joint_count;
  t.female.resize(workers);
  t.age_years.resize(workers);
  t.stature_m.resize(workers);
  t.mass_kg.resize(workers);
  for (std::vector<double>* column :
       {&t.strength_z, &t.fatigue_resistance_min, &t.relative_load, &t.endurance_s, &t.reduction_at_end})
    column->resize(per_joint);
  t.exhausted.resize(per_joint);
  const double duration_s = study.task.duration_s;
  const TableWriter write(t, duration_s);

  engine::reduce_blocks(
      workers, options, [] { return NoTally{}; },
      [&](std::uint64_t first, std::uint64_t end, NoTally&) {
        PopulationWorkspace ws(evaluator);
        if (!general) {
          // The closed form as HeldClosedFormTask::accumulate draws and evaluates it.
          for (std::uint64_t b = first; b < end; b += kWorkerBatch) {
            sampler.draw_batch(b, ws.batch);
            const std::size_t lanes = std::min<std::uint64_t>(end - b, kWorkerBatch);
            for (std::size_t l = 0; l < lanes; ++l)
              write.body(b + l, ws.batch.sex[l], ws.batch.age_years[l], ws.batch.stature_m[l],
                         ws.batch.mass_kg[l]);
            for (std::size_t j = 0; j < joint_count; ++j) {
              const ReportedJoint& joint = model.joints()[j];
              evaluator.evaluate_batch(j, ws.batch, ws.lanes);
              for (std::size_t l = 0; l < lanes; ++l) {
                const double rate = ws.lanes.decay_rate_per_s[l];
                write.joint(j, b + l, ws.batch.strength_z[joint.action_slot][l],
                            ws.batch.resistance_min[joint.group_slot][l],
                            relative_load(joint, ws.batch.worker(l)), ws.lanes.met_s[l],
                            -std::expm1(-rate * duration_s));
              }
            }
          }
          return;
        }
        // A load history as LoadHistoryTask::accumulate: one worker at a time.
        for (std::uint64_t i = first; i < end; ++i) {
          sampler.draw(i, ws.worker);
          const WorkerDraws& w = ws.worker;
          write.body(i, w.sex, w.age_years, w.stature_m, w.mass_kg);
          for (std::size_t j = 0; j < joint_count; ++j) {
            const ReportedJoint& joint = model.joints()[j];
            const double endurance_s = evaluator.evaluate_worker(j, w, ws.history, ws.capacity);
            write.joint(j, i, w.strength_z[joint.action_slot], w.resistance_min[joint.group_slot],
                        relative_load(joint, w), endurance_s, 1.0 - ws.capacity.back());
          }
        }
      });
  return t;
}

}  // namespace ergopop::studies
