// Fixed particles (solid.fill[].fixed): a bead that hits a fixed bead rebounds as from a wall,
// with the restitution of a contact of its own mass, and the fixed bead never moves.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cosim/common/scene_sections.hpp"
#include "cosim/dem/dem_solver.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"

using namespace cosim::dem;

namespace {

// A bead falling at 0.5 m/s onto a fixed one, without gravity, 3D: returns the rebound speed.
double rebound_on_fixed_bead(double restitution, ParticleStore<3>* after = nullptr) {
  ContactLaw law;
  law.normal_stiffness = 1000.0;
  law.restitution = restitution;
  law.tangential_stiffness = 2.0 / 7.0 * 1000.0;
  law.friction = 0.2;
  DemSettings<3> s;
  s.contact = law;
  s.rotation = true;
  s.steps_per_contact = 100;
  const double d = 2.7e-3;
  ParticleStore<3> p;
  p.add(1, cosim::Vec<3>(0.0, 0.0, 0.0), cosim::Vec<3>::Zero(), d, 2500, true);
  p.add(2, cosim::Vec<3>(0.0, 0.0, 1.2 * d), cosim::Vec<3>(0.0, 0.0, -0.5), d, 2500);
  DemSolver<3> solver(s, std::move(p), {});
  const double h = solver.stable_dt();
  for (int k = 0; k < 4000; ++k) solver.advance(h, 1);
  if (after) *after = solver.particles();
  return solver.particles().velocity[1](2);
}

}  // namespace

TEST(FixedParticles, ABeadReboundsFromAFixedBeadAsFromAWall) {
  for (double e : {0.1, 0.5, 0.9}) {
    ParticleStore<3> after;
    const double v = rebound_on_fixed_bead(e, &after);
    // The contact of a bead with a fixed one has the bead's mass, as a wall contact: the
    // damping from e reproduces e for it (a fixed partner counted with its own mass would
    // halve the reduced mass and give another e).
    EXPECT_NEAR(v / 0.5, e, 0.01 * e) << "e = " << e;
    EXPECT_EQ(after.position[0], cosim::Vec<3>::Zero()) << "the fixed bead moved";
    EXPECT_EQ(after.velocity[0], cosim::Vec<3>::Zero());
  }
}

// A fill region of fixed particles keeps its velocity: the beads move rigidly at it whatever
// the forces (gravity here, and a free bead that lands on them), without spinning. A velocity
// jitter on such a region is refused, naming the region.
TEST(FixedParticles, AFixedRegionMovesAtItsVelocity) {
  const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
solid:
  executable: dem
  particles:
    - {id: 100, position: [0.0264, 0.0066], velocity: [0, 0], diameter: 2.7e-3, density: 2500}
  fill:
    - {min: [0.02, 0.002], max: [0.05, 0.005], diameter: 2.7e-3, density: 2500, fixed: true,
       velocity: [0.05, 0.1], velocity_jitter: 0.01}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.3}
)";
  const auto schema =
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema());
  try {
    build_solver<2>(cosim::scene::Scene::parse(text, "fixed.yaml", schema));
    FAIL() << "the jittered fixed region was not refused";
  } catch (const DemError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fixed.yaml:11:7: key 'solid.fill[0]'"), std::string::npos) << what;
    EXPECT_NE(what.find("remove velocity_jitter"), std::string::npos) << what;
  }
  const std::string moving =
      text.substr(0, text.find(", velocity_jitter")) + "}\n" + text.substr(text.find("  contact"));
  auto solver = build_solver<2>(cosim::scene::Scene::parse(moving, "fixed.yaml", schema));
  const ParticleStore<2> start = solver.particles();
  ASSERT_GT(start.size(), 2u);
  const cosim::Vec<2> v(0.05, 0.1);
  const double h = solver.stable_dt();
  const int steps = static_cast<int>(0.02 / h);
  for (int k = 0; k < steps; ++k) solver.advance(h, 1);
  const auto& p = solver.particles();
  double rise = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.fixed[i]) {
      rise = p.position[i](1) - start.position[i](1);
      continue;
    }
    EXPECT_EQ(p.velocity[i], v) << "bead " << p.id[i];
    EXPECT_NEAR((p.position[i] - start.position[i] - steps * h * v).norm(), 0.0, 1e-12)
        << "bead " << p.id[i];
    EXPECT_EQ(p.angular_velocity[i], cosim::Spin<2>::Zero()) << "bead " << p.id[i];
  }
  // The free bead, just above the bed at the start, would fall 2 mm in free flight; the bed,
  // rising 2 mm, carries it up instead.
  EXPECT_GT(rise, 0.0) << "the moving bed did not carry the bead";
}

// The step's contact limit counts only the beads that forces move: a light fixed bead does not
// shorten it (its contact with a free bead has the free bead's mass), and fixed beads alone set
// no limit.
TEST(FixedParticles, TheContactTimeCountsOnlyTheFreeBeads) {
  DemSettings<2> s;
  ContactLaw law;
  law.normal_stiffness = 1000.0;
  law.restitution = 0.5;
  s.contact = law;
  auto solver_of = [&](bool with_free, bool with_fixed) {
    ParticleStore<2> p;
    if (with_fixed) p.add(1, cosim::Vec<2>(0.0, 0.0), cosim::Vec<2>::Zero(), 1e-3, 2500, true);
    if (with_free) p.add(2, cosim::Vec<2>(0.0, 0.01), cosim::Vec<2>::Zero(), 3e-3, 2500);
    return DemSolver<2>(s, std::move(p), {});
  };
  const double free_alone = solver_of(true, false).stable_dt();
  EXPECT_TRUE(std::isfinite(free_alone));
  EXPECT_EQ(solver_of(true, true).stable_dt(), free_alone);
  EXPECT_TRUE(std::isinf(solver_of(false, true).stable_dt()));
}

// No wall stops a moving fixed particle, so one that leaves the tank stops the run with a
// message naming it and the wall.
TEST(FixedParticles, AMovingFixedBeadThatLeavesTheTankStopsTheRun) {
  const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
solid:
  executable: dem
  fill:
    - {min: [0.02, 0.002], max: [0.03, 0.005], diameter: 2.7e-3, density: 2500, fixed: true,
       velocity: [0, -0.5]}
  contact: {stiffness: 1000, restitution: 0.5}
)";
  const auto schema =
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema());
  auto solver = build_solver<2>(cosim::scene::Scene::parse(text, "exit.yaml", schema));
  double t = 0.0;
  try {
    for (; t < 0.1; t += 1e-4) solver.advance(1e-4, 1);
    FAIL() << "the bead left the tank unnoticed";
  } catch (const DemError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("has left the tank through wall"), std::string::npos) << what;
    EXPECT_NE(what.find("particle id 0"), std::string::npos) << what;
    // Its centre is a radius below the floor after (3.35 + 1.35) mm / 0.5 m/s = 9.4 ms.
    EXPECT_NEAR(t, 9.4e-3, 2e-4);
  }
}
