// Walls the particles collide with: infinite planes (tank sides, inclines) and axis-aligned
// boxes, fixed (a hopper's plates, a pedestal) or moving at a prescribed velocity (the gate of
// the dam break). Both solvers read them from the scene's shared `geometry`.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "cosim/common/vector_types.hpp"

namespace cosim::dem {

// Where a sphere touches a wall: unit normal from the wall to the centre, overlap (m) and the
// wall's velocity at the contact.
template <int D>
struct WallContact {
  Vec<D> normal;
  double overlap = 0.0;
  Vec<D> wall_velocity;
};

template <int D>
struct PlaneWall {
  std::string name;
  Vec<D> point;
  Vec<D> normal;  // unit, pointing into the domain

  // `skin`: also report spheres that are up to this far from touching (negative overlap).
  bool touch(const Vec<D>& centre, double radius, WallContact<D>& c, double skin = 0.0) const {
    const double distance = (centre - point).dot(normal);
    if (distance >= radius + skin) return false;
    c.normal = normal;
    c.overlap = radius - distance;
    c.wall_velocity.setZero();
    return true;
  }
};

// A solid box [lo, hi] translating with `velocity` from `start_time` on (before that at rest).
template <int D>
struct BoxWall {
  std::string name;
  Vec<D> lo, hi;  // at t = 0
  Vec<D> velocity = Vec<D>::Zero();
  double start_time = 0.0;

  Vec<D> offset(double t) const { return velocity * std::max(0.0, t - start_time); }
  Vec<D> velocity_at(double t) const { return t >= start_time ? velocity : Vec<D>::Zero(); }
  bool moving() const { return velocity != Vec<D>::Zero(); }

  bool touch(const Vec<D>& centre, double radius, double t, WallContact<D>& c,
             double skin = 0.0) const {
    const Vec<D> shift = offset(t);
    const Vec<D> nearest = centre.cwiseMax(lo + shift).cwiseMin(hi + shift);
    const Vec<D> gap = centre - nearest;
    const double distance = gap.norm();
    if (distance >= radius + skin || distance == 0.0) return false;  // 0: centre inside the box
    c.normal = gap / distance;
    c.overlap = radius - distance;
    c.wall_velocity = velocity_at(t);
    return true;
  }
};

template <int D>
struct WallSet {
  std::vector<PlaneWall<D>> planes;
  std::vector<BoxWall<D>> boxes;
  std::size_t size() const { return planes.size() + boxes.size(); }
  bool any_moving() const {
    return std::any_of(boxes.begin(), boxes.end(), [](const BoxWall<D>& b) { return b.moving(); });
  }

  // The 2 D walls of a closed tank [lo, hi], normals pointing inwards.
  // "tank x min" ...: the name of the tank's face at its min or max along an axis.
  static std::string tank_face_name(int axis, bool max) {
    return std::string("tank ") + "xyz"[axis] + (max ? " max" : " min");
  }

  void add_tank(const Vec<D>& lo, const Vec<D>& hi) {
    for (int a = 0; a < D; ++a) {
      Vec<D> n = Vec<D>::Zero();
      n(a) = 1.0;
      planes.push_back({tank_face_name(a, false), lo, n});
      planes.push_back({tank_face_name(a, true), hi, -n});
    }
  }
};

}  // namespace cosim::dem
