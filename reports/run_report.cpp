#include "reports/run_report.hpp"

#include <stdexcept>
#include <string>

#include "reports/run_tables.hpp"
#include "reports/study_json.hpp"
#include "reports/table_formats.hpp"

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

OutputFormat parse_output_format(std::string_view name) {
  if (name == "md") return OutputFormat::markdown;
  if (name == "csv") return OutputFormat::csv;
  if (name == "json") return OutputFormat::json;
  throw std::invalid_argument("unknown output format '" + std::string(name) + "'; expected md, csv or json");
}

std::string render(const studies::RunResult& result, OutputFormat format) {
  // A task of phases has its own tables (reports/shift_tables.hpp): CSV is each table after a line naming
  // it; JSON begins as every run's (the study echo, seed, workers, program) and holds the tables by id.
  if (result.shift && format != OutputFormat::markdown) {
    const TableDocument doc = run_document(result);
    if (format == OutputFormat::json) {
      nlohmann::ordered_json out = result_header(result.study);
      out["strength_provenance"] = result.strength_provenance;
      for (const TableSection& section : doc.sections)
        for (const Table& table : section.tables) out[table.id] = json_table_value(table);
      return out.dump(2) + "\n";
    }
    std::string text;
    for (const TableSection& section : doc.sections)
      for (const Table& table : section.tables) {
        if (!text.empty()) text += '\n';
        text.append("# ").append(table.id).append("\n").append(csv_table(table));
      }
    return text;
  }
  switch (format) {
    case OutputFormat::markdown:
      return render_markdown(result);
    case OutputFormat::csv:
      return render_csv(result);
    case OutputFormat::json:
      return render_json(result);
  }
  throw std::invalid_argument("unknown output format");
}

}  // namespace ergopop::reports
