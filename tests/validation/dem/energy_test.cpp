// An elastic (e = 1), frictionless gas in a closed box without gravity
// (configs/validation/dem_elastic_gas.yaml, 1000 beads): total energy (kinetic + spring) drifts
// by less than 0.1 % over 2e4 steps at the default 20 steps per contact. The 10k-bead,
// 1e5-step version is `dem_settling --elastic` (bench/dem_settling/run.sh).
#include <gtest/gtest.h>

#include <cstdio>

#include "../config_scene.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"

using namespace cosim::dem;

TEST(EnergyConservation, ElasticGas3D) {
  const auto scene = cosim::validation::load_config(
      "dem_elastic_gas.yaml",
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema()));
  auto solver = build_solver<3>(scene);
  ASSERT_EQ(solver.particles().size(), 1000u);
  const double e0 = solver.energy().total();
  const double h = solver.stable_dt();
  double worst = 0;
  std::size_t contacts = 0;
  for (int k = 0; k < 20; ++k) {
    solver.advance(1000 * h, 1000);
    worst = std::max(worst, std::abs(solver.energy().total() - e0) / e0);
    contacts += solver.contact_summary().particle_contacts;
  }
  EXPECT_GT(contacts, 0u) << "the gas never collided: the test would prove nothing";
  EXPECT_LT(worst, 1e-3);
  std::printf("elastic gas: largest relative energy change %.3e over 2e4 steps\n", worst);
}
