// The faces of the walls that the fluid can wet, one patch per wall-layer particle: the force
// of the fluid's pressure on a wall as the integral of the pressure over its faces, F = sum
// p_face A n. Each wall-layer particle sits dx/2 outside a face and stands for dx^(D-1) of it;
// the pressure at the face is the particle's, carried over the half spacing with the
// hydrostatic difference. A particle outside two faces at once (a tank corner) faces no fluid;
// a box's face on the tank's boundary (a gate standing on the floor) is not wetted.
#pragma once

#include <cstddef>
#include <vector>

#include "cosim/isph/fluid_particles.hpp"

namespace cosim::isph {

template <int D>
struct WallFace {
  std::size_t particle = 0;         // the wall-layer particle
  Vec<D> to_face = Vec<D>::Zero();  // m, from the particle to the centre of its patch
  Vec<D> normal = Vec<D>::Zero();   // unit, from the fluid into the wall
  int wall = -1;                    // the box (moving_wall index); -1: the tank
};

// The faces of the tank's walls and of the boxes (each box's extent is that of its boundary
// lattice, dx/2 beyond its outermost particles).
template <int D>
std::vector<WallFace<D>> wall_faces(const FluidParticles<D>& p, const Vec<D>& tank_lo,
                                    const Vec<D>& tank_hi, double spacing);

}  // namespace cosim::isph
