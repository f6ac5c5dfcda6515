#include "models/body_support.hpp"

#include <stdexcept>
#include <string>

namespace ergopop::models {

std::string_view to_string(BodySupport support) {
  return support == BodySupport::pelvis ? "pelvis" : "standing";
}

BodySupport parse_body_support(std::string_view name) {
  if (name == "pelvis") return BodySupport::pelvis;
  if (name == "standing") return BodySupport::standing;
  throw std::invalid_argument("unknown support '" + std::string(name) + "'; expected pelvis or standing");
}

}  // namespace ergopop::models
