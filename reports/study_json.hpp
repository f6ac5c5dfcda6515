#pragma once
// The study as its file wrote it (studies/input/study_echo.hpp), with the workers and seed it ran with:
// carried by every JSON result so that the result says how it was made, and readable back as the same study.
#include <nlohmann/json.hpp>

#include "studies/input/study.hpp"

namespace ergopop::reports {

nlohmann::ordered_json study_to_json(const studies::Study& study);

// How every JSON result of `ergopop run` begins (studies/SCHEMA.md, "The JSON result"): the study echo, seed,
// workers, program version and source commit; the tables follow.
nlohmann::ordered_json result_header(const studies::Study& study);

// The two states JSON writes in place of a number: a percentile that falls among the workers exhausted by
// then, and a time to exhaustion not reached within the task (∞ in the text outputs).
inline constexpr const char* kExhaustedJson = "exhausted";
inline constexpr const char* kNotExhaustedJson = "not_exhausted";

}  // namespace ergopop::reports
