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

// A fill region of fixed particles that is given a velocity is refused, naming the region.
TEST(FixedParticles, AMovingFixedRegionIsRefused) {
  const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
solid:
  executable: dem
  fill:
    - {min: [0, 0], max: [0.05, 0.003], diameter: 2.7e-3, density: 2500, fixed: true,
       velocity: [0, -0.1]}
  contact: {stiffness: 1000, restitution: 0.5}
)";
  const auto schema =
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema());
  try {
    build_solver<2>(cosim::scene::Scene::parse(text, "fixed.yaml", schema));
    FAIL() << "the moving fixed region was not refused";
  } catch (const DemError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fixed.yaml:9:7: key 'solid.fill[0]'"), std::string::npos) << what;
    EXPECT_NE(what.find("fixed particles do not move"), std::string::npos) << what;
  }
  const std::string still =
      text.substr(0, text.find(",\n       velocity")) + "}\n" + text.substr(text.find("  contact"));
  const auto solver = build_solver<2>(cosim::scene::Scene::parse(still, "fixed.yaml", schema));
  EXPECT_EQ(solver.particles().fixed[0], 1);
}
