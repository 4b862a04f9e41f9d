// Effects on demand in the DEM: a term the settings leave out is never evaluated (zero
// evaluations), and every term they switch on is (the beads below touch each other, the floor
// and the gate).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "cosim/dem/dem_solver.hpp"

using namespace cosim::dem;

namespace {

struct Effects {
  bool contacts = true;
  double friction = 0.0;
  double rolling = 0.0;
  bool rotation = false;
  bool buoyancy = false;
  bool gate = false;
  bool fixed_box = false;  // the same box, standing still
};

// A column of 2D beads settling onto the floor of a tank beside a gate, for 200 steps.
std::set<std::string> evaluated_terms(const Effects& e, std::set<std::string>* enabled) {
  ParticleStore<2> p;
  const double d = 2.7e-3;
  for (int k = 0; k < 40; ++k) {
    p.add(static_cast<std::uint64_t>(k + 1),
          Vec<2>(0.01 + 1.01 * d * (k % 5) + 0.1 * d * (k / 5 % 2), 0.5 * d + 1.01 * d * (k / 5)),
          Vec<2>(0.0, -0.05), d, 2500);
  }
  DemSettings<2> s;
  s.gravity = Vec<2>(0, -9.81);
  if (e.contacts) {
    ContactLaw law;
    law.normal_stiffness = 1000.0;
    law.restitution = 0.5;
    law.tangential_stiffness = 2.0 / 7.0 * 1000.0;
    law.friction = e.friction;
    law.rolling_friction = e.rolling;
    s.contact = law;
  }
  s.rotation = e.rotation;
  if (e.buoyancy) s.buoyancy = StillWaterBuoyancy{1000.0, 0.02};
  WallSet<2> walls;
  walls.add_tank(Vec<2>(0, 0), Vec<2>(0.05, 0.1));
  if (e.gate) {
    walls.boxes.push_back({"gate", Vec<2>(0.0235, 0.0), Vec<2>(0.03, 0.05), Vec<2>(0, 0.1), 0.0});
  }
  if (e.fixed_box) {
    walls.boxes.push_back(
        {"boxes[0]", Vec<2>(0.0235, 0.0), Vec<2>(0.03, 0.05), Vec<2>::Zero(), 0.0});
  }
  DemSolver<2> solver(s, std::move(p), walls);
  solver.advance(200 * std::min(1e-4, solver.stable_dt()), 200);
  std::set<std::string> evaluated;
  for (const auto& t : solver.term_evaluations().entries())
    if (t.calls > 0) evaluated.insert(t.name);
  if (enabled) {
    const auto names = solver.enabled_terms();
    enabled->insert(names.begin(), names.end());
  }
  return evaluated;
}

void expect_terms(const Effects& e, const std::set<std::string>& expected) {
  std::set<std::string> enabled;
  EXPECT_EQ(evaluated_terms(e, &enabled), expected);
  EXPECT_EQ(enabled, expected) << "the terms reported in metrics.csv";
}

}  // namespace

TEST(EffectsOnDemand, FrictionlessBeadsWithoutRotationEvaluateOnlyNormalContacts) {
  expect_terms({}, {"normal_contact"});
}

TEST(EffectsOnDemand, FrictionAndRotation) {
  expect_terms({.friction = 0.2, .rotation = true}, {"normal_contact", "friction", "rotation"});
}

TEST(EffectsOnDemand, RollingResistanceNeedsRotation) {
  expect_terms({.friction = 0.2, .rolling = 0.05, .rotation = false},
               {"normal_contact", "friction"});
  expect_terms({.friction = 0.2, .rolling = 0.05, .rotation = true},
               {"normal_contact", "friction", "rolling_resistance", "rotation"});
}

TEST(EffectsOnDemand, BuoyancyAndMovingWalls) {
  expect_terms({.buoyancy = true}, {"normal_contact", "buoyancy"});
  expect_terms({.gate = true}, {"normal_contact", "moving_walls"});
  // A fixed box (geometry.boxes) is a wall like the tank's: no moving-wall term.
  expect_terms({.fixed_box = true}, {"normal_contact"});
}

TEST(EffectsOnDemand, WithoutAContactLawNoContactTermRuns) {
  expect_terms({.contacts = false, .friction = 0.2, .gate = true}, {});
}

// Asking for a term the settings cannot use is said at start.
TEST(EffectsOnDemand, RollingResistanceWithoutRotationIsAWarning) {
  ContactLaw law;
  law.normal_stiffness = 1000.0;
  law.restitution = 0.5;
  law.rolling_friction = 0.05;
  DemSettings<2> s;
  s.contact = law;
  s.rotation = false;
  ParticleStore<2> p;
  p.add(1, Vec<2>(0.0, 0.0), Vec<2>::Zero(), 2.7e-3, 2500);
  const auto terms = DemSolver<2>(s, std::move(p), {}).active_terms();
  bool warned = false;
  for (const auto& t : terms)
    warned = warned || t.find(
                           "WARNING: solid.contact.rolling_friction is set but "
                           "solid.rotation is false") == 0;
  EXPECT_TRUE(warned);
}
