#pragma once
// `ergopop validate`'s result as text: Markdown or JSON.
#include <string>

#include "studies/runs/validation.hpp"

namespace ergopop::reports {

std::string render_validation_markdown(const studies::ValidationResult& result);
std::string render_validation_json(const studies::ValidationResult& result);

}  // namespace ergopop::reports
