// JSON rendering of the table model.
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "reports/table_formats.hpp"

namespace ergopop::reports {

namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity: as in the run's JSON (reports/run_json.cpp), an endless value is null.
Json number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json cell_json(const Cell& cell) {
  switch (cell.kind()) {
    case Cell::Kind::number:
      return number(cell.value());
    case Cell::Kind::interval:
      return Json::array({number(cell.value()), number(cell.upper())});
    case Cell::Kind::text:
      return cell.written();
    case Cell::Kind::missing:
      break;
  }
  return nullptr;
}

}  // namespace

nlohmann::ordered_json json_table_value(const Table& table) {
  Json columns = Json::array();
  for (const Column& c : table.columns) columns.push_back(c.key);
  Json rows = Json::array();
  for (const auto& row : table.rows) {
    Json cells = Json::array();
    for (const Cell& cell : row) cells.push_back(cell_json(cell));
    rows.push_back(cells);
  }
  Json out = {{"id", table.id}, {"title", table.title}, {"columns", columns}};
  if (!table.row_units.empty()) out["units"] = table.row_units;
  out["rows"] = rows;
  return out;
}

std::string json_table(const Table& table) { return json_table_value(table).dump(2) + "\n"; }

}  // namespace ergopop::reports
