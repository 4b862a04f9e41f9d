// Loading the scenes of tests/stability/scenes/ with the full fluid and solid schemas.
#pragma once

#include <string>

#include "../validation/config_scene.hpp"
#include "cosim/common/scene_sections.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/isph/scene_schema.hpp"

namespace cosim::stability {

// tests/stability/scenes/NAME, with textual edits (validation::load_edited).
inline scene::Scene load_hard_case(const std::string& name,
                                   const validation::SceneEdits& edits = {}) {
  return validation::load_edited(
      std::string(COSIM_SOURCE_DIR) + "/tests/stability/scenes/" + name,
      scene::scene_schema(isph::fluid_section_schema(), dem::solid_section_schema()), edits);
}

}  // namespace cosim::stability
