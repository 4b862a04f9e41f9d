#include "cosim/dem/dem_solver.hpp"

#include <omp.h>
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "cosim/common/hdf5_io.hpp"

namespace cosim::dem {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Volume of the part of a sphere of radius r below a level that lies `depth` above the sphere's
// lowest point (a spherical cap), m^3.
double immersed_volume(double r, double depth) {
  const double h = std::clamp(depth, 0.0, 2.0 * r);
  return M_PI * h * h * (3.0 * r - h) / 3.0;
}

// Force and torque on particle `i` of one contact, from the relative velocity of the contact
// points. A pair is evaluated once, by its owner; the partner gets exactly the negated force,
// so momentum is conserved to round-off.
template <int D>
struct ContactResult {
  Vec<D> force;         // on particle i
  Spin<D> torque;       // on particle i
  Vec<D> tangential;    // the tangential part of `force`, for the partner's torque
  Spin<D> rolling;      // the rolling-resistance part of `torque`
  double normal = 0.0;  // N, the normal force (positive: repulsive)
};

template <int D>
[[gnu::always_inline]] inline ContactResult<D> contact_force(
    const ContactLaw& law, const ContactLaw::Prepared& damping, bool rotation, const Vec<D>& n,
    double overlap, double root_mass, const Vec<D>& v_rel, double arm, const Spin<D>& w_rel,
    double rolling_radius, ContactMemory<D>* spring, double h, double verlet_step,
    double previous_normal) {
  const double v_n = v_rel.dot(n);
  double f_n = 0.0;
  if (verlet_step > 0.0) {
    // Velocity Verlet applies the force evaluated at t over [t - h/2, t + h/2]. A contact that
    // begins or ends inside that interval acts only on part of it, with the dashpot at full
    // strength from the first touch. Integrate the spring-dashpot force over the part in
    // contact, the overlap moving at its current rate, and apply the mean: in deep contact this
    // is exactly k delta - eta v_n; at onset and separation it removes the error that makes e
    // depend on the phase of the first touch (4 % for e = 0.1 at 100 steps per contact).
    const double rate = -v_n;  // d(overlap)/dt
    const double half = 0.5 * verlet_step;
    const double eta = damping.normal_factor * root_mass;
    if (overlap >= std::abs(rate) * half) {  // in contact over the whole interval
      f_n = law.normal_stiffness * overlap + eta * rate;
    } else {
      // The rate is velocity Verlet's velocity at the evaluation, v(t - h/2) + h/2 F(t) / m:
      // implicit in this pair's own force, which starts or stops inside the step. The
      // predicted velocity holds the pair's previous force instead; swap it for the new one by
      // a fixed point (it contracts by about (omega h)^2 / 4 per pass). With the predicted rate
      // left as it is, an elastic gas gains 7e-8 of its energy per step at 20 steps per contact
      // (docs/validation.md); with it, no drift is measurable.
      const double reduced_mass = root_mass * root_mass;
      double implicit_rate = rate;
      for (int pass = 0; pass < 3; ++pass) {
        double a = -half, b = half;
        if (implicit_rate > 0.0) {
          a = std::max(a, -overlap / implicit_rate);
        } else if (implicit_rate < 0.0) {
          b = std::min(b, -overlap / implicit_rate);
        } else if (overlap <= 0.0) {
          b = a;
        }
        f_n = 0.0;
        if (b > a) {
          const double spring =
              law.normal_stiffness * (overlap * (b - a) + implicit_rate * 0.5 * (b * b - a * a));
          f_n = (spring + eta * implicit_rate * (b - a)) / verlet_step;
        }
        if (pass < 2) implicit_rate = rate + half * (previous_normal - f_n) / reduced_mass;
      }
      if (f_n == 0.0) return {Vec<D>::Zero(), Spin<D>::Zero(), Vec<D>::Zero(), Spin<D>::Zero()};
    }
  } else {
    if (overlap <= 0.0) return {Vec<D>::Zero(), Spin<D>::Zero(), Vec<D>::Zero(), Spin<D>::Zero()};
    // Eq. 30 with the signed normal velocity (the paper's |v_n| would push on approach too).
    f_n = law.normal_stiffness * overlap - damping.normal_factor * root_mass * v_n;
  }
  ContactResult<D> r{f_n * n, Spin<D>::Zero(), Vec<D>::Zero(), Spin<D>::Zero(), f_n};
  if (spring != nullptr) {
    const Vec<D> v_t = v_rel - v_n * n;
    Vec<D>& xi = spring->xi;
    // Keep the spring in the current tangent plane, with its length.
    const double length2 = xi.squaredNorm();
    if (length2 > 0.0) {
      xi -= xi.dot(n) * n;
      const double projected2 = xi.squaredNorm();
      if (projected2 > 0.0) xi *= std::sqrt(length2 / projected2);
    }
    xi += v_t * h;
    // Eq. 31 corrected: tangential stiffness and displacement, capped by Coulomb.
    const double eta_t = damping.tangential_factor * root_mass;
    Vec<D> f_t = -law.tangential_stiffness * xi - eta_t * v_t;
    const double limit = law.friction * std::abs(f_n);
    const double magnitude2 = f_t.squaredNorm();
    if (magnitude2 > limit * limit) {
      f_t *= limit / std::sqrt(magnitude2);
      xi = -(f_t + eta_t * v_t) / law.tangential_stiffness;
    }
    r.force += f_t;
    r.tangential = f_t;
    if (rotation) r.torque = moment<D>(-arm * n, f_t);  // Eq. 33
  }
  if (rotation && law.rolling_friction > 0.0) {
    const double spin = w_rel.norm();
    if (spin > 0.0) {
      r.rolling = -(law.rolling_friction * rolling_radius * std::abs(f_n) / spin) * w_rel;
      r.torque += r.rolling;
    }
  }
  return r;
}

}  // namespace

template <int D>
DemSolver<D>::DemSolver(DemSettings<D> settings, ParticleStore<D> particles, WallSet<D> walls)
    : settings_(std::move(settings)), p_(std::move(particles)), walls_(std::move(walls)) {
  if (walls_.planes.size() > 64) {
    throw DemError("the scene has " + std::to_string(walls_.planes.size()) +
                   " plane walls; the DEM supports at most 64 (a closed 3D tank has 6)");
  }
  history_.set_wall_count(p_.size(), walls_.size());
  inverse_mass_.resize(p_.size());
  inverse_inertia_.resize(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const bool fixed = p_.fixed[i] != 0;
    inverse_mass_[i] = fixed ? 0.0 : 1.0 / p_.mass[i];
    inverse_inertia_[i] = fixed ? 0.0 : 1.0 / p_.inertia[i];
    // A fixed particle keeps its velocity (inverse mass 0) and does not spin.
    if (fixed) p_.angular_velocity[i].setZero();
    if (fixed && p_.velocity[i] != Vec<D>::Zero()) kinematic_.push_back(i);
  }
  for (double r : p_.radius) max_radius_ = std::max(max_radius_, r);
}

template <int D>
double DemSolver<D>::contact_time() const {
  // Fixed particles do not count: forces do not move them, and two of them never touch.
  double lightest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!p_.fixed[i]) lightest = std::min(lightest, p_.mass[i]);
  }
  if (!settings_.contact || !std::isfinite(lightest)) {
    return std::numeric_limits<double>::infinity();
  }
  // Two of the lightest particles have the smallest reduced mass, half of one (a wall contact
  // has the particle's own mass).
  return settings_.contact->contact_time(0.5 * lightest);
}

template <int D>
double DemSolver<D>::stable_dt() const {
  return contact_time() / settings_.steps_per_contact;
}

template <int D>
std::vector<std::string> DemSolver<D>::active_terms() const {
  std::vector<std::string> terms{"gravity", "external force (coupling)"};
  if (settings_.contact) {
    terms.push_back("normal spring-dashpot contacts (e = " +
                    std::to_string(settings_.contact->restitution) + ")");
    if (settings_.contact->friction > 0) terms.push_back("tangential spring with Coulomb slip");
    if (settings_.rotation && settings_.contact->rolling_friction > 0) {
      terms.push_back("rolling resistance");
    } else if (settings_.contact->rolling_friction > 0) {
      terms.push_back(
          "WARNING: solid.contact.rolling_friction is set but solid.rotation is false: rolling "
          "resistance acts on spins, so it is not computed");
    }
  }
  if (settings_.rotation) terms.push_back("rotation");
  if (settings_.buoyancy) terms.push_back("still-water buoyancy (Eq. 26)");
  if (walls_.any_moving()) terms.push_back("moving walls");
  return terms;
}

template <int D>
std::vector<std::string> DemSolver<D>::enabled_terms() const {
  std::vector<std::string> terms;
  const auto& law = settings_.contact;
  if (law) terms.push_back("normal_contact");
  if (law && law->friction > 0) terms.push_back("friction");
  if (law && settings_.rotation && law->rolling_friction > 0) terms.push_back("rolling_resistance");
  if (settings_.rotation) terms.push_back("rotation");
  if (settings_.buoyancy && settings_.gravity.norm() > 0) terms.push_back("buoyancy");
  if (law && walls_.any_moving()) terms.push_back("moving_walls");
  return terms;
}

template <int D>
void DemSolver<D>::compute_forces(double h) {
  auto t0 = Clock::now();
  const std::size_t n = p_.size();
  const bool contacts = settings_.contact.has_value();
  // Velocity Verlet also evaluates pairs that touch within half a step (see contact_force):
  // look that much further.
  double skin = 0.0;
  if (contacts && settings_.integrator == Integrator::VelocityVerlet && h > 0.0) {
    double v2_max = 0.0;  // squared: no root per particle
    const std::size_t count = p_.size();
#pragma omp parallel for schedule(static) reduction(max : v2_max)
    for (std::size_t i = 0; i < count; ++i) v2_max = std::max(v2_max, p_.velocity[i].squaredNorm());
    for (const auto& box : walls_.boxes) v2_max = std::max(v2_max, box.velocity.squaredNorm());
    skin = std::sqrt(v2_max) * h;
  }
  if (contacts) update_neighbour_list(skin);
  seconds_.neighbours += since(t0);
  t0 = Clock::now();

  // Dashpots and springs act on the velocity at the end of the step. Velocity Verlet only has
  // the half-step velocity here; the end-of-step velocity predicted with the previous
  // acceleration (by kick_drift_predict) makes the dissipative forces second-order accurate
  // (without it e = 0.1 comes out 3 % low).
  const bool predict = settings_.integrator == Integrator::VelocityVerlet && h > 0.0;
  const double verlet_h = predict ? h : 0.0;
  const auto& vel = predict ? predicted_velocity_ : p_.velocity;
  const auto& spin = predict ? predicted_spin_ : p_.angular_velocity;

  const Vec<D> g = settings_.gravity;
  const double g_norm = g.norm();
  const ContactLaw law = contacts ? *settings_.contact : ContactLaw{};
  const ContactLaw::Prepared damping = contacts ? law.prepared() : ContactLaw::Prepared{0.0, 0.0};
  const bool rotation = settings_.rotation;
  const double t = time_;

  // Every particle sums its contact forces in one order: the pairs in which it is the partner,
  // in increasing order of the owner, then its own pairs; then gravity (and buoyancy) plus that
  // sum, then its walls. So the result depends neither on the thread count nor on when the list
  // was built. Pass 1 evaluates each pair once, in its owner's (the lower index's) list slot,
  // which keeps the tangential spring. Each thread owns a contiguous block of particles. A pair
  // whose partner lies in a later block (the tail of the owner's sorted list) is evaluated
  // first, by whichever thread has it in its equal share of such pairs, and leaves both sides
  // at the partner's reverse place; after a barrier each thread starts its particles' sums from
  // those places, then goes through its owners in increasing order, adding each in-block pair's
  // partner side straight into the partner's sum (which by then holds the pairs of all lower
  // owners). One thread is one block with no such pairs. Pass 2 adds the body force and the
  // walls.
  const std::size_t pairs = list_.size();
  pair_force_.resize(pairs);
  pair_torque_i_.resize(pairs);
  pair_torque_j_.resize(pairs);
  pair_active_.resize(pairs);
  cross_start_.resize(n);
  const bool rolling = contacts && rotation && law.rolling_friction > 0.0;
  std::uint64_t normal_calls = 0, friction_calls = 0, rolling_calls = 0;
  if (!contacts) {
    for (std::size_t i = 0; i < n; ++i) {
      p_.force[i].setZero();
      p_.torque[i].setZero();
    }
  } else {
    // The blocks' borders move towards equal times (the lowest thread also evaluates the pairs
    // into later blocks); the result does not depend on where they lie.
    const auto threads = static_cast<std::size_t>(omp_get_max_threads());
    if (block_bounds_.size() != threads + 1 || block_bounds_.back() != n) {
      block_bounds_.resize(threads + 1);
      for (std::size_t b = 0; b <= threads; ++b) block_bounds_[b] = n * b / threads;
    }
    block_seconds_.assign(threads, 0.0);
    cross_owners_.resize(threads);
    cross_pairs_before_.resize(threads);
    cross_share_.resize(threads);
#pragma omp parallel reduction(+ : normal_calls, friction_calls, rolling_calls)
    {
      const auto start = Clock::now();
      const auto blocks = static_cast<std::size_t>(omp_get_num_threads());
      const auto block = static_cast<std::size_t>(omp_get_thread_num());
      const bool balanced = blocks == threads;
      const std::size_t lo = balanced ? block_bounds_[block] : n * block / blocks;
      const std::size_t hi = balanced ? block_bounds_[block + 1] : n * (block + 1) / blocks;
      auto& owners = cross_owners_[block];
      auto& before = cross_pairs_before_[block];
      owners.clear();
      before.assign(1, 0);
      for (std::size_t i = lo; i < hi; ++i) {
        cross_start_[i] = static_cast<std::size_t>(
            std::lower_bound(list_.begin() + static_cast<long>(list_start_[i]),
                             list_.begin() + static_cast<long>(list_start_[i + 1]), hi) -
            list_.begin());
        if (cross_start_[i] < list_start_[i + 1]) {
          owners.push_back(i);
          before.push_back(before.back() + list_start_[i + 1] - cross_start_[i]);
        }
      }
      // The pairs into later blocks lie along the blocks' borders, nearly all in the lower
      // blocks: every thread takes an equal share of them, so that none waits for the others
      // at the barrier. Their sides go to the reverse places whoever evaluates them.
      auto& my_owners = cross_share_[block];
      my_owners.clear();
      if (blocks > 1) {
#pragma omp barrier
        std::size_t total = 0;
        for (std::size_t b = 0; b < blocks; ++b) total += cross_pairs_before_[b].back();
        const std::size_t share_lo = total * block / blocks;
        const std::size_t share_hi = total * (block + 1) / blocks;
        std::size_t offset = 0;  // cross pairs of the lower blocks
        for (std::size_t b = 0; b < blocks && offset < share_hi; ++b) {
          const auto& count = cross_pairs_before_[b];
          for (std::size_t o = 0; o + 1 < count.size(); ++o) {
            const std::size_t first = offset + count[o];  // an owner goes where its first pair does
            if (first >= share_lo && first < share_hi) my_owners.push_back(cross_owners_[b][o]);
          }
          offset += count.back();
        }
      }
      for (int phase = 0; phase < 2; ++phase) {  // 0: pairs into later blocks, 1: the rest
        const bool cross = phase == 0;
        if (!cross) {
#pragma omp barrier
          for (std::size_t j = lo; j < hi; ++j) {
            Vec<D> f = Vec<D>::Zero();
            Spin<D> torque = Spin<D>::Zero();
            for (std::size_t place = reverse_start_[j];
                 place < reverse_start_[j + 1] && reverse_owner_[place] < lo; ++place) {
              if (!pair_active_[place]) continue;
              f -= pair_force_[place];
              torque += pair_torque_j_[place];
            }
            p_.force[j] = f;
            p_.torque[j] = torque;
          }
        }
        const std::size_t owner_count = cross ? my_owners.size() : hi - lo;
        for (std::size_t o = 0; o < owner_count; ++o) {
          const std::size_t i = cross ? my_owners[o] : lo + o;
          const Vec<D> xi_pos = p_.position[i];
          const double ri = p_.radius[i];
          Vec<D> own_force = Vec<D>::Zero();
          Spin<D> own_torque = Spin<D>::Zero();
          const std::size_t k_begin = cross ? cross_start_[i] : list_start_[i];
          const std::size_t k_end = cross ? list_start_[i + 1] : cross_start_[i];
          for (std::size_t k = k_begin; k < k_end; ++k) {
            const std::size_t j = list_[k];
            const Vec<D> d = xi_pos - p_.position[j];
            const double reach = ri + p_.radius[j];
            const double dist2 = d.squaredNorm();
            ContactMemory<D>& slot = history_.pair(k);
            const std::size_t back = slot_reverse_[k];
            if (cross) pair_active_[back] = 0;
            // Coincident centres have no normal direction (refused at setup).
            if (dist2 >= (reach + skin) * (reach + skin) || dist2 == 0.0) {
              slot.touching = false;
              slot.normal_force = 0.0;
              continue;
            }
            const double dist = std::sqrt(dist2);
            const Vec<D> nrm = d * (1.0 / dist);
            const double overlap = reach - dist;
            // The contact point is the middle of the overlap: the two lever arms add up to the
            // distance of the centres, so friction conserves angular momentum exactly.
            const double dent = std::max(0.0, overlap);
            const double arm_i = ri - 0.5 * dent, arm_j = p_.radius[j] - 0.5 * dent;
            Vec<D> v_rel = vel[i] - vel[j];
            Spin<D> w_rel = Spin<D>::Zero();
            if (rotation) {
              v_rel -= spin_cross<D>(arm_i * spin[i] + arm_j * spin[j], nrm);
              w_rel = spin[i] - spin[j];
            }
            ContactMemory<D>* spring = nullptr;
            if (overlap > 0.0 && law.friction > 0.0) {
              if (!slot.touching) slot = {Vec<D>::Zero(), true};
              spring = &slot;
            } else {
              slot.touching = false;
            }
            const auto r = contact_force<D>(
                law, damping, rotation, nrm, overlap, pair_root_mass_[k], v_rel, arm_i, w_rel,
                ri * p_.radius[j] / reach, spring, h, verlet_h, slot.normal_force);
            slot.normal_force = r.normal;
            ++normal_calls;
            if (spring != nullptr) ++friction_calls;
            if (rolling) ++rolling_calls;
            // The partner: the negated force, and the moment of the negated tangential force
            // about its own centre (lever arm_j along +n), with the opposite rolling torque.
            const Spin<D> torque_j =
                rotation ? Spin<D>(moment<D>(arm_j * nrm, -r.tangential) - r.rolling)
                         : Spin<D>::Zero();
            if (cross) {
              pair_force_[back] = r.force;
              pair_torque_i_[back] = r.torque;
              pair_torque_j_[back] = torque_j;
              pair_active_[back] = 1;
            } else {
              own_force += r.force;
              own_torque += r.torque;
              p_.force[j] -= r.force;
              p_.torque[j] += torque_j;
            }
          }
          if (cross) continue;
          for (std::size_t k = cross_start_[i]; k < list_start_[i + 1]; ++k) {
            const std::size_t back = slot_reverse_[k];
            if (!pair_active_[back]) continue;
            own_force += pair_force_[back];
            own_torque += pair_torque_i_[back];
          }
          p_.force[i] += own_force;
          p_.torque[i] += own_torque;
        }
      }
      if (balanced) block_seconds_[block] = since(start);
    }
    if (threads > 1) {
      const std::size_t step = std::max<std::size_t>(1, n / 1000);
      for (std::size_t b = 1; b < threads; ++b) {
        const double below = block_seconds_[b - 1], above = block_seconds_[b];
        if (below > 1.02 * above && block_bounds_[b] > block_bounds_[b - 1] + step) {
          block_bounds_[b] -= step;
        } else if (above > 1.02 * below && block_bounds_[b] + step < block_bounds_[b + 1]) {
          block_bounds_[b] += step;
        }
      }
    }
  }

  const bool buoyancy = settings_.buoyancy && g_norm > 0.0;
  std::uint64_t buoyancy_calls = 0, moving_wall_calls = 0;
  const std::size_t wall_count = walls_.planes.size() + walls_.boxes.size();
  wall_push_.assign(static_cast<std::size_t>(omp_get_max_threads()), WallPush{});
  if (track_each_wall_)
    for (auto& push : wall_push_) push.each.assign(wall_count, Vec<D>::Zero());
#pragma omp parallel for schedule(static) reduction(+ : normal_calls, friction_calls, rolling_calls, \
                                                        buoyancy_calls, moving_wall_calls)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> contact_force_sum = p_.force[i];
    Spin<D> torque = p_.torque[i];
    Vec<D> f = p_.mass[i] * g;
    if (buoyancy) {
      ++buoyancy_calls;
      const Vec<D> up = -g / g_norm;
      const double depth =
          settings_.buoyancy->surface_height - (p_.position[i].dot(up) - p_.radius[i]);
      f -= settings_.buoyancy->fluid_density * immersed_volume(p_.radius[i], depth) * g;
    }
    f += contact_force_sum;
    if (contacts) {
      const Vec<D> xi_pos = p_.position[i];
      const double ri = p_.radius[i];
      std::size_t wall_index = 0;
      bool moving_box = false;
      auto wall = [&](const WallContact<D>& c) {
        const double arm = ri - 0.5 * std::max(0.0, c.overlap);
        Vec<D> v_rel = vel[i] - c.wall_velocity;
        Spin<D> w_rel = Spin<D>::Zero();
        if (rotation) {
          v_rel -= spin_cross<D>(arm * spin[i], c.normal);
          w_rel = spin[i];
        }
        ContactMemory<D>& slot = history_.wall(i, wall_index);
        ContactMemory<D>* spring = nullptr;
        if (c.overlap > 0.0 && law.friction > 0.0) {
          if (!slot.touching) slot = {Vec<D>::Zero(), true};
          spring = &slot;
        } else {
          slot.touching = false;
        }
        const auto r =
            contact_force<D>(law, damping, rotation, c.normal, c.overlap, std::sqrt(p_.mass[i]),
                             v_rel, arm, w_rel, ri, spring, h, verlet_h, slot.normal_force);
        slot.normal_force = r.normal;
        ++normal_calls;
        if (spring != nullptr) ++friction_calls;
        if (rolling) ++rolling_calls;
        f += r.force;
        torque += r.torque;
        WallPush& push = wall_push_[static_cast<std::size_t>(omp_get_thread_num())];
        push.all -= r.force;
        if (moving_box) push.moving -= r.force;
        if (track_each_wall_) push.each[wall_index] -= r.force;
      };
      WallContact<D> c;
      // Only the planes that were near at the last list build can be within reach (none for a
      // fixed particle: forces do not move it, so a wall cannot push it).
      for (std::uint64_t near = near_planes_[i]; near != 0; near &= near - 1) {
        wall_index = static_cast<std::size_t>(std::countr_zero(near));
        if (walls_.planes[wall_index].touch(xi_pos, ri, c, skin)) {
          wall(c);
        } else {
          history_.wall(i, wall_index) = ContactMemory<D>{};
        }
      }
      wall_index = walls_.planes.size();
      const std::size_t boxes = p_.fixed[i] ? 0 : walls_.boxes.size();  // no wall pushes it
      for (std::size_t b = 0; b < boxes; ++b, ++wall_index) {
        const auto& box = walls_.boxes[b];
        moving_box = box.moving();
        if (moving_box) ++moving_wall_calls;
        if (box.touch(xi_pos, ri, t, c, skin)) {
          wall(c);
        } else {
          history_.wall(i, wall_index) = ContactMemory<D>{};
        }
      }
    }
    p_.force[i] = f;
    p_.torque[i] = torque;
  }
  terms_.count("normal_contact", normal_calls);
  terms_.count("friction", friction_calls);
  terms_.count("rolling_resistance", rolling_calls);
  terms_.count("buoyancy", buoyancy_calls);
  terms_.count("moving_walls", moving_wall_calls);
  if (track_each_wall_) each_wall_force_sum_.resize(wall_count, Vec<D>::Zero());
  for (const WallPush& push : wall_push_) {  // in thread order
    wall_force_sum_ += push.all;
    moving_wall_force_sum_ += push.moving;
    for (std::size_t k = 0; k < push.each.size(); ++k) each_wall_force_sum_[k] += push.each[k];
  }
  ++force_evaluations_;
  forces_valid_ = true;
  seconds_.contacts += since(t0);
}

template <int D>
void DemSolver<D>::update_neighbour_list(double onset_skin) {
  // Verlet list: every pair closer than the contact distance plus a skin, kept until some
  // particle has moved half the skin. Each particle lists its partners in index order, so the
  // force sums do not depend on when the list was built (restarts stay bitwise).
  const std::size_t n = p_.size();
  const double skin = std::max(0.3 * max_radius_, 2.0 * onset_skin);
  bool rebuild = list_start_.size() != n + 1 || skin > list_skin_;
  if (!rebuild) {
    const double limit2 = 0.25 * (list_skin_ - onset_skin) * (list_skin_ - onset_skin);
    int moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved)
    for (std::size_t i = 0; i < n; ++i) {
      moved |= (p_.position[i] - list_reference_[i]).squaredNorm() > limit2;
    }
    rebuild = moved != 0;
  }
  if (!rebuild) return;
  list_skin_ = skin;
  list_reference_ = p_.position;
  grid_.build(p_.position, 2.0 * max_radius_ + skin);
  std::vector<std::size_t> old_start, old_list;
  old_start.swap(list_start_);
  old_list.swap(list_);
  std::vector<std::vector<std::size_t>> partners(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    auto& mine = partners[i];
    grid_.for_each_near(p_.position[i], [&](int j) {
      const std::size_t other = static_cast<std::size_t>(j);
      if (other <= i) return;  // half list: each pair once, held by its lower index
      if (p_.fixed[i] && p_.fixed[other]) return;  // forces move neither
      const double reach = p_.radius[i] + p_.radius[other] + skin;
      if ((p_.position[i] - p_.position[other]).squaredNorm() < reach * reach)
        mine.push_back(other);
    });
    std::sort(mine.begin(), mine.end());
  }
  list_start_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) list_start_[i + 1] = list_start_[i] + partners[i].size();
  list_.resize(list_start_[n]);
  for (std::size_t i = 0; i < n; ++i)
    std::copy(partners[i].begin(), partners[i].end(),
              list_.begin() + static_cast<long>(list_start_[i]));
  history_.take_over({old_start, old_list}, {list_start_, list_});
  // The planes each particle may reach before the next build, as a bitmask. The springs of the
  // others are released: they cannot be touching.
  near_planes_.resize(n);
  const std::size_t planes = walls_.planes.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t near = 0;
    for (std::size_t w = 0; w < planes; ++w) {
      WallContact<D> c;
      if (!p_.fixed[i] && walls_.planes[w].touch(p_.position[i], p_.radius[i], c, skin)) {
        near |= std::uint64_t{1} << w;
      } else {
        history_.wall(i, w) = ContactMemory<D>{};
      }
    }
    near_planes_[i] = near;
  }
  // Square roots of the reduced masses, for the dashpots: fixed while the list lives.
  pair_root_mass_.resize(list_.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = list_start_[i]; k < list_start_[i + 1]; ++k) {
      // A fixed partner has infinite mass: the reduced mass is the other's.
      pair_root_mass_[k] = std::sqrt(1.0 / (inverse_mass_[i] + inverse_mass_[list_[k]]));
    }
  }
  // Reverse index: for each particle the slots of the pairs in which it is the higher index,
  // in increasing order of the lower one.
  reverse_start_.assign(n + 1, 0);
  for (const std::size_t j : list_) ++reverse_start_[j + 1];
  for (std::size_t i = 0; i < n; ++i) reverse_start_[i + 1] += reverse_start_[i];
  slot_reverse_.resize(list_.size());
  reverse_owner_.resize(list_.size());
  std::vector<std::size_t> fill(reverse_start_.begin(), reverse_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = list_start_[i]; k < list_start_[i + 1]; ++k) {
      const std::size_t place = fill[list_[k]]++;
      slot_reverse_[k] = place;
      reverse_owner_[place] = i;
    }
  }
}

template <int D>
bool DemSolver<D>::kick(double h) {
  const std::size_t n = p_.size();
  const bool rotation = settings_.rotation;
  int finite = 1;
#pragma omp parallel for schedule(static) reduction(& : finite)
  for (std::size_t i = 0; i < n; ++i) {
    p_.velocity[i] += (h * inverse_mass_[i]) * (p_.force[i] + p_.external_force[i]);
    if (rotation) p_.angular_velocity[i] += (h * inverse_inertia_[i]) * p_.torque[i];  // Eq. 27
    finite &= p_.position[i].allFinite() && p_.velocity[i].allFinite() &&
              p_.angular_velocity[i].allFinite();
  }
  if (rotation) terms_.count("rotation", n);
  return finite != 0;
}

template <int D>
void DemSolver<D>::kick_drift_predict(double h) {
  const std::size_t n = p_.size();
  const bool rotation = settings_.rotation;
  const double half = 0.5 * h;
  predicted_velocity_.resize(n);
  predicted_spin_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> dv = (half * inverse_mass_[i]) * (p_.force[i] + p_.external_force[i]);
    p_.velocity[i] += dv;
    predicted_velocity_[i] = p_.velocity[i] + dv;
    p_.position[i] += h * p_.velocity[i];
    if (rotation) {
      const Spin<D> dw = (half * inverse_inertia_[i]) * p_.torque[i];  // Eq. 27
      p_.angular_velocity[i] += dw;
      predicted_spin_[i] = p_.angular_velocity[i] + dw;
    } else {
      predicted_spin_[i] = p_.angular_velocity[i];
    }
  }
  if (rotation) terms_.count("rotation", n);
}

template <int D>
void DemSolver<D>::drift(double h) {
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) p_.position[i] += h * p_.velocity[i];
}

template <int D>
void DemSolver<D>::report_non_finite() const {
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const char* quantity = !p_.position[i].allFinite()           ? "position"
                           : !p_.velocity[i].allFinite()         ? "velocity"
                           : !p_.angular_velocity[i].allFinite() ? "angular velocity"
                                                                 : nullptr;
    if (quantity) {
      std::ostringstream text;
      text << "DEM particle id " << p_.id[i] << ": " << quantity << " is not finite at step "
           << steps_ << " (t = " << time_ << " s); likely cause: a step above the contact "
           << "stability limit, or a non-finite external force";
      throw DemError(text.str());
    }
  }
}

template <int D>
void DemSolver<D>::advance(double dt, unsigned substeps) {
  if (substeps == 0) substeps = 1;
  const double h = dt / substeps;
  const double limit = stable_dt();
  if (h > limit * (1.0 + 1e-9)) {
    std::ostringstream text;
    text << "DEM step " << h << " s exceeds the stability limit " << limit << " s (contact time "
         << contact_time() << " s / steps_per_contact " << settings_.steps_per_contact
         << "); use at least " << std::ceil(dt / limit)
         << " subcycles per coupling step (coupling.subcycles, or 0 for automatic)";
    throw DemError(text.str());
  }
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!p_.external_force[i].allFinite()) {
      throw DemError("DEM particle id " + std::to_string(p_.id[i]) +
                     ": external force is not finite at step " + std::to_string(steps_) +
                     "; likely cause: the fluid partner's drag");
    }
  }
  wall_force_sum_.setZero();
  moving_wall_force_sum_.setZero();
  for (auto& f : each_wall_force_sum_) f.setZero();
  force_evaluations_ = 0;
  for (unsigned k = 0; k < substeps; ++k) {
    bool finite = true;
    if (settings_.integrator == Integrator::VelocityVerlet) {
      if (!forces_valid_) {
        compute_forces(0.0);
        wall_force_sum_.setZero();  // the start's forces are no substep's
        moving_wall_force_sum_.setZero();
        for (auto& f : each_wall_force_sum_) f.setZero();
        force_evaluations_ = 0;
      }
      auto t0 = Clock::now();
      kick_drift_predict(h);
      time_ += h;
      seconds_.integration += since(t0);
      compute_forces(h);
      t0 = Clock::now();
      finite = kick(0.5 * h);
      seconds_.integration += since(t0);
    } else {
      compute_forces(h);
      auto t0 = Clock::now();
      finite = kick(h);  // a finite velocity keeps a finite position finite in the drift
      drift(h);
      time_ += h;
      seconds_.integration += since(t0);
    }
    ++steps_;
    if (!finite) report_non_finite();
  }
  const double evaluations = std::max(1u, force_evaluations_);
  wall_force_ = wall_force_sum_ / evaluations;
  moving_wall_force_ = moving_wall_force_sum_ / evaluations;
  each_wall_force_.resize(each_wall_force_sum_.size());
  for (std::size_t k = 0; k < each_wall_force_sum_.size(); ++k)
    each_wall_force_[k] = each_wall_force_sum_[k] / evaluations;
  // No wall stops a moving fixed particle: one that has left the tank ends the run.
  for (const std::size_t i : kinematic_) {
    for (const auto& plane : walls_.planes) {
      const double distance = (p_.position[i] - plane.point).dot(plane.normal);
      if (distance >= -p_.radius[i]) continue;
      std::ostringstream text;
      text << "DEM particle id " << p_.id[i] << " (fixed, moving at "
           << to_string<D>(p_.velocity[i]) << " m/s) has left the tank through wall '" << plane.name
           << "' at step " << steps_ << " (t = " << time_
           << " s); likely cause: the run is longer than the bed's "
           << "travel inside the tank (shorten time.end or slow the region's velocity)";
      throw DemError(text.str());
    }
  }
}

template <int D>
template <typename PairVisit, typename WallVisit>
void DemSolver<D>::for_each_overlap(PairVisit&& pair, WallVisit&& wall) const {
  CellGrid<D> grid;
  grid.build(p_.position, 2.0 * max_radius_);
  for (std::size_t i = 0; i < p_.size(); ++i) {
    grid.for_each_near(p_.position[i], [&](int j) {
      const std::size_t other = static_cast<std::size_t>(j);
      if (other <= i) return;
      const double overlap =
          p_.radius[i] + p_.radius[other] - (p_.position[i] - p_.position[other]).norm();
      if (overlap > 0) pair(i, other, overlap);
    });
    WallContact<D> c;
    for (const auto& plane : walls_.planes) {
      if (plane.touch(p_.position[i], p_.radius[i], c)) wall(i, c.overlap);
    }
    for (const auto& box : walls_.boxes) {
      if (box.touch(p_.position[i], p_.radius[i], time_, c)) wall(i, c.overlap);
    }
  }
}

template <int D>
ContactSummary DemSolver<D>::contact_summary() const {
  ContactSummary s;
  if (!settings_.contact) return s;
  for_each_overlap(
      [&](std::size_t i, std::size_t j, double overlap) {
        ++s.particle_contacts;
        s.max_overlap_ratio =
            std::max(s.max_overlap_ratio, overlap / (2.0 * std::min(p_.radius[i], p_.radius[j])));
      },
      [&](std::size_t i, double overlap) {
        ++s.wall_contacts;
        s.max_overlap_ratio = std::max(s.max_overlap_ratio, overlap / (2.0 * p_.radius[i]));
      });
  return s;
}

template <int D>
EnergySummary DemSolver<D>::energy() const {
  EnergySummary e;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    e.kinetic += 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm();
    if (settings_.rotation)
      e.rotational += 0.5 * p_.inertia[i] * p_.angular_velocity[i].squaredNorm();
    e.potential -= p_.mass[i] * settings_.gravity.dot(p_.position[i]);
  }
  if (!settings_.contact) return e;
  const ContactLaw& law = *settings_.contact;
  const auto spring = [&](double overlap) {
    e.elastic += 0.5 * law.normal_stiffness * overlap * overlap;
  };
  for_each_overlap([&](std::size_t, std::size_t, double overlap) { spring(overlap); },
                   [&](std::size_t, double overlap) { spring(overlap); });
  // Each tangential spring is held once (by the lower index, or by the particle at a wall).
  e.elastic += history_.elastic_energy(law.tangential_stiffness);
  return e;
}

namespace {

template <int D, int C>
std::vector<double> flatten(const std::vector<Eigen::Matrix<double, C, 1>>& values) {
  std::vector<double> out;
  out.reserve(values.size() * C);
  for (const auto& v : values) {
    for (int c = 0; c < C; ++c) out.push_back(v(c));
  }
  return out;
}

template <int C>
void unflatten(const std::vector<double>& flat, std::vector<Eigen::Matrix<double, C, 1>>& values,
               const std::string& what, const std::string& path) {
  if (flat.size() != values.size() * C) {
    throw DemError("checkpoint '" + path + "': dataset '" + what + "' has " +
                   std::to_string(flat.size()) + " values, expected " +
                   std::to_string(values.size() * C));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (int c = 0; c < C; ++c) values[i](c) = flat[i * C + c];
  }
}

}  // namespace

template <int D>
void DemSolver<D>::write_state(io::StateWriter& file) const {
  constexpr int S = D == 2 ? 1 : 3;
  file.attribute("dimension", static_cast<std::int64_t>(D));
  file.attribute("time", time_);
  file.attribute("steps", static_cast<std::int64_t>(steps_));
  file.attribute("forces_valid", static_cast<std::int64_t>(forces_valid_));
  file.put("ids", p_.id);
  file.put("position", flatten<D, D>(p_.position), D);
  file.put("velocity", flatten<D, D>(p_.velocity), D);
  file.put("angular_velocity", flatten<D, S>(p_.angular_velocity), S);
  file.put("force", flatten<D, D>(p_.force), D);
  file.put("torque", flatten<D, S>(p_.torque), S);
  file.put("external_force", flatten<D, D>(p_.external_force), D);
  file.put("radius", p_.radius);
  file.put("density", p_.density);
  // The contact history, flattened: per particle a count, then per contact the partner key,
  // the spring (and whether it is live) and the last normal force.
  std::vector<std::uint64_t> counts, partners, live;
  std::vector<double> springs, normal_forces;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const auto entries = springs_of(i);
    counts.push_back(entries.size());
    for (const auto& e : entries) {
      partners.push_back(e.partner);
      for (int c = 0; c < D; ++c) springs.push_back(e.xi(c));
      normal_forces.push_back(e.normal_force);
      live.push_back(e.spring ? 1 : 0);
    }
  }
  file.put("history/count", counts);
  file.put("history/partner", partners);
  file.put("history/xi", springs);
  file.put("history/normal_force", normal_forces);
  file.put("history/spring", live);
}

template <int D>
void DemSolver<D>::read_state(const io::StateReader& file) {
  constexpr int S = D == 2 ? 1 : 3;
  if (file.integer("dimension") != D) {
    throw DemError("checkpoint '" + file.path() + "' is " +
                   std::to_string(file.integer("dimension")) + "D but the scene is " +
                   std::to_string(D) + "D");
  }
  const auto ids = file.u64s("ids");
  if (ids != p_.id) {
    throw DemError("checkpoint '" + file.path() + "' holds other particles (" +
                   std::to_string(ids.size()) + " ids) than the scene (" +
                   std::to_string(p_.size()) + ")");
  }
  time_ = file.number("time");
  steps_ = static_cast<std::uint64_t>(file.integer("steps"));
  forces_valid_ = file.integer("forces_valid") != 0;
  unflatten<D>(file.doubles("position"), p_.position, "position", file.path());
  unflatten<D>(file.doubles("velocity"), p_.velocity, "velocity", file.path());
  unflatten<S>(file.doubles("angular_velocity"), p_.angular_velocity, "angular_velocity",
               file.path());
  unflatten<D>(file.doubles("force"), p_.force, "force", file.path());
  unflatten<S>(file.doubles("torque"), p_.torque, "torque", file.path());
  unflatten<D>(file.doubles("external_force"), p_.external_force, "external_force", file.path());
  const auto counts = file.u64s("history/count");
  const auto partners = file.u64s("history/partner");
  const auto springs = file.doubles("history/xi");
  // Checkpoints written before the normal forces were kept hold live springs only.
  const bool has_normal = file.has("history/normal_force");
  const auto normal_forces =
      has_normal ? file.doubles("history/normal_force") : std::vector<double>(partners.size());
  const auto live =
      has_normal ? file.u64s("history/spring") : std::vector<std::uint64_t>(partners.size(), 1);
  if (counts.size() != p_.size() || springs.size() != partners.size() * D ||
      normal_forces.size() != partners.size() || live.size() != partners.size()) {
    throw DemError("checkpoint '" + file.path() + "': the contact history is inconsistent");
  }
  std::vector<std::vector<HistoryEntry<D>>> entries(p_.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint64_t c = 0; c < counts[i]; ++c, ++k) {
      if (k >= partners.size())
        throw DemError("checkpoint '" + file.path() + "': history truncated");
      HistoryEntry<D> e{partners[k], Vec<D>::Zero(), normal_forces[k], live[k] != 0};
      for (int a = 0; a < D; ++a) e.xi(a) = springs[k * D + a];
      entries[i].push_back(e);
    }
  }
  // The springs live in the slots of the neighbour list: build it for the restored positions.
  list_start_.clear();
  list_.clear();
  if (settings_.contact) update_neighbour_list(0.0);
  std::size_t bad_particle = 0;
  std::uint64_t bad_key = 0;
  if (!history_.restore(entries, {list_start_, list_}, p_.id, bad_particle, bad_key)) {
    std::ostringstream text;
    text << "checkpoint '" << file.path() << "': DEM particle id " << p_.id[bad_particle]
         << " remembers a contact with ";
    if (bad_key & kWallKey) {
      text << "wall " << (bad_key & ~kWallKey) << ", but the scene has " << walls_.size()
           << " walls";
    } else {
      text << "particle id " << bad_key << ", which is not a particle near it";
    }
    throw DemError(text.str());
  }
}

template <int D>
std::vector<HistoryEntry<D>> DemSolver<D>::springs_of(std::size_t i) const {
  return history_.entries(i, {list_start_, list_}, p_.id);
}

template class DemSolver<2>;
template class DemSolver<3>;

}  // namespace cosim::dem
