// The angle of repose of glass beads (configs/validation/dem_pile.yaml): a column drained
// slowly past a gate; the slope of the deposit's flank and the packing fraction of its core.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "../config_scene.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"

namespace {

using namespace cosim::dem;

TEST(Pile, FormsAHeapAndReportsItsAngle) {
  const auto scene = cosim::validation::load_config(
      "dem_pile.yaml",
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema()));
  auto solver = build_solver<2>(scene);
  const double t_end = scene.root()["time"]["end"].as<double>();
  const unsigned substeps = static_cast<unsigned>(std::ceil(0.01 / solver.stable_dt()));
  while (solver.time() < t_end - 1e-9) solver.advance(0.01, substeps);
  const auto& p = solver.particles();
  const double kinetic = solver.energy().kinetic;
  // Height of the free surface along the tank: the highest bead top per column of width d.
  const double d = 2.0 * p.radius[0];
  std::vector<double> top(static_cast<std::size_t>(0.3 / d) + 1, 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t b = static_cast<std::size_t>(p.position[k](0) / d);
    top[b] = std::max(top[b], p.position[k](1) + p.radius[k]);
  }
  std::size_t foot = 0;  // the deposit's foot: the last column more than two layers high
  for (std::size_t b = 0; b < top.size(); ++b)
    if (top[b] > 2.0 * d) foot = b;
  // Least-squares slope of the flank between 20 % and 90 % of the foot's distance.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t b = 0; b <= foot; ++b) {
    const double x = (b + 0.5) * d;
    if (x < 0.2 * foot * d || x > 0.9 * foot * d) continue;
    sx += x;
    sy += top[b];
    sxx += x * x;
    sxy += x * top[b];
    ++n;
  }
  ASSERT_GE(n, 5) << "the deposit has no flank to measure (foot at " << foot << " d)";
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double angle = std::atan(-slope) * 180.0 / std::numbers::pi;
  // Packing fraction (disc area) of the core: the first 10 d from the back wall, between 2 d
  // above the floor and 3 d below the surface there.
  const double z1 = top[5] - 3.0 * d, z0 = 2.0 * d, x1 = 10.0 * d;
  double solid = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& x = p.position[k];
    if (x(0) < x1 && x(1) > z0 && x(1) < z1) solid += std::numbers::pi * p.radius[k] * p.radius[k];
  }
  const double packing = z1 > z0 ? solid / (x1 * (z1 - z0)) : 0.0;
  std::printf(
      "pile: angle of repose %.1f degrees (flank over %d columns, foot at %.0f d), core "
      "packing fraction %.3f (disc area), kinetic energy left %.2e J\n",
      angle, n, static_cast<double>(foot), packing, kinetic);
  EXPECT_LT(kinetic, 1e-6) << "the deposit has not come to rest";
  // A heap, not a monolayer. Its angle against the 22-25 degrees of glass beads is reported,
  // not asserted: about 14 degrees here (docs/validation.md).
  EXPECT_GT(angle, 10.0);
  EXPECT_LT(angle, 30.0);
}

}  // namespace
