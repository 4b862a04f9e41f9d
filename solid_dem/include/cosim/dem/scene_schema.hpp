// Keys of the scene's `solid` section, owned by the DEM solver.
#pragma once

#include "cosim/common/scene_schema.hpp"

namespace cosim::dem {

scene::Key solid_section_schema();

}  // namespace cosim::dem
