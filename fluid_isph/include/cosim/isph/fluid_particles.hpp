// Structure-of-arrays store of the SPH particles: fluid particles first, then boundary
// particles (tank walls, gate) with a prescribed velocity. The boundary layer next to the fluid
// ("wall" particles) takes part in the pressure Poisson equation, as in MPS and Asai's ISPH;
// the layers behind it ("dummy" particles) only complete the kernel support of the density.
#pragma once

#include <cstdint>
#include <vector>

#include "cosim/common/vector_types.hpp"

namespace cosim::isph {

using cosim::Vec;

template <int D>
struct FluidParticles {
  std::size_t fluid_count = 0;  // indices [0, fluid_count) are fluid, the rest boundary

  std::vector<std::uint64_t> id;
  std::vector<Vec<D>> position;  // m
  std::vector<Vec<D>> velocity;  // m/s: Darcy (superficial) velocity eps * v_f for fluid (Eq. 6)
  std::vector<double> mass;      // kg, constant (Eq. 25)
  std::vector<double> pressure;  // Pa
  std::vector<double> density;   // kg/m^3: particle density <rho_bar> = sum_j m_j W_ij
  std::vector<double> porosity;  // eps in (0, 1]
  std::vector<std::uint8_t> free_surface;
  std::vector<int> moving_wall;     // boundary: index of its moving wall, -1 for fixed
  std::vector<std::uint8_t> dummy;  // boundary behind the wall layer
  std::vector<long> anchor;         // dummy: the nearest wall particle, whose pressure it mirrors

  std::size_t size() const { return id.size(); }
  bool is_fluid(std::size_t i) const { return i < fluid_count; }
  bool is_dummy(std::size_t i) const { return dummy[i] != 0; }

  // Reorders the fluid particles: fluid particle i becomes the one that was order[i] (a
  // permutation of [0, fluid_count)); the boundary keeps its indices.
  void permute_fluid(const std::vector<int>& order) {
    permute(id, order);
    permute(position, order);
    permute(velocity, order);
    permute(mass, order);
    permute(pressure, order);
    permute(density, order);
    permute(porosity, order);
    permute(free_surface, order);
    permute(moving_wall, order);
    permute(dummy, order);
    permute(anchor, order);
  }
  template <typename T>
  void permute(std::vector<T>& values, const std::vector<int>& order) const {
    std::vector<T> old(values.begin(), values.begin() + static_cast<long>(fluid_count));
    for (std::size_t i = 0; i < fluid_count; ++i)
      values[i] = old[static_cast<std::size_t>(order[i])];
  }

  void add(std::uint64_t particle_id, const Vec<D>& x, const Vec<D>& v, double m, int wall = -1,
           bool is_dummy = false) {
    dummy.push_back(is_dummy);
    anchor.push_back(-1);
    id.push_back(particle_id);
    position.push_back(x);
    velocity.push_back(v);
    mass.push_back(m);
    pressure.push_back(0.0);
    density.push_back(0.0);
    porosity.push_back(1.0);
    free_surface.push_back(0);
    moving_wall.push_back(wall);
  }
};

}  // namespace cosim::isph
