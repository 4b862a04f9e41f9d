// The wall and surface pressure conditions of a still column (docs/fluid.md, boundary conditions
// for still water): with the Neumann walls and the half-layer surface one projection gives the
// hydrostatic field everywhere, walls included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "solver_from_text.hpp"

namespace cosim::isph {
namespace {

IsphSolver<2> still_column(const std::string& keys) {
  const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.2]}
fluid:
  executable: isph
  particle_spacing: 0.005
)" + keys + R"(
  regions:
    - {min: [0, 0], max: [0.1, 0.1]}
)";
  return solver_from(text, "column.yaml");
}

// The defaults: the corrected gradient, the Neumann walls and the half-layer surface.
TEST(BoundaryPressure, NeumannWallsAndHalfLayerSurfaceGiveTheHydrostaticFieldAtOnce) {
  auto solver = still_column("");
  solver.step(2e-3);
  const auto& p = solver.particles();
  const double rho_g = 1000.0 * 9.81, depth = 0.1, dx = 0.005;
  double worst_fluid = 0.0, worst_wall = 0.0, fastest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double y = p.position[i](1);
    const double expected = rho_g * (depth - y);
    if (p.is_fluid(i)) {
      worst_fluid = std::max(worst_fluid, std::abs(p.pressure[i] - expected));
      fastest = std::max(fastest, p.velocity[i].norm());
    } else if (!p.is_dummy(i) && y > 0.0 && y < depth - dx) {
      // wall particles beside the water (the floor's are below y = 0)
      worst_wall = std::max(worst_wall, std::abs(p.pressure[i] - expected));
    } else if (!p.is_dummy(i) && y > depth + 3 * dx) {
      EXPECT_EQ(p.pressure[i], 0.0) << "a dry wall particle at y = " << y;
    }
  }
  // What is left is the relaxation term of Eq. 20 reading the kernel deficit of the second row
  // below the surface (3.7 Pa, 1.3 mm/s). Asai's conditions (wall particles in the PPE, p = 0 at
  // the surface, Eq. 14) are 11 % low at the floor and let the top row fall at 12 mm/s.
  EXPECT_LT(worst_fluid, 5e-3 * rho_g * depth);
  EXPECT_LT(worst_wall, 5e-3 * rho_g * depth);
  EXPECT_LT(fastest, 2.5e-3);  // m/s after one 2 ms step
}

// The surface particles' Dirichlet value is the weight of the half spacing above them; with
// p = 0 instead the whole field sits rho g dx / 2 lower.
TEST(BoundaryPressure, HalfLayerSurfaceLiftsTheFieldByHalfASpacing) {
  auto half = still_column("");
  auto zero = still_column("  surface_pressure: zero");
  half.step(2e-3);
  zero.step(2e-3);
  const double offset = 0.5 * 1000.0 * 9.81 * 0.005;
  for (std::size_t i = 0; i < half.particles().fluid_count; ++i) {
    EXPECT_NEAR(half.particles().pressure[i] - zero.particles().pressure[i], offset, 0.01 * offset)
        << "particle " << i;
  }
}

// Under Eq. 14 the half layer's constant becomes a push on the surface particles, 2 p_s sum_j V_j
// grad W_ij where their kernel is truncated, and that push is what holds them up: with p = 0
// they lack support, and the still column compresses (the relaxation holds it at a larger
// density error).
TEST(BoundaryPressure, HalfLayerHoldsStillWaterUpUnderTheSymmetricGradient) {
  auto compression = [](const std::string& surface) {
    auto solver = still_column("  pressure_gradient: symmetric\n" + surface);
    double worst = 0.0;
    for (int k = 0; k < 100; ++k) {
      solver.step(2e-3);
      worst = std::max(worst, solver.last_stats().density_error_mean);
    }
    return worst;
  };
  const double half = compression(""), zero = compression("  surface_pressure: zero");
  std::printf(
      "still column under Eq. 14: largest mean density error %.4f %% with the half "
      "layer, %.4f %% with p = 0 at the surface\n",
      100 * half, 100 * zero);
  EXPECT_GT(zero, 0.0);
  EXPECT_LT(half, 0.5 * zero);
}

// A porous zone that reaches the walls: a wall particle stands for the fluid beside it, so it
// carries that zone's porosity and eps of a cell's mass. Then still water in the zone starts
// as clear water does: after one projection the pressure equals the clear tank's (with the
// walls at eps = 1 the relaxation read every wall row as a density deficit, and eps = 0.99 gave
// -3.9 kPa where rho g h is 4.9 kPa).
TEST(BoundaryPressure, APorousZoneAtTheWallsStartsAsClearWater) {
  auto tank = [](const std::string& zone) {
    return R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.001, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.7]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.1, 0.6]}
)" + zone;
  };
  auto clear = solver_from(tank(""), "clear.yaml");
  clear.step(1e-3);
  for (const char* eps : {"0.99", "0.49"}) {
    auto porous = solver_from(
        tank(std::string("  porous_zones:\n    - {min: [0, 0], max: [0.1, 0.7], porosity: ") + eps +
             ", d50: 0.0159}\n"),
        "porous.yaml");
    porous.step(1e-3);
    double worst = 0.0, deepest = 0.0;
    for (std::size_t i = 0; i < clear.particles().fluid_count; ++i) {
      worst =
          std::max(worst, std::abs(porous.particles().pressure[i] - clear.particles().pressure[i]));
      deepest = std::max(deepest, clear.particles().pressure[i]);
    }
    ASSERT_GT(deepest, 3000.0);  // the clear tank's projection built its column
    EXPECT_LT(worst, 0.02 * deepest)
        << "eps = " << eps << ": largest difference " << worst << " Pa";
  }
}

}  // namespace
}  // namespace cosim::isph
