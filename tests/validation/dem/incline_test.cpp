// A sphere on an incline (configs/validation/dem_incline_*.yaml):
//  - tan(theta) > 3.5 mu: it slides with a = g (sin(theta) - mu cos(theta));
//  - tan(theta) < 3.5 mu: it rolls without slip with a = 5/7 g sin(theta).
// The bead settles for 0.1 s, then the acceleration along the slope is measured from the
// velocity change between 0.1 s and 0.3 s; within 1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../config_scene.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"

using namespace cosim::dem;

namespace {

struct Slope {
  double measured, expected;
};

template <int D>
Slope run(const std::string& config) {
  const auto scene = cosim::validation::load_config(
      config,
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema()));
  auto solver = build_solver<D>(scene);
  const Vec<D> normal = solver.walls().planes[0].normal;
  const Vec<D> g = solver.settings().gravity;
  const Vec<D> down = (g - g.dot(normal) * normal).normalized();
  const double sin_theta = std::sqrt(1.0 - std::pow(normal.dot(-g.normalized()), 2));
  const double cos_theta = normal.dot(-g.normalized());
  const double mu = solver.settings().contact->friction;
  const bool rolls = sin_theta / cos_theta < 3.5 * mu;
  const double expected =
      rolls ? 5.0 / 7.0 * g.norm() * sin_theta : g.norm() * (sin_theta - mu * cos_theta);
  const double h = solver.stable_dt();
  auto along = [&] { return solver.particles().velocity[0].dot(down); };
  solver.advance(0.1, static_cast<unsigned>(std::ceil(0.1 / h)));
  const double v1 = along(), t1 = solver.time();
  solver.advance(0.2, static_cast<unsigned>(std::ceil(0.2 / h)));
  const double measured = (along() - v1) / (solver.time() - t1);
  std::printf("%s (%s): a = %.6f m/s^2, expected %.6f (error %.3f %%)\n", config.c_str(),
              rolls ? "rolling" : "sliding", measured, expected,
              100 * (measured - expected) / expected);
  return {measured, expected};
}

void check(const Slope& s) {
  EXPECT_NEAR(s.measured, s.expected, 0.01 * s.expected);
}

}  // namespace

TEST(Incline, Sliding3D) {
  check(run<3>("dem_incline_sliding.yaml"));
}
TEST(Incline, Rolling3D) {
  check(run<3>("dem_incline_rolling.yaml"));
}
TEST(Incline, Sliding2D) {
  check(run<2>("dem_incline_sliding_2d.yaml"));
}
TEST(Incline, Rolling2D) {
  check(run<2>("dem_incline_rolling_2d.yaml"));
}
