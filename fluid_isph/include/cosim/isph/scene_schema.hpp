// Keys of the scene's `fluid` section, owned by the fluid solver.
#pragma once

#include "cosim/common/scene_schema.hpp"

namespace cosim::isph {

scene::Key fluid_section_schema();

}  // namespace cosim::isph
