#pragma once
// The run notes of a joint whose strength is a published law (models/published_strength_law.hpp): where the
// law's bound replaces the strength (Anderson 2007's cap, docs/sources.md) and where the law is evaluated
// outside its source's domain (models/anderson_2007_domain.hpp: the joint's angle clamped to the range, or
// workers younger than the source's subjects). A held posture is one state; a task of phases is every loaded
// step (a hold, a motion's frame intervals) weighted by its duration, so the notes say over what share of
// the cycle's loaded time the bound or the clamp applies. The bound is read at the study's reference worker
// of each sex (reference stature and mass, the middle of the sex's age range), as the percentile grid's.
#include <string>

#include "studies/input/study.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {

// "" when there is nothing to say; notes are joined by "; ".
std::string published_strength_notes(const Study& study, const OutcomeJointSpec& spec,
                                     const ReportedJoint& joint);

}  // namespace ergopop::studies
