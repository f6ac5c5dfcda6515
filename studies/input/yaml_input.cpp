#include "studies/input/yaml_input.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "motion/regular_file.hpp"
#include "studies/input/decimal_number.hpp"
#include "studies/input/input_error.hpp"
#include "studies/input/yaml_document_rules.hpp"

namespace ergopop::studies {

namespace {

// Levenshtein distance, for "did you mean" on a misspelt key.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The allowed key nearest to `key`, if it is near enough to be a typo: at most 2 edits, and fewer than half
// the key's length (so "x" suggests nothing).
std::string_view nearest_key(std::string_view key, std::initializer_list<std::string_view> allowed) {
  std::string_view best;
  std::size_t best_distance = 3;
  for (std::string_view a : allowed) {
    const std::size_t d = edit_distance(key, a);
    if (d < best_distance && 2 * d < std::max(key.size(), a.size())) {
      best = a;
      best_distance = d;
    }
  }
  return best;
}

std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}
}  // namespace

std::string YamlInput::location_of(const YAML::Node& at) const { return location(file_name_, at.Mark()); }

void YamlInput::fail(const YAML::Node& at, const std::string& message) const {
  throw InputError(location(file_name_, at.Mark()) + ": " + message);
}

void YamlInput::require_map(const YAML::Node& node, std::string_view what,
                            std::initializer_list<std::string_view> allowed) const {
  if (!node.IsMap()) fail(node, "expected " + std::string(what) + " to be a mapping of keys to values");
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    bool known = false;
    for (std::string_view a : allowed) known = known || key == a;
    if (!known) {
      std::string expected;
      for (std::string_view a : allowed) expected += (expected.empty() ? "" : ", ") + std::string(a);
      const std::string_view near = nearest_key(key, allowed);
      const std::string hint = near.empty() ? "" : " (did you mean '" + std::string(near) + "'?)";
      fail(entry.first,
           "unknown key '" + key + "' in " + std::string(what) + hint + "; expected one of: " + expected);
    }
  }
}

YAML::Node YamlInput::required(const YAML::Node& map, std::string_view key) const {
  YAML::Node value = map[std::string(key)];
  if (!value) fail(map, "missing required key '" + std::string(key) + "'");
  return value;
}

double YamlInput::number(const YAML::Node& node, std::string_view what) const {
  if (!node.IsScalar()) fail(node, "expected a number for " + std::string(what));
  const std::string& s = node.Scalar();
  if (node.Tag() == "!")
    fail(node, "expected a number for " + std::string(what) + ", got the quoted text \"" + s +
                   "\"; write numbers without quotes");
  if (!is_decimal_number(s))
    fail(node, "expected a decimal number for " + std::string(what) + ", got '" + s + "'");
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(value))
    fail(node, "expected a finite number for " + std::string(what) + ", got '" + s + "'");
  return value;
}

double YamlInput::number_in(const YAML::Node& node, std::string_view what, double lo, double hi) const {
  const double value = number(node, what);
  if (value < lo || value > hi) {
    std::ostringstream range;
    range << "[" << lo << ", " << hi << "]";
    fail(node, "expected " + std::string(what) + " in " + range.str() + ", got " + node.Scalar());
  }
  return value;
}

double YamlInput::positive(const YAML::Node& node, std::string_view what) const {
  const double value = number(node, what);
  if (value <= 0.0) fail(node, "expected " + std::string(what) + " > 0, got " + node.Scalar());
  return value;
}

unsigned long long YamlInput::count(const YAML::Node& node, std::string_view what, unsigned long long lo,
                                    unsigned long long hi) const {
  if (!node.IsScalar()) fail(node, "expected a whole number for " + std::string(what));
  const std::string& s = node.Scalar();
  if (node.Tag() == "!")
    fail(node, "expected a whole number for " + std::string(what) + ", got the quoted text \"" + s +
                   "\"; write numbers without quotes");
  const bool digits_only = is_whole_number(s);
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = digits_only ? std::strtoull(s.c_str(), &end, 10) : 0;
  if (!digits_only || errno == ERANGE || value < lo || value > hi)
    fail(node, "expected a whole number for " + std::string(what) + " in [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "], got '" + s + "'");
  return value;
}

std::string YamlInput::text(const YAML::Node& node, std::string_view what) const {
  if (!node.IsScalar()) fail(node, "expected text for " + std::string(what));
  return node.Scalar();
}

std::string YamlInput::name(const YAML::Node& node, std::string_view what) const {
  std::string value = text(node, what);
  if (value.empty()) fail(node, "expected a non-empty " + std::string(what));
  if (value.find_first_of("\n\r\t") != std::string::npos)
    fail(node, "expected " + std::string(what) +
                   " on one line without tabs: it names a column and a row of the outputs");
  return value;
}

YAML::Node parse_yaml(const std::string& text, const std::string& file_name) {
  check_yaml_document(text, file_name);
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(location(file_name, e.mark) + ": invalid YAML: " + e.msg);
  }
}

std::string read_text_file(const std::string& path) {
  // Only a regular file of at most kMaxYamlFileBytes is a study or posture file (motion/regular_file.hpp, the
  // one reader of every input file); a failure while reading a file that opened stays the system's (exit 1).
  try {
    return motion::read_regular_file(path, kMaxYamlFileBytes, "expected a YAML file");
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

YAML::Node load_yaml_file(const std::string& path) { return parse_yaml(read_text_file(path), path); }

}  // namespace ergopop::studies
