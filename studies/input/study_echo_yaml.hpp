#pragma once
// A study file's tree as its echo (studies/input/study_echo.hpp).
#include <yaml-cpp/yaml.h>

#include "studies/input/study_echo.hpp"

namespace ergopop::studies {

// A plain scalar that reads as a decimal number (studies/input/decimal_number.hpp) is a number; a quoted one,
// or any other, is text.
StudyEcho echo_of(const YAML::Node& node);

}  // namespace ergopop::studies
