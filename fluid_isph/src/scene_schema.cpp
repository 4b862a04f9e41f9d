#include "cosim/isph/scene_schema.hpp"

#include "cosim/common/scene_sections.hpp"

namespace cosim::isph {

scene::Key fluid_section_schema() {
  using scene::Key;
  std::vector<Key> keys = scene::partner_keys("fluid");
  keys.push_back(Key::number("density").unit("kg/m^3").above(0).fallback("1000").meaning(
      "fluid density rho_f"));
  keys.push_back(Key::number("kinematic_viscosity").unit("m^2/s").at_least(0).fallback("1e-6").meaning(
      "molecular kinematic viscosity nu_w"));
  return Key::section("fluid", std::move(keys))
      .meaning("The fluid partner. Omit the section and no fluid process starts.");
}

}  // namespace cosim::isph
