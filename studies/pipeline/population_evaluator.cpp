#include "studies/pipeline/population_evaluator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ergopop::studies {

PopulationEvaluator::PopulationEvaluator(const StaticTaskModel& model,
                                         std::span<const JointFatigueEvaluator> histories)
    : model_(&model), form_(OutcomeForm::sampled_capacity), histories_(histories) {
  if (histories.size() != model.joints().size())
    throw std::invalid_argument("PopulationEvaluator: expected one fatigue evaluator per joint (" +
                                std::to_string(model.joints().size()) + "), got " +
                                std::to_string(histories.size()));
}

std::size_t PopulationEvaluator::history_size() const noexcept {
  std::size_t size = 0;
  for (const JointFatigueEvaluator& e : histories_) size = std::max(size, e.history_size());
  return size;
}

std::size_t PopulationEvaluator::time_count() const noexcept {
  if (phases_ != nullptr) return phases_->time_count();
  return histories_.empty() ? 0 : histories_.front().time_count();
}

}  // namespace ergopop::studies
