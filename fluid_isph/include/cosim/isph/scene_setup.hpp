// Builds the ISPH solver from a validated scene: fluid regions on a lattice, boundary particle
// layers at the tank walls and the gate, porous zones. Refuses fluid outside the tank or
// inside the gate, naming the region.
#pragma once

#include "cosim/common/scene.hpp"
#include "cosim/isph/isph_solver.hpp"

namespace cosim::isph {

// `solids`: the solids at t0, for a scene whose fluid interacts with them (their porosity
// thins the initial fluid lattice).
template <int D>
IsphSolver<D> build_solver(const scene::Scene& scene, const SolidSample<D>& solids = {});

}  // namespace cosim::isph
