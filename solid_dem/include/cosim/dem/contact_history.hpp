// What the contacts remember from step to step: the tangential spring (Eq. 31) and the last
// normal force. A pair's memory sits in the slot of the pair in the Verlet half list, so a
// contact reaches it without a search and the particle that owns the slot (the lower index) is
// the only one that touches it; a rebuilt list takes the memories over by merging the old and
// new partner lists. A wall contact has one slot per particle and wall. Outside the solver a
// contact is named by its partner's id (checkpoints, tests), which does not depend on the list.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "cosim/common/vector_types.hpp"

namespace cosim::dem {

// What a contact remembers, named by its partner (particle id, or kWallKey | wall index): the
// tangential spring, if it has one, and the normal force of the last evaluation.
template <int D>
struct HistoryEntry {
  std::uint64_t partner;
  Vec<D> xi;                  // m, accumulated tangential displacement
  double normal_force = 0.0;  // N
  bool spring = true;         // xi is a live tangential spring
};
inline constexpr std::uint64_t kWallKey = std::uint64_t{1} << 63;

// One contact's slot.
template <int D>
struct ContactMemory {
  Vec<D> xi = Vec<D>::Zero();  // m
  bool touching = false;       // in contact at the last evaluation: xi holds its history
  // The normal force of the last evaluation (N; 0 when apart): velocity Verlet's velocity at
  // the evaluation needs the pair's own previous force taken out of the predicted velocity.
  double normal_force = 0.0;
  bool remembers() const { return touching || normal_force != 0.0; }
};

template <int D>
class ContactHistory {
 public:
  // The half list in CSR form: the partners of i are list[start[i]] .. list[start[i + 1] - 1],
  // all above i and in increasing order.
  struct ListView {
    const std::vector<std::size_t>& start;
    const std::vector<std::size_t>& list;
  };

  ContactMemory<D>& pair(std::size_t slot) { return pairs_[slot]; }
  ContactMemory<D>& wall(std::size_t particle, std::size_t wall) {
    return walls_[particle * wall_count_ + wall];
  }

  void set_wall_count(std::size_t particles, std::size_t walls) {
    wall_count_ = walls;
    walls_.assign(particles * walls, ContactMemory<D>{});
  }

  // Moves the memories of `old_list` into the slots of `new_list` (same particles). A pair in
  // contact is always in the new list (it is closer than the contact distance).
  void take_over(ListView old_list, ListView new_list) {
    std::vector<ContactMemory<D>> next(new_list.list.size());
    const std::size_t n = new_list.start.size() - 1;
    if (old_list.start.size() != n + 1 || pairs_.size() != old_list.list.size()) {
      pairs_.swap(next);  // no earlier list (first build, restore): nothing to take over
      return;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t k = new_list.start[i];
      const std::size_t k_end = new_list.start[i + 1];
      for (std::size_t o = old_list.start[i]; o < old_list.start[i + 1]; ++o) {
        if (!pairs_[o].remembers()) continue;
        const std::size_t j = old_list.list[o];
        while (k < k_end && new_list.list[k] < j) ++k;
        if (k < k_end && new_list.list[k] == j) next[k] = pairs_[o];
      }
    }
    pairs_.swap(next);
  }

  // What the contacts of particle i remember, partners by id: pairs in partner-index order,
  // then walls.
  std::vector<HistoryEntry<D>> entries(std::size_t i, ListView list,
                                       const std::vector<std::uint64_t>& ids) const {
    std::vector<HistoryEntry<D>> out;
    if (list.start.size() == ids.size() + 1) {
      for (std::size_t k = list.start[i]; k < list.start[i + 1]; ++k) {
        const ContactMemory<D>& s = pairs_[k];
        if (s.remembers()) out.push_back({ids[list.list[k]], s.xi, s.normal_force, s.touching});
      }
    }
    for (std::size_t w = 0; w < wall_count_; ++w) {
      const ContactMemory<D>& s = walls_[i * wall_count_ + w];
      if (s.remembers()) out.push_back({kWallKey | w, s.xi, s.normal_force, s.touching});
    }
    return out;
  }

  // Puts memories named by partner id into the slots of `list`. Returns false for a partner that
  // is neither a particle of `ids` in the list of i nor a wall below the wall count (`bad` gets
  // the particle index and the key).
  bool restore(const std::vector<std::vector<HistoryEntry<D>>>& per_particle, ListView list,
               const std::vector<std::uint64_t>& ids, std::size_t& bad_particle,
               std::uint64_t& bad_key) {
    std::unordered_map<std::uint64_t, std::size_t> index;
    for (std::size_t i = 0; i < ids.size(); ++i) index[ids[i]] = i;
    pairs_.assign(list.list.size(), ContactMemory<D>{});
    walls_.assign(ids.size() * wall_count_, ContactMemory<D>{});
    for (std::size_t i = 0; i < per_particle.size(); ++i) {
      for (const auto& e : per_particle[i]) {
        ContactMemory<D>* slot = nullptr;
        if (e.partner & kWallKey) {
          const std::uint64_t w = e.partner & ~kWallKey;
          if (w < wall_count_) slot = &wall(i, w);
        } else if (const auto it = index.find(e.partner);
                   it != index.end() && list.start.size() == ids.size() + 1) {
          for (std::size_t k = list.start[i]; k < list.start[i + 1]; ++k) {
            if (list.list[k] == it->second) slot = &pairs_[k];
          }
        }
        if (slot == nullptr) {
          bad_particle = i;
          bad_key = e.partner;
          return false;
        }
        *slot = {e.xi, e.spring, e.normal_force};
      }
    }
    return true;
  }

  // Sum of 1/2 k_t |xi|^2 over the springs in contact (J).
  double elastic_energy(double tangential_stiffness) const {
    double e = 0.0;
    for (const auto* set : {&pairs_, &walls_}) {
      for (const auto& s : *set) {
        if (s.touching) e += 0.5 * tangential_stiffness * s.xi.squaredNorm();
      }
    }
    return e;
  }

 private:
  std::vector<ContactMemory<D>> pairs_;  // per list slot
  std::vector<ContactMemory<D>> walls_;  // per particle and wall
  std::size_t wall_count_ = 0;
};

}  // namespace cosim::dem
