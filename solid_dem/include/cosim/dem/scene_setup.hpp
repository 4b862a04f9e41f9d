// Builds a DEM solver from a validated scene: particles (listed and filled regions), walls from
// the shared geometry, contact law and the named effects. Refuses initial states that would
// explode: overlaps beyond the allowed fraction (listing the worst pairs) and particles outside
// the walls.
#pragma once

#include "cosim/common/scene.hpp"
#include "cosim/dem/dem_solver.hpp"

namespace cosim::dem {

template <int D>
DemSolver<D> build_solver(const scene::Scene& scene);

// Walls of the scene's `geometry` (tank sides, planes, gate).
template <int D>
WallSet<D> walls_from_scene(const scene::Scene& scene);

}  // namespace cosim::dem
