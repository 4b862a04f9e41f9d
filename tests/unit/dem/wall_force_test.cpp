// The particles' force on the walls (DemSolver::wall_force, `solid.wall_force_*` in
// metrics.csv): a bed at rest weighs on the floor with its whole weight, and pushes on the gate
// that holds it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "cosim/common/scene_sections.hpp"
#include "cosim/dem/dem_solver.hpp"
#include "cosim/dem/probes.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"

using namespace cosim::dem;

TEST(WallForce, ABedAtRestWeighsOnTheWallsAndPushesTheGate) {
  // 2D beads poured behind a gate that starts to rise only at t = 100 s; 1.5 s to settle.
  const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 1.5, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
  gate: {min: [0.03, 0.0], max: [0.035, 0.1], velocity: [0, 0.68], start_time: 100}
solid:
  executable: dem
  fill:
    - {min: [0, 0], max: [0.03, 0.04], arrangement: random, count: 80, diameter: 2.7e-3,
       density: 2500, seed: 3}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
)";
  const auto schema =
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema());
  auto solver = build_solver<2>(cosim::scene::Scene::parse(text, "gate.yaml", schema));
  // The force probes that name single walls: the floor and the back wall.
  std::vector<cosim::probes::Probe> probes(2);
  for (auto& probe : probes) probe.kind = cosim::probes::Kind::Force;
  probes[0].target = "tank.y_min";
  probes[1].target = "tank.x_min";
  track_probed_walls(solver, probes);
  const double dt = 1e-3;
  const unsigned substeps = static_cast<unsigned>(std::ceil(dt / solver.stable_dt()));
  for (int k = 0; k < 1500; ++k) solver.advance(dt, substeps);
  double weight = 0.0;
  for (double m : solver.particles().mass) weight += m * 9.81;
  EXPECT_LT(solver.energy().kinetic, 1e-6 * weight * 0.04) << "the bed is not at rest";
  // At rest the walls carry the weight, whatever the contacts inside the bed.
  EXPECT_NEAR(solver.wall_force()(1), -weight, 1e-3 * weight);
  EXPECT_NEAR(solver.wall_force()(0), 0.0, 1e-3 * weight);  // the side walls and gate balance
  std::printf(
      "bed of weight %.4g N: on the walls (%.4g, %.4g) N, on the gate "
      "(%.4g, %.4g) N\n",
      weight, solver.wall_force()(0), solver.wall_force()(1), solver.moving_wall_force()(0),
      solver.moving_wall_force()(1));
  // The gate holds the bed on its right: pushed in +x; it carries at most the friction share
  // mu = 0.2 of that push in y.
  EXPECT_GT(solver.moving_wall_force()(0), 0.01 * weight);
  EXPECT_LE(std::abs(solver.moving_wall_force()(1)), 0.2 * solver.moving_wall_force()(0) + 1e-12);
  // One wall at a time: the floor carries what the side walls' friction does not; the back
  // wall, like the gate, is pushed outwards; the walls one by one make the whole.
  const auto floor = measure_probe(solver, probes[0]), back = measure_probe(solver, probes[1]);
  std::printf("floor (%.4g, %.4g) N, back wall (%.4g, %.4g) N\n", floor[0], floor[1], back[0],
              back[1]);
  EXPECT_LT(floor[1], -0.8 * weight);
  EXPECT_LT(back[0], -0.01 * weight);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < solver.walls().planes.size() + solver.walls().boxes.size(); ++k)
    sum += solver.force_on_wall(k);
  EXPECT_NEAR((sum - solver.wall_force()).norm(), 0.0, 1e-9 * weight);
  EXPECT_NEAR(
      (solver.force_on_wall(solver.walls().planes.size()) - solver.moving_wall_force()).norm(), 0.0,
      1e-12 * weight);  // the gate, the only box
}
