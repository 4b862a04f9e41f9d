#include "cosim/isph/wall_faces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cosim::isph {

template <int D>
std::vector<WallFace<D>> wall_faces(const FluidParticles<D>& p, const Vec<D>& tank_lo,
                                    const Vec<D>& tank_hi, double spacing) {
  int boxes = 0;
  for (std::size_t b = p.fluid_count; b < p.size(); ++b)
    boxes = std::max(boxes, p.moving_wall[b] + 1);
  std::vector<Vec<D>> lo(static_cast<std::size_t>(boxes),
                         Vec<D>::Constant(std::numeric_limits<double>::infinity()));
  std::vector<Vec<D>> hi(static_cast<std::size_t>(boxes),
                         Vec<D>::Constant(-std::numeric_limits<double>::infinity()));
  for (std::size_t b = p.fluid_count; b < p.size(); ++b) {
    if (p.moving_wall[b] < 0) continue;
    const auto w = static_cast<std::size_t>(p.moving_wall[b]);
    lo[w] = lo[w].cwiseMin(p.position[b]);
    hi[w] = hi[w].cwiseMax(p.position[b]);
  }
  const double half = 0.5 * spacing;
  const double slack = 1e-6 * spacing;
  // A patch can be wetted when it lies in the tank (a box's: strictly inside, not on the tank's
  // boundary) and outside every box (the floor under a gate cannot).
  const auto wettable = [&](const Vec<D>& x, int own_box) {
    const double margin = own_box >= 0 ? slack : -slack;
    if (!((x.array() > tank_lo.array() + margin).all() &&
          (x.array() < tank_hi.array() - margin).all()))
      return false;
    for (std::size_t w = 0; w < lo.size(); ++w) {
      if (static_cast<int>(w) == own_box) continue;
      if ((x.array() > lo[w].array() - half - slack).all() &&
          (x.array() < hi[w].array() + half + slack).all())
        return false;
    }
    return true;
  };
  std::vector<WallFace<D>> faces;
  for (std::size_t b = p.fluid_count; b < p.size(); ++b) {
    if (p.is_dummy(b)) continue;
    const Vec<D>& x = p.position[b];
    const int wall = p.moving_wall[b];
    if (wall < 0) {
      // The tank: the one axis along which the particle lies outside it.
      int outside = 0, axis = -1;
      for (int a = 0; a < D; ++a) {
        if (x(a) < tank_lo(a) || x(a) > tank_hi(a)) {
          ++outside;
          axis = a;
        }
      }
      if (outside != 1) continue;
      const bool low = x(axis) < tank_lo(axis);
      WallFace<D> face{b, Vec<D>::Zero(), Vec<D>::Zero(), -1};
      face.to_face(axis) = low ? half : -half;
      face.normal(axis) = low ? -1.0 : 1.0;
      if (wettable(x + face.to_face, -1)) faces.push_back(face);
      continue;
    }
    // A box: each of its faces within half a spacing of the particle.
    const auto w = static_cast<std::size_t>(wall);
    for (int a = 0; a < D; ++a) {
      for (const bool low : {true, false}) {
        const double face_at = low ? lo[w](a) - half : hi[w](a) + half;
        if (std::abs(x(a) - face_at) > half + slack) continue;
        WallFace<D> face{b, Vec<D>::Zero(), Vec<D>::Zero(), wall};
        face.to_face(a) = face_at - x(a);
        face.normal(a) = low ? 1.0 : -1.0;
        if (wettable(x + face.to_face, wall)) faces.push_back(face);
      }
    }
  }
  return faces;
}

template std::vector<WallFace<2>> wall_faces<2>(const FluidParticles<2>&, const Vec<2>&,
                                                const Vec<2>&, double);
template std::vector<WallFace<3>> wall_faces<3>(const FluidParticles<3>&, const Vec<3>&,
                                                const Vec<3>&, double);

}  // namespace cosim::isph
