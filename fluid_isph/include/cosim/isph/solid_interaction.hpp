// The fluid side of the overlap model (paper section 2.3-2.4, DESIGN.md s. 4): porosity of the
// fluid from the solids (Eqs. 21-22), porosity, fluid velocity and pressure gradient at each
// solid (Eq. 23), the fluid force on each solid (drag Eqs. 34-38, buoyancy Eq. 26 or -V_s grad p)
// and the exact reaction of that force on the fluid particles.
//
// Exact action and reaction of the drag: every solid quantity is a normalized kernel
// interpolation of fluid particles j with weights w_kj = V_j W_kj / S_k (S_k = sum_j V_j W_kj),
// and the fluid particle j receives -F_d,k w_kj. The weights of each solid sum to one, so the
// drags on fluid plus solids sum to zero to round-off.
//
// Buoyancy has no reaction here in Eq. 6's form (the default): that equation carries it. Multiplied
// by a particle's mass m = eps rho V (V its bulk volume), Eq. 6 gives it the weight m g / eps = eps
// rho V g + (1 - eps) rho V g and the full pressure force -V grad p: the second weight term is
// exactly the reaction of the buoyancy (1 - eps) V rho g on the solids in V, so that a resting
// bed under still water has the hydrostatic grad p = rho g. Adding the reaction once more would
// raise the pressure in a bed by the solids' volume fraction.
//
// The conservative form (MomentumExchange::Conservative) instead gives the fluid its own weight
// m g, the whole pressure force of its bulk volume and the reaction of the solids' whole force,
// buoyancy included, with the same weights as the drag's: then fluid plus solids change their
// momentum only by gravity and the walls, to round-off (docs/coupling.md).
//
// In 2D every bead is a sphere in a slab as deep as its diameter (or `slab_depth`): its volume
// fraction in the plane is V_s / depth, which is already the 3D porosity of that slab (a
// hexagonal monolayer of touching spheres: eps = 1 - pi / (3 sqrt 3) = 0.395), and the fluid,
// whose particles carry mass per unit depth, receives -F_k / depth.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cosim/common/cell_grid.hpp"
#include "cosim/isph/fluid_particles.hpp"
#include "cosim/isph/kernel.hpp"

namespace cosim::isph {

enum class DragLaw {
  Akbari,      // Eq. 37 with Eq. 11, i.e. Eq. 38 (alpha_c, beta_c of the resistance)
  ErgunWenYu,  // Eqs. 34-36 with Schiller-Naumann C_d, switched at eps = 0.8
  Blended,     // Eqs. 35 and 36 blended smoothly across eps = 0.8 (Huilin and Gidaspow 2003)
};
enum class BuoyancyModel {
  Archimedes,        // Eq. 26: -rho_f V_s g, scaled by the wetted fraction of the kernel
  PressureGradient,  // -V_s grad p: vanishes above the free surface by itself
};

std::string drag_law_name(DragLaw law);

// Schiller-Naumann drag coefficient of a sphere at particle Reynolds number re.
double schiller_naumann(double re);

// The drag law as F_d = K v_r: returns K (kg/s) for one sphere of diameter d (m) and volume
// V_s (m^3) at porosity eps, relative speed |v_r| (m/s), fluid density rho (kg/m^3) and dynamic
// viscosity mu (Pa s).
struct DragInputs {
  double porosity;
  double diameter;
  double volume;
  double relative_speed;
  double density;
  double dynamic_viscosity;
  double alpha_c = 200.0;  // Akbari's constants (Eqs. 9-10)
  double beta_c = 1.1;
};
double drag_factor(DragLaw law, const DragInputs& in);

// Terminal settling speed (m/s) of a lone sphere under `law` at porosity eps: the speed where
// the drag balances (rho_s - rho_f) V_s g. Solved by bisection; the analytic reference of the
// settling tests.
double terminal_speed(DragLaw law, double porosity, double diameter, double solid_density,
                      double fluid_density, double kinematic_viscosity, double gravity,
                      double alpha_c = 200.0, double beta_c = 1.1);

// How the fluid's momentum equation carries the solids (the comment at the top).
enum class MomentumExchange {
  Eq6,           // Akbari's Eq. 6: weight m g / eps, pressure and drag reaction over eps C_r
  Conservative,  // weight m g, C_r = 1, the reaction of the drag and the buoyancy, whole
};

DragLaw drag_law_from_name(const std::string& name);
BuoyancyModel buoyancy_from_name(const std::string& name);
MomentumExchange momentum_exchange_from_name(const std::string& name);

struct InteractionSettings {
  std::optional<DragLaw> drag;            // none: no drag term
  std::optional<BuoyancyModel> buoyancy;  // none: no buoyancy term
  double porosity_min = 0.3;              // eps is clamped to [porosity_min, 1]
  double slab_depth = 0.0;                // 2D: m; 0 uses each bead's diameter
  double alpha_c = 200.0, beta_c = 1.1;   // Akbari's constants for the akbari law
  // Smoothing length of the kernel that interpolates the fluid at a solid and spreads its
  // reaction, over the bead's porosity kernel: above 1 a bead's own reaction is spread over more
  // fluid and averaged out of the velocity it reads (the self-induced velocity,
  // docs/coupling.md).
  double coupling_width = 1.0;
  // Each bead's porosity kernel has the smoothing length the fluid would have at a spacing of
  // the larger of dx and the bead's diameter: h_k = max(h, (h / dx) d_k). A bead wider than the
  // fluid's spacing is then still smoothed over a few of its diameters, as the unresolved model
  // assumes, and a refined fluid keeps the coupling's kernel in metres (docs/coupling.md).
  double smoothing_ratio = 1.3;  // h / dx of the fluid
  // The start's relaxation of the fluid around the solids (IsphSolver::relax_initial_state)
  // stops after this many iterations, or once the largest |rho / (eps rho0) - 1| is below the
  // tolerance and the mean below a tenth of it.
  int initial_relaxation_iterations = 200;
  double initial_relaxation_tolerance = 0.05;
  MomentumExchange momentum = MomentumExchange::Eq6;
};

// The solids as the fluid sees them (from the protocol's SolidState).
template <int D>
struct SolidSample {
  std::vector<std::uint64_t> id;
  std::vector<Vec<D>> position;  // m
  std::vector<Vec<D>> velocity;  // m/s
  std::vector<double> diameter;  // m
  std::vector<double> density;   // kg/m^3
  std::size_t size() const { return id.size(); }
};

// What the exchange computed at each solid, for output and the tests.
template <int D>
struct SolidExchange {
  std::vector<Vec<D>> force;            // N on each solid (drag + buoyancy)
  std::vector<Vec<D>> drag;             // N, the drag part
  std::vector<double> porosity;         // eps_s (Eq. 23)
  std::vector<double> wetted_fraction;  // S_k / (kernel part inside the tank), in [0, 1]
  std::vector<Vec<D>> fluid_velocity;   // m/s, interstitial, interpolated at the solid
};

template <int D>
class SolidInteraction {
 public:
  // `tank_lo`, `tank_hi`: the fluid domain, whose walls truncate the porosity kernels.
  SolidInteraction(InteractionSettings settings, const Kernel<D>& kernel, double fluid_density,
                   double kinematic_viscosity, Vec<D> gravity, Vec<D> tank_lo, Vec<D> tank_hi);

  void set_solids(SolidSample<D> solids);
  const SolidSample<D>& solids() const { return solids_; }
  const InteractionSettings& settings() const { return s_; }

  // Solid volume (m^3, per unit depth in 2D) each sphere contributes to the porosity sums.
  double porosity_volume(std::size_t k) const;
  // m: the smoothing length of bead k's porosity kernel, and of its coupling kernel.
  double porosity_h(std::size_t k) const { return porosity_h_[k]; }
  double coupling_h(std::size_t k) const { return s_.coupling_width * porosity_h_[k]; }
  // Depth (m) of the slab a 2D bead stands for: the fluid receives force / depth; 1 in 3D.
  double force_depth(std::size_t k) const;

  // Eqs. 21-22: 1 - eps at each particle from the solids, each bead's kernel normalized over
  // the part of its support (centred at the particle) inside the tank, so that a uniform bed
  // reads its solid fraction up to the walls whatever the kernels' width, and its rate
  // d(1 - eps)/dt at the fixed point (1/s) from the solids' velocities: the source of the
  // continuity equation d eps/dt + div v_bar = 0. Fluid particles only; the others get 0.
  struct Fraction {
    std::vector<double> value, rate;
  };
  Fraction solid_fraction(const FluidParticles<D>& particles) const;
  // The part inside the tank of a kernel of smoothing length h centred at x (1 far from the
  // walls; at least 1/4).
  double inside_fraction(const Vec<D>& x, double h) const;

  // Eq. 23 and the forces: returns the exchange at each solid and writes the reaction (of the
  // drag; of the whole force in the conservative form) on each fluid particle into `fluid_force`
  // (N, per unit depth in 2D; sized to the fluid count). `volume` holds m_j / rho_bar_j of every
  // particle; `grid` is the cell grid of all SPH particles (with a coupling_width above 1 a grid of
  // the wider support is built here). Also sets stable_dt().
  SolidExchange<D> exchange(const FluidParticles<D>& particles, const std::vector<double>& volume,
                            const CellGrid<D>& grid, std::vector<Vec<D>>& fluid_force) const;

  // Largest explicit step (s) for the drag relaxation of the solids of the last exchange and of
  // the fluid particles that receive its reaction.
  double stable_dt() const { return stable_dt_; }

 private:
  InteractionSettings s_;
  Kernel<D> kernel_;
  double rho_, nu_;
  Vec<D> gravity_;
  Vec<D> tank_lo_, tank_hi_;
  // The kernel's volume beyond a plane at distance s h from its centre, at s = 0, ds, 2 ds, ...
  std::vector<double> beyond_;
  double beyond_step_ = 0.0;
  double beyond(double s) const;  // interpolated in the table; s in units of h
  SolidSample<D> solids_;
  std::vector<double> porosity_h_;  // m, per solid
  double porosity_support_ = 0.0;   // m, the largest porosity kernel's
  double coupling_support_ = 0.0;   // m, the largest coupling kernel's
  CellGrid<D> solid_grid_;
  mutable CellGrid<D> coupling_grid_;  // all SPH particles, cells of the coupling support
  mutable double stable_dt_;
};

}  // namespace cosim::isph
