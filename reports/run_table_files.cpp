#include "reports/run_table_files.hpp"

#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "reports/run_tables.hpp"
#include "reports/study_provenance.hpp"
#include "reports/table_formats.hpp"

namespace ergopop::reports {

std::vector<TableFile> render_table_files(const studies::RunResult& result, TableFileFormat format) {
  std::vector<const Table*> tables;
  const Table study =
      study_table(result.study, result.strength_provenance, fmt::format("{} workers", result.study.workers));
  const Table models = joint_models_table(result.study);
  const Table at_risk = at_risk_table(result.population, result.study.task.duration_s);
  tables.push_back(&study);
  tables.push_back(&models);
  if (!result.shift) tables.push_back(&at_risk);  // a task of phases: its shift.summary table says it
  const TableDocument doc = run_document(result);
  for (const TableSection& section : doc.sections)
    for (const Table& table : section.tables) tables.push_back(&table);
  std::vector<TableFile> files;
  std::set<std::string> names;
  for (const Table* table : tables) {
    std::string name = csv_file_name(*table);  // "<id>.csv"
    if (format == TableFileFormat::json) name.replace(name.size() - 4, 4, ".json");
    TableFile file{std::move(name), format == TableFileFormat::csv ? csv_table(*table) : json_table(*table)};
    // Two joint labels that differ only in characters a file name cannot hold would overwrite each other.
    if (!names.insert(file.name).second)
      throw std::invalid_argument("two tables would both be written to " + file.name +
                                  "; give the study's joints labels that differ in letters or digits");
    files.push_back(std::move(file));
  }
  return files;
}

}  // namespace ergopop::reports
