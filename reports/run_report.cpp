#include "reports/run_report.hpp"

#include <stdexcept>
#include <string>

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

OutputFormat parse_output_format(std::string_view name) {
  if (name == "md") return OutputFormat::markdown;
  if (name == "csv") return OutputFormat::csv;
  if (name == "json") return OutputFormat::json;
  throw std::invalid_argument("unknown output format '" + std::string(name) + "'; expected md, csv or json");
}

std::string render(const studies::RunResult& result, OutputFormat format) {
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
