// Structure-of-arrays store of the DEM particles. Index order is the order particles were
// added (and the order of the coupling arrays); global ids identify particles across
// processes and checkpoints.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "cosim/common/vector_types.hpp"

namespace cosim::dem {

using cosim::moment;
using cosim::Spin;
using cosim::spin_cross;
using cosim::Vec;

// In 2D the particles are spheres whose centres move in a plane ("discs" in the plane): mass
// and inertia are those of a sphere, which is what the coupling to a 2D fluid and the rolling
// tests (a = 5/7 g sin(theta)) assume.
inline double sphere_mass(double density, double diameter) {
  return density * M_PI * diameter * diameter * diameter / 6.0;
}
inline double sphere_inertia(double mass, double diameter) {
  return mass * diameter * diameter / 10.0;  // Eq. 28
}

template <int D>
struct ParticleStore {
  std::vector<std::uint64_t> id;
  std::vector<Vec<D>> position;           // m
  std::vector<Vec<D>> velocity;           // m/s
  std::vector<Spin<D>> angular_velocity;  // rad/s
  std::vector<double> radius;             // m
  std::vector<double> density;            // kg/m^3
  std::vector<double> mass;               // kg
  std::vector<double> inertia;            // kg m^2
  std::vector<Vec<D>> force;              // N: contacts, gravity, buoyancy (not external)
  std::vector<Spin<D>> torque;            // N m
  std::vector<Vec<D>> external_force;     // N: from the coupling (fluid drag), held over a step
  // 1: the particle never moves (a glued bead of a rough base): infinite mass in contacts.
  std::vector<std::uint8_t> fixed;

  std::size_t size() const { return id.size(); }

  void add(std::uint64_t particle_id, const Vec<D>& x, const Vec<D>& v, double diameter, double rho,
           bool is_fixed = false) {
    id.push_back(particle_id);
    position.push_back(x);
    velocity.push_back(v);
    angular_velocity.push_back(Spin<D>::Zero());
    radius.push_back(0.5 * diameter);
    density.push_back(rho);
    mass.push_back(sphere_mass(rho, diameter));
    inertia.push_back(sphere_inertia(mass.back(), diameter));
    force.push_back(Vec<D>::Zero());
    torque.push_back(Spin<D>::Zero());
    external_force.push_back(Vec<D>::Zero());
    fixed.push_back(is_fixed);  // kinematic: the solver keeps its velocity, forces or not
  }
};

}  // namespace cosim::dem
