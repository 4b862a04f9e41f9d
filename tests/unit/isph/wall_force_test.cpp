// The fluid's force on the walls (IsphStepStats::wall_force) in 3D: with Eq. 14 in clear water
// the fluid's momentum changes at every step by gravity and that force alone (the 2D cases are
// validation.fluid.GateForce); with the default corrected gradient, whose pressure force has no
// pairs, the force is the pressure over the wall faces, and a column at rest weighs on the
// floor with its weight.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver_from_text.hpp"

using namespace cosim::isph;

TEST(WallForce, BalancesTheMomentumOfA3DColumnFallingOverEveryStep) {
  const std::string text = R"(dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.2, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0, 0], max: [0.12, 0.04, 0.1]}
fluid:
  executable: isph
  particle_spacing: 0.01
  smagorinsky: 0.12
  pressure_gradient: symmetric
  regions:
    - {min: [0, 0, 0], max: [0.04, 0.04, 0.08]}
)";
  auto fluid = solver_from<3>(text, "column_3d.yaml");
  const auto& p = fluid.particles();
  auto momentum = [&] {
    cosim::Vec<3> total = cosim::Vec<3>::Zero();
    for (std::size_t i = 0; i < p.fluid_count; ++i) total += p.mass[i] * p.velocity[i];
    return total;
  };
  double mass = 0.0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) mass += p.mass[i];
  const cosim::Vec<3> weight = mass * fluid.settings().gravity;
  double worst = 0.0, largest_sideways = 0.0;
  for (int k = 0; k < 60; ++k) {
    const cosim::Vec<3> before = momentum();
    const double dt = std::min(2e-3, fluid.stable_dt());
    fluid.step(dt);
    const auto& f = fluid.last_stats().wall_force;
    const cosim::Vec<3> walls(f[0], f[1], f[2]);
    worst = std::max(worst,
                     (momentum() - before - dt * (weight - walls)).norm() / (dt * weight.norm()));
    largest_sideways = std::max(largest_sideways, std::abs(f[0]));
  }
  std::printf(
      "3D column: largest momentum imbalance %.2g dt M g; largest x force %.3g N (weight "
      "%.3g N)\n",
      worst, largest_sideways, weight.norm());
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(largest_sideways, 0.01 * weight.norm()) << "the collapsing column never pushed a wall";
}

TEST(WallForce, AColumnAtRestWeighsOnTheFloorThroughItsFaces) {
  const std::string text = R"(dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.2, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0, 0], max: [0.05, 0.04, 0.1]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0, 0], max: [0.05, 0.04, 0.06]}
)";
  auto fluid = solver_from<3>(text, "still_3d.yaml");
  double mass = 0.0;
  for (std::size_t i = 0; i < fluid.particles().fluid_count; ++i) mass += fluid.particles().mass[i];
  for (int k = 0; k < 20; ++k) fluid.step(2e-3);
  const auto& f = fluid.last_stats().wall_force;
  // rho g H over the floor's area: the weight of the water above it.
  const double weight = 1000.0 * 9.81 * 0.06 * 0.05 * 0.04;
  std::printf("3D column at rest: wall force (%.4f, %.4f, %.4f) N, weight %.4f N (mass %.4f kg)\n",
              f[0], f[1], f[2], weight, mass);
  EXPECT_NEAR(-f[2], weight, 0.01 * weight);
  EXPECT_LT(std::abs(f[0]), 1e-3 * weight);  // the side walls' pushes cancel
  EXPECT_LT(std::abs(f[1]), 1e-3 * weight);
}
