// Small fixed-size vectors for 2D and 3D, and the cross products that differ between them:
// in 2D an angular velocity or torque is one number (its z component).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <sstream>
#include <string>

namespace cosim {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// Angular velocity, torque: 1 component in 2D (z), 3 in 3D.
template <int D>
using Spin = Eigen::Matrix<double, D == 2 ? 1 : 3, 1>;

// w x r
template <int D>
inline Vec<D> spin_cross(const Spin<D>& w, const Vec<D>& r) {
  if constexpr (D == 2) {
    return Vec<D>(-w(0) * r(1), w(0) * r(0));
  } else {
    return w.cross(r);
  }
}

// r x f
template <int D>
inline Spin<D> moment(const Vec<D>& r, const Vec<D>& f) {
  if constexpr (D == 2) {
    Spin<D> m;
    m(0) = r(0) * f(1) - r(1) * f(0);
    return m;
  } else {
    return r.cross(f);
  }
}

// "(x, y[, z])" for messages.
template <int D>
std::string to_string(const Vec<D>& v) {
  std::ostringstream out;
  out << '(';
  for (int a = 0; a < D; ++a) out << (a ? ", " : "") << v(a);
  out << ')';
  return out.str();
}

}  // namespace cosim
