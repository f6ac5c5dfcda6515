#pragma once
// The four renderings of the table model (reports/table.hpp). Markdown and HTML show each cell as a reader
// sees it; CSV and JSON write its value: the shortest decimal that reads back to the same double, `inf`
// (CSV) or null (JSON) for an endless value, `NA` (CSV) or null (JSON) for a missing one.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "reports/table.hpp"

namespace ergopop::reports {

// "| a | b |\n|---|---|\n…": a `|` or a backslash in a cell or header is escaped with a backslash; an
// empty cell is "| |".
std::string markdown_table(const Table& table);
// "# title", the notes, then per section "## title", its notes and per table "### title", notes, rows.
std::string markdown_document(const TableDocument& document);

// One header line of column keys (with a `unit` column after the first when the rows carry units), then
// one line per row; fields quoted as RFC 4180 says (when they hold a comma, a quote or a line break,
// quotes doubled); an interval fills two columns, `<key>_lower` and `<key>_upper`. Lines end in "\n".
std::string csv_table(const Table& table);
// One CSV field as RFC 4180 writes it: as is, or in double quotes (quotes doubled) when it holds a comma,
// a quote or a line break. The long-form run CSV (reports/run_csv.cpp) writes its fields with it too.
std::string csv_field(std::string_view text);
// A file name for the table's CSV: its id with every character outside [A-Za-z0-9._-] replaced by '_'.
std::string csv_file_name(const Table& table);

// {"id", "title", "columns": [keys], "units": [per row, when present], "rows": [[values]]}; an
// interval is [lower, upper]; text cells are strings.
std::string json_table(const Table& table);
// The same as a JSON value, for a document that holds several tables (reports/run_report.cpp).
nlohmann::ordered_json json_table_value(const Table& table);

// A <table> with the title as its caption; every value cell carries data-value (the CSV text of its
// value), a flagged cell the class "cannot-hold". Text is HTML-escaped.
std::string html_table(const Table& table);
// The notes, sections and tables as HTML (h2, h3, p, table), inline `code` and **bold** kept.
std::string html_sections(const TableDocument& document);
// Text with &, <, >, " and ' escaped.
std::string html_escape(const std::string& text);
// A Markdown note paragraph as HTML: escaped, with `code` and **bold** turned into <code> and <strong>.
std::string html_inline(const std::string& markdown);

// The CSV text of a number: shortest round-trip decimal, "inf" or "-inf"; shared by CSV and HTML.
std::string value_text(double value);

}  // namespace ergopop::reports
