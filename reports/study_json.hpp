#pragma once
// The resolved study as JSON, carried by every output so that a result file says how it was made.
#include <nlohmann/json.hpp>

#include "studies/input/study.hpp"

namespace ergopop::reports {

nlohmann::ordered_json study_to_json(const studies::Study& study);

}  // namespace ergopop::reports
