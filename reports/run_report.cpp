#include "reports/run_report.hpp"

#include <stdexcept>
#include <string>

#include "reports/program_version.hpp"
#include "reports/run_tables.hpp"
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
  // it, JSON an object of the tables by id.
  if (result.shift && format != OutputFormat::markdown) {
    const TableDocument doc = run_document(result);
    std::string text = format == OutputFormat::json ? "{\n" : "";
    bool first = true;
    for (const TableSection& section : doc.sections)
      for (const Table& table : section.tables) {
        if (format == OutputFormat::csv) {
          if (!first) text += '\n';
          text.append("# ").append(table.id).append("\n").append(csv_table(table));
        } else {
          if (!first) text += ",\n";
          text.append("\"").append(table.id).append("\": ").append(json_table(table));
        }
        first = false;
      }
    if (format == OutputFormat::json)
      text.append(",\n\"program\": \"").append(program_version_line()).append("\"\n}\n");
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
