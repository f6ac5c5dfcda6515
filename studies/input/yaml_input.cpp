#include "studies/input/yaml_input.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ergopop::studies {

namespace {
std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}
}  // namespace

void YamlInput::fail(const YAML::Node& at, const std::string& message) const {
  throw std::invalid_argument(location(file_name_, at.Mark()) + ": " + message);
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
      fail(entry.first,
           "unknown key '" + key + "' in " + std::string(what) + "; expected one of: " + expected);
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
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    fail(node, "expected a number for " + std::string(what) + ", got '" + s + "'");
  if (!std::isfinite(value))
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
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || s[0] == '-' || end != s.c_str() + s.size() || errno == ERANGE || value < lo || value > hi)
    fail(node, "expected a whole number for " + std::string(what) + " in [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "], got '" + s + "'");
  return value;
}

std::string YamlInput::text(const YAML::Node& node, std::string_view what) const {
  if (!node.IsScalar()) fail(node, "expected text for " + std::string(what));
  return node.Scalar();
}

YAML::Node parse_yaml(const std::string& text, const std::string& file_name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(location(file_name, e.mark) + ": invalid YAML: " + e.msg);
  }
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open file for reading");
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) throw std::invalid_argument(path + ": error while reading the file");
  return contents.str();
}

YAML::Node load_yaml_file(const std::string& path) { return parse_yaml(read_text_file(path), path); }

}  // namespace ergopop::studies
