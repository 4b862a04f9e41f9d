// Loading the scenes of tests/stability/scenes/ with the full fluid and solid schemas.
#pragma once

#include <string>

#include "cosim/isph/isph_solver.hpp"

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

// Kinetic plus gravitational energy of the fluid, J (per metre in 2D), datum at the origin.
template <int D>
double mechanical_energy(const isph::IsphSolver<D>& fluid) {
  const auto& p = fluid.particles();
  const Vec<D> g = fluid.settings().gravity;
  double e = 0.0;
  for (std::size_t i = 0; i < p.fluid_count; ++i)
    e += p.mass[i] * (0.5 * p.velocity[i].squaredNorm() - g.dot(p.position[i]));
  return e;
}

// What the fluid can release: its energy now less the potential energy of the same water at
// rest, a flat layer on the tank's floor (gravity along -y in 2D, -z in 3D). A datum-free
// scale for an energy bound, unlike the energy itself.
template <int D>
double releasable_energy(const isph::IsphSolver<D>& fluid) {
  const auto& s = fluid.settings();
  const auto& p = fluid.particles();
  double mass = 0.0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) mass += p.mass[i];
  double floor = 1.0;  // m (2D: per metre of depth), m^2 (3D)
  for (int d = 0; d + 1 < D; ++d) floor *= s.tank_hi(d) - s.tank_lo(d);
  const double layer = mass / (s.density * floor);
  const double g = s.gravity.norm();
  return mechanical_energy(fluid) - mass * g * (s.tank_lo(D - 1) + 0.5 * layer);
}

}  // namespace cosim::stability
