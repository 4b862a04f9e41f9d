// Normal impacts: a bead on a wall and two beads head-on, for e = 0.1, 0.5, 0.9. The measured
// coefficient of restitution and contact duration must be within 1 % of the analytic values of
// the linear spring-dashpot (e itself, and t_c = pi / (omega_0 sqrt(1 - zeta^2))).
// Resolution: 100 steps per contact; the contact start and end are located by linear
// interpolation of the overlap between steps.
#include <gtest/gtest.h>

#include "cosim/dem/dem_solver.hpp"

using namespace cosim::dem;

namespace {

struct Impact {
  double restitution;
  double duration;
  double expected_duration;
};

// Beads of 2.7 mm glass at 0.5 m/s, gravity off; `head_on`: two beads, else one on a wall.
Impact measure(double e, bool head_on) {
  ContactLaw law;
  law.normal_stiffness = 1000.0;
  law.restitution = e;
  ParticleStore<3> p;
  const double d = 2.7e-3, v0 = 0.5;
  WallSet<3> walls;
  if (head_on) {
    p.add(1, Vec<3>(-0.51 * d, 0, 0), Vec<3>(v0, 0, 0), d, 2500);
    p.add(2, Vec<3>(0.51 * d, 0, 0), Vec<3>(-v0, 0, 0), d, 2500);
  } else {
    p.add(1, Vec<3>(0.51 * d, 0, 0), Vec<3>(-v0, 0, 0), d, 2500);
    walls.planes.push_back({"wall", Vec<3>::Zero(), Vec<3>(1, 0, 0)});
  }
  DemSettings<3> s;
  s.contact = law;
  s.steps_per_contact = 100;
  DemSolver<3> solver(s, std::move(p), walls);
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
  // Leave the contact behind before reading the rebound velocity.
  solver.advance(20 * h, 20);
  const double v_out = head_on ? solver.particles().velocity[1](0) : solver.particles().velocity[0](0);
  return {v_out / v0, t_end - t_start, law.contact_time(reduced)};
}

}  // namespace

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, WallImpact) {
  const double e = GetParam();
  const Impact r = measure(e, false);
  EXPECT_NEAR(r.restitution, e, 0.01 * e);
  EXPECT_NEAR(r.duration, r.expected_duration, 0.01 * r.expected_duration);
  RecordProperty("measured_restitution", std::to_string(r.restitution));
}

TEST_P(Restitution, HeadOn) {
  const double e = GetParam();
  const Impact r = measure(e, true);
  EXPECT_NEAR(r.restitution, e, 0.01 * e);
  EXPECT_NEAR(r.duration, r.expected_duration, 0.01 * r.expected_duration);
}

INSTANTIATE_TEST_SUITE_P(Dem, Restitution, ::testing::Values(0.1, 0.5, 0.9),
                         [](const auto& info) {
                           char name[8];
                           std::snprintf(name, sizeof name, "e%02d", static_cast<int>(info.param * 10 + 0.5));
                           return std::string(name);
                         });
