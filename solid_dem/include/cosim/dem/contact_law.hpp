// Linear spring-dashpot contact with a tangential spring and Coulomb slip (paper Eqs. 29-33,
// corrected as in docs/dem.md).
#pragma once

#include <cmath>

namespace cosim::dem {

struct ContactLaw {
  double normal_stiffness = 0.0;      // k_n, N/m
  double restitution = 1.0;           // e, (0, 1]
  double tangential_stiffness = 0.0;  // k_t, N/m
  double friction = 0.0;              // mu; 0 switches tangential forces off
  double rolling_friction = 0.0;      // mu_r; 0 switches rolling resistance off

  // Damping ratio zeta for which a linear spring-dashpot rebounds with exactly e:
  // e = exp(-pi zeta / sqrt(1 - zeta^2)). Eq. 32 of the paper has 2 m_i m_j / (m_i + m_j) under
  // the root, twice the reduced mass; that over-damps by sqrt(2).
  double damping_ratio() const {
    const double l = std::log(restitution);
    return -l / std::sqrt(M_PI * M_PI + l * l);
  }
  // eta = factor * sqrt(m_eff) (kg/s) for reduced mass m_eff: the logarithm and the roots that
  // do not depend on the pair are done once, not for every contact of every step.
  struct Prepared {
    double normal_factor;      // 2 zeta sqrt(k_n)
    double tangential_factor;  // 2 zeta sqrt(k_t)
  };
  Prepared prepared() const {
    const double zeta = damping_ratio();
    return {2.0 * zeta * std::sqrt(normal_stiffness), 2.0 * zeta * std::sqrt(tangential_stiffness)};
  }
  // Duration of a normal impact (s): half a period of the damped oscillator.
  double contact_time(double reduced_mass) const {
    const double zeta = damping_ratio();
    return M_PI / (std::sqrt(normal_stiffness / reduced_mass) * std::sqrt(1.0 - zeta * zeta));
  }
};

}  // namespace cosim::dem
