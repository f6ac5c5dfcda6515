#pragma once
// `ergopop run`'s result as text: Markdown, CSV or JSON (the JSON schema is in studies/SCHEMA.md).
#include <string>
#include <string_view>

#include "studies/runs/run_result.hpp"

namespace ergopop::reports {

enum class OutputFormat { markdown, csv, json };

// "md", "csv" or "json"; anything else throws std::invalid_argument naming the accepted values.
OutputFormat parse_output_format(std::string_view name);

std::string render_markdown(const studies::RunResult& result);
std::string render_csv(const studies::RunResult& result);
std::string render_json(const studies::RunResult& result);
std::string render(const studies::RunResult& result, OutputFormat format);

}  // namespace ergopop::reports
