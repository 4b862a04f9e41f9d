// Fickian particle shifting (Lind et al. 2012): each fluid particle moves down the gradient of
// the particle concentration C, dr = -D grad C, so that the particles stay evenly spread instead
// of clustering along streamlines. Three choices make it hold still water still at any
// resolution and step (docs/fluid.md, "Particle shifting"):
//
// - Its own kernel: grad C is summed with the Wendland C2 kernel at h_s = dx (pairs: the mean
//   of their smoothing lengths times dx / h), not the SPH kernel. With the SPH kernel (h = 1.3
//   dx) a square lattice is a saddle of C: the shear mode of alternate columns grows by about
//   2.6 % of A per step, so shifting turns a lattice at rest into a hexagonal one and stirs the
//   water while doing so. At h_s = dx every mode of the square and the cubic lattice decays.
// - A rate, not a step: D = A h_s^2 per step of the flow's own time scale (the smaller of the
//   CFL step cfl h / v_max and 0.25 sqrt(h / g)), so a step cut shorter by a scene's time.dt or
//   by the coupling shifts in proportion. Per step whatever dt, the equilibrium between the
//   shift and the pressure that pushes back is a velocity ~ D / dt, which stirs still water at
//   small steps. `travelled` instead takes D = A h_s |v_i| dt (Skillen et al. 2013), zero at
//   rest also for a disordered start. D is capped at 0.4 h_s^2: above 2 / lambda_max of the
//   lattice's shifting operator (0.49 h_s^2 in 2D, 0.44 h_s^2 in 3D) the shortest mode diverges.
// - The free surface: in the band of particles within a kernel of a free-surface particle, the
//   component along the surface normal is removed (the truncated kernel's grad C would push
//   the band outwards every step, against the pressure). The normal is the kernel average of
//   the neighbours' -grad C, so that tangential disorder in the band is still removed.
#pragma once

#include <cstdint>
#include <vector>

#include "cosim/isph/fluid_particles.hpp"
#include "cosim/isph/kernel.hpp"
#include "cosim/isph/neighbour_list.hpp"

namespace cosim::isph {

struct ShiftingSettings {
  double coefficient = 0.0;  // A; 0: no shifting
  bool travelled = false;    // D = A h_s |v| dt instead of A h_s^2 per flow step
};

template <int D>
class ParticleShifting {
 public:
  // `sph_kernel`: the fluid's kernel, whose weights average the band's normal.
  ParticleShifting(ShiftingSettings settings, double spacing, const Kernel<D>& sph_kernel);

  // The displacement of each fluid particle over a step dt of a flow whose own step is
  // `flow_step` (s). `volume`: m / rho of every particle; `smoothing`: each particle's h
  // (empty: one h for all, spacing * smoothing_ratio).
  void compute(const FluidParticles<D>& p, const NeighbourList<D>& nbrs,
               const std::vector<double>& volume, const std::vector<double>& smoothing, double dt,
               double flow_step, std::vector<Vec<D>>& shift) const;

  // The cap on D over h_s^2 (see above).
  static constexpr double max_diffusion = 0.4;

 private:
  double diffusion(const FluidParticles<D>& p, std::size_t i, double h_s, double dt,
                   double flow_step) const;

  ShiftingSettings s_;
  double spacing_;
  double smoothing_ratio_;
  Kernel<D> sph_kernel_;
  // scratch, per fluid particle
  mutable std::vector<Vec<D>> grad_c_;
  mutable std::vector<std::uint8_t> in_band_;
};

}  // namespace cosim::isph
