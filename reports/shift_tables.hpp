#pragma once
// `ergopop run` on a task of phases (studies/runs/shift_summary.hpp) as the table model: per joint the
// HS(t)/HS_max bands over the task with the fraction exhausted, the time and cycle of exhaustion per
// percentile, and the work–rest answer when the study asks for one. run_document renders this for such a
// study, so Markdown, the per-table CSV/JSON and the HTML report all show the same tables.
#include "reports/table.hpp"
#include "studies/runs/run_result.hpp"

namespace ergopop::reports {

TableDocument shift_document(const studies::RunResult& result);

}  // namespace ergopop::reports
