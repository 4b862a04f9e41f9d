// Hard case: the dam break of configs/validation/isph_dam_break.yaml run on until the surge has
// hit the far wall, run up it and overturned (0.6 s). Every step: no value is NaN or infinite
// (the solver checks), no particle leaves the tank, the interior density error (volume) stays
// within 1 %, and the mechanical energy never rises above its initial value by more than 1 %
// of the potential energy released (gravity is the only source; walls are fixed).
#include <gtest/gtest.h>

#include <cstdio>

#include "../validation/config_scene.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "cosim/isph/scene_setup.hpp"

using namespace cosim::isph;

TEST(DamBreak, ImpactOnTheFarWallStaysBounded) {
  const auto scene = cosim::validation::load_config(
      "isph_dam_break.yaml",
      cosim::scene::scene_schema(fluid_section_schema(), cosim::scene::unchecked_section("solid")),
      {{"end: 0.28", "end: 0.6"}});
  auto fluid = build_solver<2>(scene);
  const auto& p = fluid.particles();
  const Vec<2> g = fluid.settings().gravity;
  auto energy = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < p.fluid_count; ++i) {
      e += p.mass[i] * (0.5 * p.velocity[i].squaredNorm() - g.dot(p.position[i]));
    }
    return e;
  };
  auto potential = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < p.fluid_count; ++i) e -= p.mass[i] * g.dot(p.position[i]);
    return e;
  };
  const double e0 = energy();
  double lowest_potential = potential();
  double worst_density = 0.0, worst_excess = 0.0, x_max = 0.0;
  while (fluid.time() < 0.6 - 1e-12) {
    fluid.step(std::min(1e-3, fluid.stable_dt()));  // throws on NaN or a particle leaving
    worst_density = std::max(worst_density, std::abs(fluid.last_stats().density_error_mean));
    lowest_potential = std::min(lowest_potential, potential());
    const double released = e0 - lowest_potential;
    worst_excess = std::max(worst_excess, (energy() - e0) / std::max(released, 1e-12));
    for (std::size_t i = 0; i < p.fluid_count; ++i) x_max = std::max(x_max, p.position[i](0));
  }
  std::printf(
      "dam-break impact: front reached x = %.3f m, largest mean density error %.4f, "
      "largest energy excess %.4f of the released potential energy\n",
      x_max, worst_density, worst_excess);
  EXPECT_GT(x_max, 0.59) << "the surge did not reach the far wall: the case tests nothing";
  EXPECT_LT(worst_density, 0.01);
  EXPECT_LT(worst_excess, 0.01);
}
