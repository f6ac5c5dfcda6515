#include "studies/runs/study_size.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/quantile_sketch.hpp"
#include "engine/reduce_workers.hpp"
#include "models/three_compartment_model.hpp"
#include "studies/input/input_error.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/pipeline/task_load_history.hpp"
#include "studies/runs/population_run.hpp"
#include "studies/runs/validation.hpp"

namespace ergopop::studies {

namespace {

constexpr double kBytesPerValue = 8.0;
// What one QuantileSketch reserves (engine/quantile_sketch.cpp): level 0 (k + 1), the merge scratch
// (1.5·k + 1) and the radix keys (2·(k + 1)), about 4.5·k doubles.
constexpr double kSketchReservedValues = 4.5 * static_cast<double>(engine::kDefaultSketchCapacity);
// Headroom left to the system and to what the estimate does not count (tables, buffers, the output text).
constexpr double kUsableMemoryFraction = 0.75;
// A cohort's outcome and its entry in one statistic's column and that column's sorted copy.
constexpr double kBytesPerCohort = static_cast<double>(sizeof(CohortOutcome)) + 2.0 * kBytesPerValue;

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 0.0;  // unknown: no machine limit
  return static_cast<double>(pages) * static_cast<double>(page_size);
}

std::string scientific(double value) {
  std::ostringstream text;
  text.precision(2);
  text << value;
  return text.str();
}

std::string describe(const StudySize& size) {
  return std::to_string(size.workers) + " workers × " + std::to_string(size.joints) + " joints × (" +
         std::to_string(size.load_segments) + " load segments + " + std::to_string(size.reporting_times) +
         " reporting times)";
}

}  // namespace

StudySize estimate_study_size(const Study& study, std::uint64_t workers) {
  StudySize size;
  size.workers = workers;
  size.joints = study.joints.size();
  // R without building the list: the list itself is what a tiny interval would make huge.
  size.reporting_times =
      static_cast<std::uint64_t>(std::floor(study.task.duration_s / study.task.reporting_interval_s)) + 2;
  const double horizon_s = endurance_horizon_s(study.task);
  if (study.task.schedule) {
    const double cycle_s = study.task.schedule->work_s + study.task.schedule->rest_s;
    size.load_segments = 2 * static_cast<std::uint64_t>(std::ceil(horizon_s / cycle_s));
  } else {
    size.load_segments = 1;
  }
  size.grid_cells = size.joints * study.grid.strength_sigmas.size() *
                    (study.grid.met_resistance_sigmas.size() + study.grid.reduction_resistance_sigmas.size());
  const double n = static_cast<double>(workers);
  const double j = static_cast<double>(size.joints);
  const double r = static_cast<double>(size.reporting_times);
  const double s = static_cast<double>(size.load_segments);
  const double g = static_cast<double>(size.grid_cells);
  size.work = (n + g) * j * (s + r);
  const auto three_compartment_joints =
      std::count_if(study.joints.begin(), study.joints.end(), [](const OutcomeJointSpec& joint) {
        return joint.fatigue_model == models::ThreeCompartmentModel::kName ||
               joint.fatigue_model == models::ThreeCompartmentModel::kNameWithRestMultiplier;
      });
  size.three_compartment_segments =
      static_cast<double>(kTableLoads) * s * static_cast<double>(three_compartment_joints);
  const bool load_history = needs_general_fatigue_path(study);
  const OutcomeForm form = load_history ? OutcomeForm::sampled_capacity : OutcomeForm::decay_rate;
  double kept = 0.0;  // doubles stored per worker, or held by the sketches
  if (population_run_is_exact(form, workers, size.joints, size.reporting_times)) {
    kept = n * j * (load_history ? r + 1 : 2);
  } else {
    const double sketches_per_joint = load_history ? r + 2 : 3;
    const double accumulators = 2.0 * static_cast<double>(engine::kBlocksPerWave) + 1.0;
    kept = sketches_per_joint * j * accumulators * kSketchReservedValues;
  }
  size.memory_bytes = kBytesPerValue * (kept + g * r);
  return size;
}

void check_study_size(const Study& study, std::uint64_t workers) {
  const StudySize size = estimate_study_size(study, workers);
  if (size.work > kMaxWork)
    throw InputError(
        study.source + ": the run would take about " + scientific(size.work) + " segment evaluations (" +
        describe(size) + "), beyond the limit of " + scientific(kMaxWork) +
        " (about an hour); use fewer workers, a longer reporting interval or longer work–rest phases");
  if (size.three_compartment_segments > kMaxThreeCompartmentSegments)
    throw InputError(study.source + ": tabulating the three-compartment model would integrate about " +
                     scientific(size.three_compartment_segments) + " segments (" +
                     std::to_string(kTableLoads) + " loads × " + std::to_string(size.load_segments) +
                     " load segments per 3CC joint), beyond the limit of " +
                     scientific(kMaxThreeCompartmentSegments) + "; use longer work–rest phases");
  const double memory = physical_memory_bytes() * kUsableMemoryFraction;
  if (memory > 0.0 && size.memory_bytes > memory)
    throw InputError(study.source + ": the run would need about " + scientific(size.memory_bytes / 1e9) +
                     " GB (" + describe(size) + "), more than the " + scientific(memory / 1e9) +
                     " GB this machine can give it; use fewer workers or fewer reporting times");
}

void check_validation_size(const Study& study) {
  if (!study.validation) throw std::invalid_argument("check_validation_size: the study has no validation");
  const std::uint64_t cohorts = study.validation->cohorts;
  const std::uint64_t size = study.validation->cohort_size;
  if (size > 0 && cohorts > std::numeric_limits<std::uint64_t>::max() / size)
    throw InputError(study.source + ": cohorts × cohort_size overflows the worker count");
  if (cohorts > kMaxValidationCohorts)
    throw InputError(study.source + ": the run would need about " +
                     scientific(static_cast<double>(cohorts) * kBytesPerCohort / 1e9) + " GB for " +
                     std::to_string(cohorts) + " cohorts' outcomes (" + scientific(kBytesPerCohort) +
                     " B each), beyond the limit of " + std::to_string(kMaxValidationCohorts) +
                     " cohorts; use fewer cohorts");
  check_study_size(study, cohorts * size);
}

}  // namespace ergopop::studies
