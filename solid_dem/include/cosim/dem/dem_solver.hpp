// Soft-sphere DEM: contacts between particles and with walls, gravity, buoyancy and an
// external (fluid) force, integrated with velocity Verlet or symplectic Euler. Only the
// effects that the settings name are computed.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/common/cell_grid.hpp"
#include "cosim/common/term_times.hpp"
#include "cosim/dem/contact_history.hpp"
#include "cosim/dem/contact_law.hpp"
#include "cosim/dem/particle_store.hpp"
#include "cosim/dem/walls.hpp"

namespace cosim::io {
class StateWriter;
class StateReader;
}  // namespace cosim::io

namespace cosim::dem {

// A state the solver refuses to continue from; the message names particle, quantity, step.
class DemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Integrator { VelocityVerlet, SymplecticEuler };

// Archimedes buoyancy of Eq. 26 for a still fluid with a flat free surface: the immersed part
// of each sphere (a spherical cap near the surface) displaces fluid of `fluid_density`.
struct StillWaterBuoyancy {
  double fluid_density = 1000.0;  // kg/m^3
  double surface_height = 0.0;    // m, along -gravity
};

template <int D>
struct DemSettings {
  Vec<D> gravity = Vec<D>::Zero();
  std::optional<ContactLaw> contact;  // none: particles pass through each other and the walls
  bool rotation = true;
  Integrator integrator = Integrator::VelocityVerlet;
  double steps_per_contact = 20.0;  // dt <= t_c / steps_per_contact
  std::optional<StillWaterBuoyancy> buoyancy;
};

struct PhaseSeconds {
  double neighbours = 0.0;
  double contacts = 0.0;
  double integration = 0.0;
};

struct ContactSummary {
  std::size_t particle_contacts = 0;  // pairs
  std::size_t wall_contacts = 0;
  double max_overlap_ratio = 0.0;  // overlap / smaller diameter
};

struct EnergySummary {
  double kinetic = 0.0;     // J, translation
  double rotational = 0.0;  // J
  double potential = 0.0;   // J, gravity, relative to the origin
  double elastic = 0.0;     // J, normal and tangential springs
  double total() const { return kinetic + rotational + potential + elastic; }
};

template <int D>
class DemSolver {
 public:
  DemSolver(DemSettings<D> settings, ParticleStore<D> particles, WallSet<D> walls);

  // Largest stable step (s): t_c / steps_per_contact for the lightest contact; +inf without
  // contacts.
  double stable_dt() const;
  double contact_time() const;

  // Advances by dt in `substeps` equal steps with the external forces held. Throws DemError for
  // a step above the stability limit or a non-finite value.
  void advance(double dt, unsigned substeps);

  ParticleStore<D>& particles() { return p_; }
  const ParticleStore<D>& particles() const { return p_; }
  const WallSet<D>& walls() const { return walls_; }
  const DemSettings<D>& settings() const { return settings_; }
  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  const PhaseSeconds& phase_seconds() const { return seconds_; }
  ContactSummary contact_summary() const;
  EnergySummary energy() const;
  // N: the force of the particles on all walls, and on the moving ones (the gate), averaged
  // over the force evaluations of the last advance (one per substep).
  const Vec<D>& wall_force() const { return wall_force_; }
  const Vec<D>& moving_wall_force() const { return moving_wall_force_; }
  // From the next advance on, also the force on each wall on its own (force probes that name
  // one): force_on_wall(k) for the walls in the order of walls(): the planes, then the boxes.
  void track_each_wall() { track_each_wall_ = true; }
  Vec<D> force_on_wall(std::size_t k) const {
    return k < each_wall_force_.size() ? each_wall_force_[k] : Vec<D>::Zero();
  }
  std::vector<std::string> active_terms() const;
  // Evaluations of each physical term (contacts, particles or wall checks it was computed
  // for): a term the settings leave out stays at zero.
  const TermTimes& term_evaluations() const { return terms_; }
  // The terms the settings switch on, by their names in term_evaluations().
  std::vector<std::string> enabled_terms() const;
  // What the contacts particle i holds remember (pairs with higher-index partners, then walls):
  // tangential springs and last normal forces.
  std::vector<HistoryEntry<D>> springs_of(std::size_t i) const;

  void write_state(io::StateWriter& file) const;
  void read_state(const io::StateReader& file);

 private:
  void compute_forces(double h);
  void update_neighbour_list(double onset_skin);
  // Returns whether every position, velocity and spin is finite (checked in the same pass).
  bool kick(double h);
  // Velocity Verlet's first half in one pass: kick by h/2, drift by h, and predict the
  // end-of-step velocities for the dissipative forces.
  void kick_drift_predict(double h);
  void drift(double h);
  // Throws naming the first particle with a non-finite position, velocity or spin.
  void report_non_finite() const;
  // Calls pair(i, j, overlap) for touching pairs (i < j) and wall(i, overlap) for wall contacts.
  template <typename PairVisit, typename WallVisit>
  void for_each_overlap(PairVisit&& pair, WallVisit&& wall) const;

  DemSettings<D> settings_;
  ParticleStore<D> p_;
  WallSet<D> walls_;
  CellGrid<D> grid_;
  std::vector<std::size_t> list_start_, list_;  // Verlet half list (CSR): partners j > i
  // The pairs in which a particle is the partner j, grouped by j (CSR, in increasing order of
  // the owner, reverse_owner_), and for each list slot its place there. A pair whose partner
  // belongs to a later thread's block leaves both sides at that place.
  std::vector<std::size_t> reverse_start_, slot_reverse_, reverse_owner_;
  std::vector<std::size_t> cross_start_;  // per particle: its first slot in a later block
  // Per block: the owners with pairs into later blocks and the running count of those pairs;
  // per thread: the owners whose such pairs it evaluates (scratch: which thread evaluates a
  // pair changes no sum's order).
  std::vector<std::vector<std::size_t>> cross_owners_, cross_pairs_before_, cross_share_;
  // Particle index where each thread's block starts (and n), moved each step towards equal
  // times of the blocks (block_seconds_, s): a scratch that does not change any result.
  std::vector<std::size_t> block_bounds_;
  std::vector<double> block_seconds_;
  std::vector<Vec<D>> pair_force_;          // per reverse place: force on the owner
  std::vector<Spin<D>> pair_torque_i_;      // per reverse place: torque on the owner
  std::vector<Spin<D>> pair_torque_j_;      // per reverse place: torque on the partner
  std::vector<std::uint8_t> pair_active_;   // per reverse place: in contact this step
  std::vector<double> pair_root_mass_;      // per slot: sqrt(reduced mass), kg^0.5
  std::vector<std::uint64_t> near_planes_;  // per particle: bit w = plane w near
  std::vector<Vec<D>> list_reference_;      // positions when it was built
  double list_skin_ = 0.0;
  ContactHistory<D> history_;
  std::vector<double> inverse_mass_, inverse_inertia_;  // 1/kg, 1/(kg m^2): masses are fixed
  std::vector<std::size_t> kinematic_;  // fixed particles with a velocity: checked against the tank
  std::vector<Vec<D>> predicted_velocity_;  // scratch of compute_forces
  std::vector<Spin<D>> predicted_spin_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  bool forces_valid_ = false;
  double max_radius_ = 0.0;
  PhaseSeconds seconds_;
  TermTimes terms_;
  // Per thread (padded: each thread writes only its own), the walls' force on its particles in
  // the last force evaluation, summed in thread order afterwards: the same sum on every run.
  struct alignas(64) WallPush {
    Vec<D> all = Vec<D>::Zero(), moving = Vec<D>::Zero();
    std::vector<Vec<D>> each;  // per wall, when tracked
  };
  std::vector<WallPush> wall_push_;
  Vec<D> wall_force_ = Vec<D>::Zero(), moving_wall_force_ = Vec<D>::Zero();
  Vec<D> wall_force_sum_ = Vec<D>::Zero(), moving_wall_force_sum_ = Vec<D>::Zero();
  bool track_each_wall_ = false;
  std::vector<Vec<D>> each_wall_force_, each_wall_force_sum_;
  unsigned force_evaluations_ = 0;  // in this advance
};

}  // namespace cosim::dem
