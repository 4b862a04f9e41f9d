// The fluid's force on single walls, for the force probes that name one (a face of the tank, a
// box): which boundary particles belong to each tracked wall, and per fluid particle what each
// of them gave it over the step. The step adds to it where it adds to the force on all walls
// (the viscous and pressure terms from wall particles, the keep-out's push, the pressure over
// the wall faces); with no wall tracked it holds nothing and the step skips it.
#pragma once

#include <cstddef>
#include <vector>

#include "cosim/isph/fluid_particles.hpp"

namespace cosim::isph {

// A wall as a force probe names it: a box (its index among the gate, first when there is one,
// and the scene's boxes) or a face of the tank (2 axis + 1 for the face at the tank's max).
struct WallTarget {
  enum class Kind { Box, TankFace };
  Kind kind = Kind::Box;
  int index = 0;
  bool operator==(const WallTarget&) const = default;
};

template <int D>
class WallForceTracker {
 public:
  WallForceTracker() = default;
  // p: the store after setup (its boundary particles keep their indices); a boundary particle
  // outside the tank on several axes (a corner) counts to the face of its first such axis.
  WallForceTracker(std::vector<WallTarget> targets, const FluidParticles<D>& p,
                   const Vec<D>& tank_lo, const Vec<D>& tank_hi)
      : targets_(std::move(targets)), slot_(p.size(), -1) {
    for (std::size_t j = p.fluid_count; j < p.size(); ++j) {
      WallTarget wall;
      if (p.moving_wall[j] >= 0) {
        wall = {WallTarget::Kind::Box, p.moving_wall[j]};
      } else {
        for (int a = D - 1; a >= 0; --a) {  // the first axis wins
          if (p.position[j](a) < tank_lo(a)) wall = {WallTarget::Kind::TankFace, 2 * a};
          if (p.position[j](a) > tank_hi(a)) wall = {WallTarget::Kind::TankFace, 2 * a + 1};
        }
      }
      slot_[j] = slot_of(wall);
    }
  }

  bool active() const { return !targets_.empty(); }
  std::size_t count() const { return targets_.size(); }
  // The slot of a wall among the tracked ones, -1 when it is not tracked.
  int slot_of(const WallTarget& wall) const {
    for (std::size_t s = 0; s < targets_.size(); ++s)
      if (targets_[s] == wall) return static_cast<int>(s);
    return -1;
  }
  // Boundary particle j's wall's slot (-1 for a fluid particle or an untracked wall).
  int slot_of_particle(std::size_t j) const { return slot_.empty() ? -1 : slot_[j]; }

  // Forgets the last step's shares (fluid_count: the fluid particles of this step).
  void start_step(std::size_t fluid_count) {
    given_.assign(fluid_count * targets_.size(), Vec<D>::Zero());
  }
  // N: what the wall in `slot` gave fluid particle i over the step (written by i's thread).
  Vec<D>& given(std::size_t i, int slot) {
    return given_[i * targets_.size() + static_cast<std::size_t>(slot)];
  }
  // The force on each tracked wall: minus what it gave the fluid, plus `extra` (the pressure
  // over its faces), summed in particle order.
  void finish(const std::vector<Vec<D>>& extra) {
    force_ = extra;
    const std::size_t n = targets_.size();
    for (std::size_t k = 0; k < given_.size(); ++k) force_[k % n] -= given_[k];
  }
  // N (N/m in 2D) per tracked wall over the last step.
  const std::vector<Vec<D>>& forces() const { return force_; }
  const std::vector<WallTarget>& targets() const { return targets_; }

 private:
  std::vector<WallTarget> targets_;
  std::vector<int> slot_;  // per particle
  std::vector<Vec<D>> given_, force_;
};

}  // namespace cosim::isph
