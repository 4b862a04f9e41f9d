// Fixed particles (solid.fill[].fixed): a bead that hits a fixed bead rebounds as from a wall,
// with the restitution of a contact of its own mass, and the fixed bead never moves.
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/dem/dem_solver.hpp"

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
