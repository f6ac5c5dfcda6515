#pragma once
// What holds the body up in the inverse dynamics (models/inverse_dynamics.hpp).
//  * pelvis: the pelvis is fixed in the world (the paper's setting and the default): the world supplies
//    whatever wrench keeps it in place, so the legs hang and their torques are those of hanging legs.
//  * standing: the feet carry the body's weight, its inertial forces and every external load through
//    ground reactions at the feet, split between the two feet by the rule of models/ground_reaction.hpp;
//    the leg chains are then loaded from the foot up, as in a standing person.
#include <string_view>

namespace ergopop::models {

enum class BodySupport { pelvis, standing };

// "pelvis" or "standing", the names study files and options use.
std::string_view to_string(BodySupport support);

// Inverse of to_string; throws std::invalid_argument naming the accepted values otherwise.
BodySupport parse_body_support(std::string_view name);

}  // namespace ergopop::models
