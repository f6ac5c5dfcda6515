#include "studies/pipeline/joint_fatigue_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/reduce_workers.hpp"
#include "models/fatigue_model_registry.hpp"
#include "models/ma_fatigue.hpp"
#include "models/ma_fatigue_model.hpp"
#include "models/ma_recovery_model.hpp"
#include "studies/input/input_error.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/pipeline/task_load_history.hpp"

namespace ergopop::studies {

namespace {

// A zero strength (the normal law's far lower tail) makes f infinite, which the models reject as
// non-finite; such a worker cannot hold the load at all (endurance 0) and his capacity is evaluated at
// this load, 1000 times his strength, where every closed form is already 0 to double precision within
// a second of work.
constexpr double kMaxEvaluatedLoad = 1e3;

}  // namespace

models::ThreeCompartmentRegion three_compartment_region_of(models::MuscleGroup group) {
  switch (group) {
    case models::MuscleGroup::shoulder:
      return models::ThreeCompartmentRegion::shoulder;
    case models::MuscleGroup::elbow:
      return models::ThreeCompartmentRegion::elbow;
    case models::MuscleGroup::hip_back:
      return models::ThreeCompartmentRegion::trunk;
    case models::MuscleGroup::general:
      break;
  }
  throw std::invalid_argument(
      "the three-compartment model has no parameters for muscle group 'general' (Frey-Law et al. 2012 give "
      "regions only); use muscle_group shoulder, elbow or hip/back");
}

bool needs_general_fatigue_path(const Study& study) {
  if (study.task.schedule) return true;
  return std::any_of(study.joints.begin(), study.joints.end(), [](const OutcomeJointSpec& j) {
    return j.fatigue_model != models::MaFatigueModel::kName;
  });
}

JointFatigueEvaluator::JointFatigueEvaluator(const std::string& context, const std::string& model_name,
                                             models::MuscleGroup group, const TaskSpec& task,
                                             std::span<const double> times_s, double recovery_rate_per_min)
    : model_name_(model_name),
      horizon_s_(endurance_horizon_s(task)),
      unit_history_(unit_load_history(task)),
      times_s_(times_s.begin(), times_s.end()) {
  double covered_s = 0.0;
  while (capacity_segments_ < unit_history_.size() &&
         (capacity_segments_ == 0 || covered_s < times_s_.back())) {
    covered_s += unit_history_[capacity_segments_].duration_s;
    ++capacity_segments_;
  }
  recovery_rate_per_min_ = recovery_rate_per_min;
  if (task.schedule) {
    work_s_ = task.schedule->work_s;
    rest_s_ = task.schedule->rest_s;
  }
  try {
    models::FatigueModelParameters parameters;
    parameters.fatigue_resistance_min = models::kPaperFatigueResistance[0].resistance.mean_min;
    parameters.recovery_rate_per_min = recovery_rate_per_min;
    if (model_name == models::MaFatigueModel::kName) {
      kind_ = Kind::ma;
    } else if (model_name == models::MaRecoveryModel::kName) {
      kind_ = Kind::ma_recovery;
    } else {
      parameters.three_compartment = models::three_compartment_parameters(three_compartment_region_of(group));
      kind_ = Kind::tabulated;
    }
    // The registry is the one place that knows the names: it rejects an unknown one here, once per study.
    (void)models::make_fatigue_model(model_name, parameters);
    if (kind_ == Kind::tabulated) build_table(parameters.three_compartment);
  } catch (const std::invalid_argument& e) {
    throw InputError(context + ": fatigue_model '" + model_name + "': " + e.what());
  }
}

JointFatigueEvaluator::TableNode JointFatigueEvaluator::table_node(double relative_load,
                                                                   std::span<double> capacity_out) const {
  models::FatigueModelParameters parameters;
  parameters.three_compartment = three_compartment_;
  const auto model = models::make_fatigue_model(model_name_, parameters);
  std::vector<models::LoadSegment> history(unit_history_.size());
  scale_history(unit_history_, relative_load, history);
  model->capacity(history, times_s_, capacity_out);
  const double endurance_s = model->endurance_s(history);
  TableNode node{relative_load, models::kNeverExhausted, 0.0};
  if (!std::isfinite(endurance_s)) return node;
  // Work phases start every cycle_s; the exhaustion happens during work, so within_s ≤ work_s.
  const double cycle_s = std::isfinite(work_s_) ? work_s_ + rest_s_ : models::kNeverExhausted;
  node.phase = std::isfinite(cycle_s) ? std::floor(endurance_s / cycle_s) : 0.0;
  node.within_s = endurance_s - node.phase * (std::isfinite(cycle_s) ? cycle_s : 0.0);
  return node;
}

void JointFatigueEvaluator::build_table(const models::ThreeCompartmentParameters& parameters) {
  three_compartment_ = parameters;
  const std::size_t times = times_s_.size();
  std::vector<TableNode> nodes(kTableLoads);
  std::vector<double> capacity(kTableLoads * times);
  // Nodes are independent (one CVODE instance each), so the table is the same for any thread count.
  engine::for_each_index(kTableLoads, [&](std::size_t k) {
    const double f = kTableMaxLoad * static_cast<double>(k) / static_cast<double>(kTableLoads - 1);
    nodes[k] = table_node(f, std::span<double>(capacity).subspan(k * times, times));
  });
  // Split every gap whose ends exhaust in different phases, each gap on its own.
  std::vector<std::vector<TableNode>> extra(kTableLoads - 1);
  std::vector<std::vector<double>> extra_capacity(kTableLoads - 1);
  engine::for_each_index(kTableLoads - 1, [&](std::size_t k) {
    TableNode low = nodes[k];
    TableNode high = nodes[k + 1];
    std::vector<double> c(times);
    while (low.phase != high.phase && high.load - low.load > kPhaseResolution) {
      const TableNode mid = table_node(0.5 * (low.load + high.load), c);
      extra[k].push_back(mid);
      extra_capacity[k].insert(extra_capacity[k].end(), c.begin(), c.end());
      (mid.phase == low.phase ? low : high) = mid;
    }
  });
  std::vector<std::size_t> order;
  table_.clear();
  table_capacity_.clear();
  for (std::size_t k = 0; k < kTableLoads; ++k) {
    table_.push_back(nodes[k]);
    table_capacity_.insert(table_capacity_.end(), capacity.begin() + static_cast<std::ptrdiff_t>(k * times),
                           capacity.begin() + static_cast<std::ptrdiff_t>((k + 1) * times));
    if (k + 1 == kTableLoads) break;
    // The bisection's loads, sorted.
    order.resize(extra[k].size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return extra[k][a].load < extra[k][b].load; });
    for (std::size_t i : order) {
      table_.push_back(extra[k][i]);
      table_capacity_.insert(table_capacity_.end(),
                             extra_capacity[k].begin() + static_cast<std::ptrdiff_t>(i * times),
                             extra_capacity[k].begin() + static_cast<std::ptrdiff_t>((i + 1) * times));
    }
  }
}

double JointFatigueEvaluator::evaluate_tabulated(double relative_load, std::span<double> capacity_out) const {
  const std::size_t times = times_s_.size();
  const double f = std::min(relative_load, kTableMaxLoad);
  // The gap [low, low + 1] holding f.
  const auto above = std::upper_bound(table_.begin(), table_.end(), f,
                                      [](double value, const TableNode& node) { return value < node.load; });
  const std::size_t high = std::min(static_cast<std::size_t>(above - table_.begin()), table_.size() - 1);
  const std::size_t low = high - 1;
  const double w = (f - table_[low].load) / (table_[high].load - table_[low].load);
  for (std::size_t t = 0; t < times; ++t) {
    const double a = table_capacity_[low * times + t];
    const double b = table_capacity_[high * times + t];
    capacity_out[t] = a + w * (b - a);
  }
  if (relative_load >= 1.0) return 0.0;
  const TableNode& l = table_[low];
  const TableNode& h = table_[high];
  if (!std::isfinite(h.phase)) return models::kNeverExhausted;
  const double within_s = l.phase == h.phase ? l.within_s + w * (h.within_s - l.within_s) : h.within_s;
  const double cycle_s = std::isfinite(work_s_) ? work_s_ + rest_s_ : 0.0;
  return h.phase * cycle_s + within_s;
}

bool JointFatigueEvaluator::never_exhausted_by_cycles(double relative_load,
                                                      double fatigue_resistance_min) const {
  if (!std::isfinite(work_s_) || relative_load >= 1.0) return false;
  // The capacity at the start of work phase n falls monotonically from 1 to the cyclic fixed point c*
  // (c ↦ 1 − (1 − c·a)·b has slope ab < 1), and the lowest capacity of a phase is at its end, c_n·a; so
  // c*·a > f means no phase ever brings the capacity down to the load (models/ma_recovery_model.hpp).
  const double end_of_work =
      std::exp(-relative_load * work_s_ / (fatigue_resistance_min * models::ma::kSecondsPerMinute));
  return models::ma_recovery::cyclic_work_start_capacity(relative_load, work_s_, rest_s_,
                                                         fatigue_resistance_min, recovery_rate_per_min_) *
             end_of_work >
         relative_load;
}

double JointFatigueEvaluator::evaluate(double relative_load, double fatigue_resistance_min,
                                       std::span<models::LoadSegment> scratch,
                                       std::span<double> capacity_out) const {
  if (!(relative_load >= 0.0))
    throw std::invalid_argument("relative load must be ≥ 0, got " + std::to_string(relative_load));
  if (kind_ == Kind::tabulated) return evaluate_tabulated(relative_load, capacity_out);
  const double f = std::min(relative_load, kMaxEvaluatedLoad);
  scale_history(unit_history_, f, scratch);
  double endurance_s = 0.0;
  if (kind_ == Kind::ma) {
    const models::MaFatigueModel model(fatigue_resistance_min);
    model.capacity(scratch.first(capacity_segments_), times_s_, capacity_out);
    endurance_s = model.endurance_s(scratch);
  } else {
    const models::MaRecoveryModel model(fatigue_resistance_min, recovery_rate_per_min_);
    model.capacity(scratch.first(capacity_segments_), times_s_, capacity_out);
    endurance_s = never_exhausted_by_cycles(f, fatigue_resistance_min) ? models::kNeverExhausted
                                                                       : model.endurance_s(scratch);
  }
  return relative_load >= 1.0 ? 0.0 : endurance_s;
}

std::vector<JointFatigueEvaluator> make_joint_fatigue_evaluators(const Study& study,
                                                                 const StaticTaskModel& model) {
  const std::vector<double> times = reporting_times(study.task);
  std::vector<JointFatigueEvaluator> evaluators;
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    const ReportedJoint& joint = model.joints()[j];
    evaluators.emplace_back(study.joints[j].source_location + ": joint '" + joint.label + "'",
                            study.joints[j].fatigue_model, model.groups()[joint.group_slot], study.task,
                            times,
                            study.joints[j].recovery_rate_per_min.value_or(models::kMaRecoveryRatePerMin));
  }
  return evaluators;
}

}  // namespace ergopop::studies
