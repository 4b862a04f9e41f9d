// A 2D fluid solver from a scene's text, for the unit tests (`name` is the file name that the
// scene's errors quote).
#pragma once

#include <string>

#include "cosim/common/scene_sections.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "cosim/isph/scene_setup.hpp"

namespace cosim::isph {

inline IsphSolver<2> solver_from(const std::string& text, const std::string& name) {
  return build_solver<2>(scene::Scene::parse(
      text, name, scene::scene_schema(fluid_section_schema(), scene::unchecked_section("solid"))));
}

}  // namespace cosim::isph
