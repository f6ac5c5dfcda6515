#include "studies/input/decimal_number.hpp"
#include "studies/input/study_echo_yaml.hpp"

namespace ergopop::studies {

StudyEcho echo_of(const YAML::Node& node) {
  StudyEcho echo;
  if (node.IsMap()) {
    echo.kind = StudyEcho::Kind::map;
    for (const auto& entry : node) {
      echo.keys.push_back(entry.first.Scalar());
      echo.children.push_back(echo_of(entry.second));
    }
  } else if (node.IsSequence()) {
    echo.kind = StudyEcho::Kind::sequence;
    for (const YAML::Node& item : node) echo.children.push_back(echo_of(item));
  } else if (node.IsScalar()) {
    echo.scalar = node.Scalar();
    // "!" marks a quoted scalar (yaml-cpp): "30" in quotes is text, as the study's reader takes it.
    echo.kind =
        node.Tag() != "!" && is_decimal_number(echo.scalar) ? StudyEcho::Kind::number : StudyEcho::Kind::text;
  }
  return echo;
}

}  // namespace ergopop::studies
