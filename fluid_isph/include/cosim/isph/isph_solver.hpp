// Stabilized incompressible SPH (Asai et al. 2012) on Akbari's unified free-surface/seepage
// equation (paper Eqs. 6-10, 13-20). One step is a projection:
//   predictor  v* = v + dt (eps/C_r) (g/eps + nu_E lap v - a v - b |v| v)   (resistance implicit)
//   PPE        <lap p> = C_r/eps (rho0_bar/dt <div v*> + alpha eps (rho0_bar - <rho_bar>)/dt^2)
//   corrector  v = v* - dt (eps/C_r) grad p / rho_bar;  x += dt v / eps.
// Velocities are Darcy velocities v_bar = eps v_f; particles move with v_f (DESIGN.md s. 4).
// With solids, `fluid.interaction.momentum: conservative` replaces Eq. 6's weights so that fluid
// plus solids conserve momentum (docs/coupling.md).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/common/cell_grid.hpp"
#include "cosim/common/term_times.hpp"
#include "cosim/isph/fluid_particles.hpp"
#include "cosim/isph/kernel.hpp"
#include "cosim/isph/neighbour_list.hpp"
#include "cosim/isph/neighbour_search.hpp"
#include "cosim/isph/particle_shifting.hpp"
#include "cosim/isph/porous_zones.hpp"
#include "cosim/isph/pressure_poisson_solver.hpp"
#include "cosim/isph/solid_interaction.hpp"
#include "cosim/isph/wall_faces.hpp"
#include "cosim/isph/wall_force_tracker.hpp"

namespace cosim::io {
class StateWriter;
class StateReader;
}  // namespace cosim::io

namespace cosim::isph {

// A state the solver refuses to continue from; the message names particle, quantity and step.
class IsphError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Akbari's resistance coefficients (Eqs. 9-10) and the form they enter the momentum balance in.
struct PorousResistance {
  double alpha_c = 200.0;
  double beta_c = 1.1;
  enum class Form {
    // Eq. 6 as printed, whose steady balance is grad p - rho g = -eps rho (a + b|v|) v.
    eq6,
    // The steady balance of the volume-averaged (VARANS) equations of Liu et al. (1999), in
    // which alpha_c = 200 and beta_c = 1.1 were calibrated, grad p - rho g = -rho (a + b|v|) v:
    // Eq. 6's resistance divided by eps; its inertia stays Eq. 6's (docs/fluid.md).
    volume_averaged,
    // The VARANS momentum equation itself, (C_r / eps) dv/dt = -grad p / rho + g + ... - (a +
    // b|v|) v: Eq. 6 with its pressure, gravity and drag-reaction terms times eps. The same
    // steady balance as volume_averaged, with eps times the inertia against those forces.
    varans,
  };
  Form form = Form::eq6;
  // Eq. 6's resistance over eps (volume_averaged); varans keeps Eq. 6's.
  bool resistance_over_eps() const { return form == Form::volume_averaged; }
  // What multiplies Eq. 6's pressure, gravity and drag-reaction terms at porosity eps.
  double driving_weight(double eps) const { return form == Form::varans ? eps : 1.0; }
};

// A solid box inside the tank, fixed (a hopper's plate, a pedestal) or moving at a constant
// velocity from start_time (the gate).
template <int D>
struct BoxWall {
  Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();  // m, at t = 0
  Vec<D> velocity = Vec<D>::Zero();                 // m/s
  double start_time = 0.0;                          // s
  bool moving() const { return velocity != Vec<D>::Zero(); }
};

template <int D>
struct IsphSettings {
  Vec<D> gravity = Vec<D>::Zero();
  double density = 1000.0;            // rho_f, kg/m^3
  double viscosity = 1e-6;            // nu_w, m^2/s
  bool viscous = true;                // the viscous term is a named effect
  std::optional<double> smagorinsky;  // sub-particle-scale turbulence constant C_s
  KernelType kernel = KernelType::WendlandC2;
  double spacing = 0.0;          // dx, m
  double smoothing_ratio = 1.3;  // h / dx
  // true: each particle's h follows its volume, h_i = h (V_i / V_lattice)^(1/D) within [h, 2 h],
  // pairs use the mean; false: one h for all.
  bool adaptive_smoothing = false;
  double relaxation = 0.5;  // alpha of Eq. 20, per step of the flow's own time scale
  // true: a step dt shorter than the flow's own step (flow_step) uses alpha dt / flow_step, so
  // the relaxation acts at one rate whatever the step, and its velocity kick alpha delta h / dt
  // does not grow as the step shrinks; false: alpha at every step.
  bool relaxation_per_flow_step = true;
  // s; > 0 replaces alpha by dt / relaxation_time at every step (at most 1).
  double relaxation_time = 0.0;
  double free_surface_threshold = 0.97;  // <rho_bar> / rho0_bar below this: p = 0
  double cfl = 0.25;
  ShiftingSettings shifting;
  bool corrected_gradient = false;  // true: renormalized difference gradient instead of Eq. 14
  // true: the walls' pressure follows from the fluid (a Neumann condition dp/dn = rho0 g.n in the
  // fluid's PPE rows, boundary pressures extrapolated afterwards) instead of wall particles
  // being PPE unknowns.
  bool extrapolated_wall_pressure = false;
  // true: free-surface particles carry rho0 |g| dx / 2, the weight of the half spacing of water
  // above their centre, instead of p = 0.
  bool half_layer_surface_pressure = false;
  PpeSolverType solver = PpeSolverType::CgIncompleteCholesky;
  double solver_tolerance = 1e-8;
  int solver_max_iterations = 2000;
  bool solver_reuses_hierarchy = true;      // cg_amg: multigrid hierarchy kept over steps
  std::vector<PorousZone<D>> porous_zones;  // none: clear fluid, porosity code not run
  PorousResistance resistance;
  int porosity_smoothing = 1;      // kernel-smoothing passes of the zone porosity
  double porous_face_width = 0.0;  // m: the ramp of a zone's porosity across a face (ZonePorosity)
  // The overlap model's fluid-solid interaction; none: the fluid ignores solids (and refuses
  // them).
  std::optional<InteractionSettings> interaction;
  double lattice_volume = 0.0;  // m^3 (m^2 in 2D): volume per fluid particle of the initial lattice
  Vec<D> tank_lo = Vec<D>::Zero(), tank_hi = Vec<D>::Zero();  // the fluid domain (tank walls)
  bool gate = false;  // the first box wall is the scene's gate, the scene's boxes follow
  // m/s: a faster fluid particle is a blow-up (a splash particle shot out by the relaxation);
  // the run stops rather than shrink its step towards zero. Infinite: no bound.
  double max_speed = std::numeric_limits<double>::infinity();
  Vec<D> domain_lo = Vec<D>::Zero(),
         domain_hi = Vec<D>::Zero();  // a fluid particle outside stops the run
  // What the setup did that the scene did not say (a region filled short), for the log.
  std::vector<std::string> setup_notes;
};

struct IsphStepStats {
  int ppe_iterations = 0;
  double ppe_residual = 0.0;
  std::size_t unknowns = 0;
  std::size_t surface_particles = 0;
  double density_error_mean = 0.0;  // over interior fluid particles, (<rho> - rho0) / rho0
  double density_error_max = 0.0;
  double max_speed = 0.0;  // m/s, interstitial
  // N (N/m in 2D): the force of the fluid on the walls over the last step, all of them and the
  // moving ones (the gate): minus the pressure and viscous terms the fluid particles got from
  // wall and dummy particles, and the momentum the keep-out took from particles at a wall.
  // Components beyond the dimension stay 0.
  std::array<double, 3> wall_force{};
  std::array<double, 3> moving_wall_force{};
};

struct IsphPhaseSeconds {
  double neighbours = 0.0;
  double assembly = 0.0;
  double solve = 0.0;
  double other = 0.0;
};

struct RelaxationResult {
  int iterations = 0;
  double density_error = 0.0;       // largest |<rho> - eps rho| / (eps rho) inside at the end
  double mean_density_error = 0.0;  // its mean (signed)
};

template <int D>
class IsphSolver {
 public:
  IsphSolver(IsphSettings<D> settings, FluidParticles<D> particles, std::vector<BoxWall<D>> walls);

  // Largest stable step for the current state (s): CFL, viscous and body-force limits.
  double stable_dt() const;
  // The flow's own step (s) at a largest speed max_speed: the CFL and body-force limits, those
  // of the stable step that follow from the flow alone (0 when neither applies).
  double flow_step(double max_speed) const;
  void step(double dt);  // throws IsphError / PpeError

  const FluidParticles<D>& particles() const { return p_; }
  const IsphSettings<D>& settings() const { return s_; }
  const Kernel<D>& kernel() const { return kernel_; }
  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  const IsphStepStats& last_stats() const { return stats_; }
  const IsphPhaseSeconds& phase_seconds() const { return seconds_; }
  // Calls and wall time of each optional physical term (absent: never evaluated).
  const TermTimes& term_times() const { return terms_; }
  std::vector<std::string> active_terms() const;

  // The solids at the start of the next step (porosity, drag and buoyancy are computed from
  // them).
  void set_solids(SolidSample<D> solids);
  // Moves the fluid particles (solids held) until the interior kernel density is within
  // `tolerance` of eps rho everywhere and within a tenth of it on average, or for
  // `max_iterations`: the start of a scene whose lattice was thinned by the solids.
  RelaxationResult relax_initial_state(int max_iterations, double tolerance);
  // The same with the scene's `fluid.interaction.initial_relaxation_*` (a coupled scene).
  RelaxationResult relax_initial_state();
  // Fluid force on each solid at the current state (the Init reply of the parallel scheme).
  const SolidExchange<D>& refresh_exchange();
  // Force on each solid from the last step, in the order of the solids given, and the reaction
  // that was applied to each fluid particle (N, per unit depth in 2D).
  const SolidExchange<D>& exchange() const { return exchange_; }
  const std::vector<Vec<D>>& reaction_on_fluid() const { return reaction_; }
  bool couples_solids() const { return interaction_.has_value(); }
  // The walls whose force the fluid reports one by one from the next step on (force probes on
  // a tank face or a box); the force on all walls and on the moving ones is reported anyway.
  void track_forces_on(std::vector<WallTarget> walls);
  // N (N/m in 2D): the fluid's force on each tracked wall over the last step, in their order.
  const std::vector<Vec<D>>& tracked_wall_forces() const { return tracker_.forces(); }
  const std::vector<WallTarget>& tracked_walls() const { return tracker_.targets(); }

  void write_state(io::StateWriter& file) const;
  // The next pressure solve starts without what the last ones kept (cg_amg's multigrid
  // hierarchy): at a checkpoint, so that a run resumed from it repeats the uninterrupted one
  // bitwise.
  void forget_preconditioner() { ppe_.forget_preconditioner(); }
  void read_state(const io::StateReader& file);

 private:
  // Every kSortInterval steps, so that the PPE keeps its multigrid hierarchy in between.
  static constexpr std::uint64_t kSortInterval = 50;
  void sort_fluid_by_cell();
  void reorder_fluid(const std::vector<int>& order);  // FluidParticles::permute_fluid's order
  // Puts the fluid in the order of a checkpoint's ids, a permutation of the scene's.
  void take_order_of(const std::vector<std::uint64_t>& ids, const std::string& path);
  void find_neighbours();
  void update_porosity();
  void update_exchange();
  void smooth(std::vector<double>& value) const;  // one kernel-smoothing pass
  double self_weight(std::size_t i) const;        // W_ii: particle i's own kernel weight
  bool solids_present() const { return interaction_ && interaction_->solids().size() > 0; }
  bool porous() const { return !s_.porous_zones.empty() || solids_present(); }
  void update_density_and_surface();
  // The smallest eigenvalue of particle i's kernel moment matrix: 1 where its kernel is filled,
  // about 1/2 at a flat free surface.
  double smallest_moment_eigenvalue(std::size_t i) const;
  void predict(double dt);
  void solve_pressure(double dt);
  void release_enclosed_groups();
  void extrapolate_boundary_pressure();  // wall_pressure: extrapolated
  // Kernel-weighted average over particle i's fluid neighbours of value(j, slot); none without
  // fluid neighbours.
  template <typename Value>
  std::optional<double> fluid_average(std::size_t i, Value&& value) const;
  // Whether particle i belongs to the PPE (as an unknown or as a Dirichlet value).
  bool in_pressure_system(std::size_t i) const;
  double surface_dirichlet_pressure() const;   // Pa
  double coefficient_cr(std::size_t i) const;  // C_r(eps_i), 1 outside porous media
  // What multiplies Eq. 6's pressure term, and its gravity and reaction terms, at particle i.
  double pressure_weight(std::size_t i) const;
  double body_weight(std::size_t i) const;
  bool conservative_exchange() const {
    return interaction_ && interaction_->settings().momentum == MomentumExchange::Conservative;
  }
  // A NOTE or WARNING when a solid is wider than the fluid's spacing; empty otherwise.
  std::string unresolved_coupling_note() const;
  void correct(double dt);
  void keep_out_of_walls(double dt);  // dt: the step just taken
  void check_state() const;
  std::string state_failure(std::size_t i) const;  // why particle i fails check_state
  const PorousZone<D>& nearest_zone(const Vec<D>& x) const;
  Vec<D> wall_velocity(int wall) const;
  // Whether boundary particle j belongs to a moving box (the gate): the force on the moving
  // walls counts only those.
  bool on_moving_wall(std::size_t j) const {
    return p_.moving_wall[j] >= 0 && walls_[static_cast<std::size_t>(p_.moving_wall[j])].moving();
  }
  bool walls_move() const;

  IsphSettings<D> s_;
  FluidParticles<D> p_;
  std::vector<BoxWall<D>> walls_;
  Kernel<D> kernel_;
  ParticleShifting<D> shifting_;
  CellGrid<D> grid_;
  NeighbourSearch<D> search_;
  PressurePoissonSolver ppe_;
  ZonePorosity<D> zones_;  // the porous zones' porosity at a point
  std::optional<SolidInteraction<D>> interaction_;
  SolidExchange<D> exchange_;
  std::vector<Vec<D>> reaction_;       // N per fluid particle (per unit depth in 2D)
  std::vector<double> porosity_rate_;  // d eps / dt at each particle's position (1/s); from solids
  NeighbourList<D> nbrs_;              // rebuilt every step
  std::vector<Vec<D>> predicted_;      // v*
  std::vector<Vec<D>> shift_;          // particle shifting of this step
  const std::vector<double> no_smoothing_;
  std::vector<Vec<D>> start_position_;  // fluid positions at the start of the step (boxes only)
  std::vector<double> eddy_viscosity_;
  std::vector<double> kernel_density_;  // density that sets each particle's volume in the sums
  std::vector<double> smoothing_;       // m, h of each particle (adaptive_smoothing)
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  IsphStepStats stats_;
  IsphPhaseSeconds seconds_;
  TermTimes terms_;
  std::vector<int> ppe_columns_;  // scratch of solve_pressure: the PPE rows before compaction
  std::vector<double> ppe_values_;
  std::vector<Vec<D>> viscous_rate_;  // scratch of predict: the viscous term per particle
  // N per fluid particle over the step: what the walls (all, and the moving ones) gave it.
  std::vector<Vec<D>> from_walls_, from_moving_walls_;
  std::vector<WallFace<D>> faces_;       // the wetted wall faces (corrected gradient)
  WallForceTracker<D> tracker_;          // the walls force probes name one by one
  std::vector<double> boundary_weight_;  // kernel weight of the fluid that reaches each particle
  std::size_t lattice_neighbours_ = 0;   // a full lattice's neighbours of a particle
  void sum_wall_forces();
};

}  // namespace cosim::isph
