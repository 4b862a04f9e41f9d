// Normal impacts (configs/validation/dem_wall_impact.yaml, dem_head_on.yaml) for e = 0.1, 0.5,
// 0.9: the measured coefficient of restitution and contact duration must be within 1 % of the
// analytic values of the linear spring-dashpot (e itself, and t_c = pi / (omega_0
// sqrt(1 - zeta^2))). Resolution: 100 steps per contact (the scenes' steps_per_contact); the
// contact start and end are located by linear interpolation of the overlap between steps.
#include <gtest/gtest.h>

#include <cstdio>

#include "../config_scene.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"

using namespace cosim::dem;

namespace {

struct Impact {
  double restitution;
  double duration;
  double expected_duration;
};

Impact measure(const std::string& config, double e) {
  char value[32];
  std::snprintf(value, sizeof value, "restitution: %g", e);
  const auto scene = cosim::validation::load_config(
      config,
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema()),
      {{"restitution: 0.5", value}});
  auto solver = build_solver<3>(scene);
  const bool head_on = solver.particles().size() == 2;
  const double v0 = -solver.particles().velocity.back()(0);
  const double d = 2.0 * solver.particles().radius[0];
  const double m = solver.particles().mass[0];
  const double reduced = head_on ? 0.5 * m : m;
  const double h = solver.stable_dt();
  auto overlap = [&] {
    const auto& q = solver.particles();
    return head_on ? d - (q.position[1] - q.position[0]).norm() : 0.5 * d - q.position[0](0);
  };
  double t_start = -1, t_end = -1, previous = overlap();
  for (int k = 0; k < 100000 && t_end < 0; ++k) {
    solver.advance(h, 1);
    const double now = overlap();
    const double t = solver.time();
    if (previous <= 0 && now > 0) t_start = t - h * now / (now - previous);
    if (previous > 0 && now <= 0) t_end = t - h * now / (now - previous);
    previous = now;
  }
  solver.advance(20 * h, 20);  // leave the contact behind before reading the rebound velocity
  const double v_out =
      head_on ? solver.particles().velocity[1](0) : solver.particles().velocity[0](0);
  return {v_out / v0, t_end - t_start, solver.settings().contact->contact_time(reduced)};
}

void check(const std::string& config, double e) {
  const Impact r = measure(config, e);
  EXPECT_NEAR(r.restitution, e, 0.01 * e);
  EXPECT_NEAR(r.duration, r.expected_duration, 0.01 * r.expected_duration);
  std::printf("%s e = %.2f: measured e = %.5f (error %.3f %%), contact time %.6e s vs %.6e s\n",
              config.c_str(), e, r.restitution, 100 * (r.restitution - e) / e, r.duration,
              r.expected_duration);
}

}  // namespace

class Restitution : public ::testing::TestWithParam<double> {};
TEST_P(Restitution, WallImpact) {
  check("dem_wall_impact.yaml", GetParam());
}
TEST_P(Restitution, HeadOn) {
  check("dem_head_on.yaml", GetParam());
}

INSTANTIATE_TEST_SUITE_P(Dem, Restitution, ::testing::Values(0.1, 0.5, 0.9), [](const auto& info) {
  char name[8];
  std::snprintf(name, sizeof name, "e%02d", static_cast<int>(info.param * 10 + 0.5));
  return std::string(name);
});
