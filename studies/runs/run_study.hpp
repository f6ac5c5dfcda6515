#pragma once
// `ergopop run` without the command line: a resolved study through the pipeline into a RunResult.
#include "engine/run_options.hpp"
#include "studies/input/study.hpp"
#include "studies/runs/run_result.hpp"

namespace ergopop::studies {

RunResult run_study(const Study& study, const engine::RunOptions& options);

}  // namespace ergopop::studies
