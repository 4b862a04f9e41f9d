// One sphere settling in still liquid (configs/validation/coupled_settling_sphere.yaml): the
// fluid and DEM libraries coupled in-process with the serial scheme of cosim, the bead's
// terminal speed against the lone-sphere value of the drag law.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "../config_scene.hpp"
#include "../coupled_loop.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/isph/scene_schema.hpp"

namespace {

using namespace cosim;

struct Settling {
  double measured;  // m/s, mean settling speed over the timing window
  double expected;  // m/s, lone sphere (eps = 1) under the scene's drag law
};

// The mean settling speed over [window_start, end of the scene].
Settling settle(const std::vector<std::pair<std::string, std::string>>& edits,
                double window_start = 0.15) {
  const auto scene = validation::load_config(
      "coupled_settling_sphere.yaml",
      scene::scene_schema(isph::fluid_section_schema(), dem::solid_section_schema()), edits);
  validation::CoupledRun<3> run(scene);
  const double dt_max = scene.root()["time"]["dt"].as<double>();
  const double t_end = scene.root()["time"]["end"].as<double>();
  double sum = 0.0, weight = 0.0;
  while (run.time() < t_end - 1e-12) {
    const double dt = run.step(std::min(dt_max, t_end - run.time()));
    if (run.time() > window_start) {
      sum += -run.solid.particles().velocity[0](2) * dt;
      weight += dt;
    }
  }
  const auto& solid = run.solid;
  const auto& fluid = run.fluid;
  const auto& f = fluid.settings();
  const double d = 2.0 * solid.particles().radius[0];
  return {sum / weight,
          isph::terminal_speed(*f.interaction->drag, 1.0, d, solid.particles().density[0],
                               f.density, f.viscosity, 9.81)};
}

void report(const char* what, const Settling& s) {
  std::printf("%s: settling speed %.4f m/s, lone-sphere value %.4f m/s (%+.1f %%)\n", what,
              s.measured, s.expected, 100.0 * (s.measured - s.expected) / s.expected);
}

TEST(SettlingSphere, ReynoldsNumber100WithinFivePercent) {
  const Settling s = settle({});
  report("Re ~ 100, ergun_wen_yu, dx = d", s);
  EXPECT_NEAR(s.measured, s.expected, 0.05 * s.expected);
}

// The paper's bead in water (nu = 1e-6 m^2/s): terminal speed about 0.343 m/s, Re about 930,
// within 2 % of Schiller-Naumann. The tank is made taller (0.145 m, the water 0.14 m
// deep) so that the bead falls 0.15 s at its terminal speed and still ends 12 d above the floor.
TEST(SettlingSphere, GlassBeadInWaterWithinTwoPercent) {
  const Settling s =
      settle({{"kinematic_viscosity: 6.0e-6", "kinematic_viscosity: 1.0e-6"},
              {"end: 0.25", "end: 0.30"},
              {"max: [0.03, 0.03, 0.085]", "max: [0.03, 0.03, 0.145]"},
              {"max: [0.03, 0.03, 0.08]", "max: [0.03, 0.03, 0.14]"},
              {"position: [0.015, 0.015, 0.065]", "position: [0.015, 0.015, 0.125]"}});
  report("glass bead in water (Re ~ 930), ergun_wen_yu, dx = d", s);
  EXPECT_NEAR(s.expected, 0.343, 0.002) << "not the paper's bead in water";
  EXPECT_NEAR(s.measured, s.expected, 0.02 * s.expected);
}

TEST(SettlingSphere, ReynoldsNumber10) {
  const Settling s = settle({{"kinematic_viscosity: 6.0e-6", "kinematic_viscosity: 3.0e-5"}});
  report("Re ~ 10, ergun_wen_yu, dx = d", s);
  EXPECT_NEAR(s.measured, s.expected, 0.05 * s.expected);
}

// The bead's own reaction drags the fluid around it along, and the fluid velocity interpolated
// at the bead follows it (the self-induced velocity of unresolved coupling): with the fluid's
// own kernel for the coupling the bead settles too fast; the scene's wider coupling kernel
// spreads the reaction over eight times the fluid and reads it back diluted.
TEST(SettlingSphere, WideCouplingKernelCutsTheSelfInducedVelocity) {
  const std::pair<std::string, std::string> re10{"kinematic_viscosity: 6.0e-6",
                                                 "kinematic_viscosity: 3.0e-5"};
  const Settling narrow =
      settle({re10, {"archimedes, coupling_width: 2}", "archimedes, coupling_width: 1}"}});
  const Settling wide = settle({re10});
  report("Re ~ 10, coupling kernel = the fluid's", narrow);
  report("Re ~ 10, coupling kernel twice as wide", wide);
  EXPECT_GT(narrow.measured, wide.measured) << "the wide kernel should slow the bead";
  EXPECT_LT(std::abs(wide.measured - wide.expected), std::abs(narrow.measured - narrow.expected));
}

// Re ~ 0.1 (nu = 4e-4): the bead's disturbance spreads by viscosity and falls off only like the
// inverse of the coupling width, so this case takes a kernel three times the fluid's (+8 % with
// twice) and a tank twice as wide (22 d), whose walls would slow the bead (docs/validation.md).
// The speed is steady from 0.02 s; timed over 0.04-0.14 s.
TEST(SettlingSphere, ReynoldsNumberPointOneInAWideTank) {
  const Settling s =
      settle({{"kinematic_viscosity: 6.0e-6", "kinematic_viscosity: 4.0e-4"},
              {"end: 0.25", "end: 0.14"},
              {"max: [0.03, 0.03, 0.085]", "max: [0.0594, 0.0594, 0.085]"},
              {"max: [0.03, 0.03, 0.08]", "max: [0.0594, 0.0594, 0.08]"},
              {"position: [0.015, 0.015, 0.065]", "position: [0.0297, 0.0297, 0.065]"},
              {"archimedes, coupling_width: 2}", "archimedes, coupling_width: 3}"}},
             0.04);
  report("Re ~ 0.1, ergun_wen_yu, dx = d, coupling kernel three times the fluid's, 22 d tank", s);
  EXPECT_NEAR(s.measured, s.expected, 0.05 * s.expected);
}

TEST(SettlingSphere, AkbariLawFallsFarTooFastAtHighPorosity) {
  // The paper's own weak point: at eps -> 1 the akbari law keeps only its quadratic term with
  // beta_c = 1.1 (C_d = 0.73 at every Re), so a lone bead settles too fast at Re ~ 10.
  const Settling reference =
      settle({{"kinematic_viscosity: 6.0e-6", "kinematic_viscosity: 3.0e-5"}});
  const Settling akbari = settle({{"kinematic_viscosity: 6.0e-6", "kinematic_viscosity: 3.0e-5"},
                                  {"drag: ergun_wen_yu", "drag: akbari"}});
  std::printf(
      "Re ~ 10: akbari settles at %.4f m/s, %+.0f %% against the Schiller-Naumann "
      "sphere's %.4f m/s\n",
      akbari.measured, 100.0 * (akbari.measured - reference.expected) / reference.expected,
      reference.expected);
  EXPECT_GT(akbari.measured, 1.2 * reference.expected);
}

}  // namespace

// The error of unresolved coupling against the ratio of fluid spacing to bead diameter, at
// Re ~ 10 with the scene's coupling kernel (docs/validation.md has the table): within 5 % at
// each.
TEST(SettlingSphere, ErrorAgainstSpacingRatio) {
  for (const char* dx : {"0.0027", "0.003333333", "0.005"}) {
    const Settling s =
        settle({{"kinematic_viscosity: 6.0e-6", "kinematic_viscosity: 3.0e-5"},
                {"particle_spacing: 0.0027", std::string("particle_spacing: ") + dx}});
    const double error = (s.measured - s.expected) / s.expected;
    std::printf("Re ~ 10, dx / d = %.2f: settling speed %.4f m/s, %+.1f %%\n",
                std::stod(dx) / 2.7e-3, s.measured, 100.0 * error);
    EXPECT_LT(std::abs(error), 0.05);
  }
}
