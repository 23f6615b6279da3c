#pragma once
// The schema of a world file (docs/simulator.md documents every key with an example).

#include "saferpath/parameters.h"

namespace saferpath::sim {

// The schema of a world: `floor`, `sky_colour`, `boxes`, `cylinders`, `walls`, `randomisers`.
// Validate a file with ParameterValidator(nullptr).validate_or_throw(node, world_schema()) and
// build it with World::from_parameters(); or nest it in another schema with add_section().
ParameterSchema world_schema();

}  // namespace saferpath::sim
