#pragma once
// The YAML side of studies/input/posture_file.hpp, for the input layer's own parsers (a study's task
// node is a posture file's map): kept out of posture_file.hpp so that only the input layer sees yaml-cpp.
#include <yaml-cpp/yaml.h>

#include <string>

#include "studies/input/posture_file.hpp"

namespace ergopop::studies {

// `node` is the map holding the keys of posture_file.hpp (a whole posture file, or a study's task node).
TaskState parse_task_state(const YAML::Node& node, const std::string& file_name);

}  // namespace ergopop::studies
