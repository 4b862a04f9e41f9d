// Scene checks of the fluid setup that name what is wrong and where.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "solver_from_text.hpp"

namespace cosim::isph {
namespace {

IsphSolver<2> build(const std::string& tank_width, const std::string& region_min,
                    const std::string& spacing = "0.003", const std::string& depth = "0.048") {
  const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [)" +
                           tank_width + R"(, 0.1]}
fluid:
  executable: isph
  particle_spacing: )" + spacing +
                           R"(
  regions:
    - {min: [)" + region_min +
                           R"(, 0], max: [)" + tank_width + ", " + depth + R"(]}
)";
  return solver_from(text, "gap.yaml");
}

// The fluid columns' x, sorted and without repeats.
std::vector<double> columns(const IsphSolver<2>& solver) {
  std::vector<double> x;
  for (std::size_t i = 0; i < solver.particles().fluid_count; ++i)
    x.push_back(solver.particles().position[i](0));
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end(), [](double a, double b) { return b - a < 1e-9; }),
          x.end());
  return x;
}

std::vector<std::string> notes(const IsphSolver<2>& solver) {
  std::vector<std::string> out;
  for (const auto& term : solver.active_terms())
    if (term.rfind("NOTE:", 0) == 0) out.push_back(term);
  return out;
}

// A region a whole number of spacings long to within 1e-6 is filled as such, however its
// spacing is written: 0.1 m at 0.01428571429 m is 7 spacings (6.99999999 by division).
TEST(SceneSetup, ARegionOfWholeSpacingsToRoundOffIsFilledWhole) {
  const auto solver = build("0.1", "0", "0.01428571429", "0.04285714287");
  ASSERT_EQ(columns(solver).size(), 7u);
  EXPECT_NEAR(columns(solver).back(), 0.1 - 0.5 * 0.01428571429, 1e-9);
  EXPECT_TRUE(notes(solver).empty()) << notes(solver).front();
}

// Otherwise the region is filled with whole spacings and the log says by how much it is short;
// the tank's wall layers stay at its faces, and a region that ends at a wall but not at the
// other is filled from the wall, so that the shortfall is at its free end.
TEST(SceneSetup, ARegionOfNoWholeNumberOfSpacingsIsFilledShortAndSaysSo) {
  const auto spanning = build("0.0324", "0");  // 10.8 spacings of 3 mm
  ASSERT_EQ(columns(spanning).size(), 10u);
  ASSERT_EQ(notes(spanning).size(), 1u);
  const std::string note = notes(spanning).front();
  EXPECT_NE(note.find("gap.yaml:10:7: key 'fluid.regions[0]'"), std::string::npos) << note;
  EXPECT_NE(note.find("10.8 particle spacings long along axis 0: filled with 10, 2.4 mm short "
                      "at its max end"),
            std::string::npos)
      << note;
  double wall_layer = 1.0;  // the nearest boundary particle right of the tank
  const auto& p = spanning.particles();
  for (std::size_t i = p.fluid_count; i < p.size(); ++i)
    if (p.position[i](0) > 0.0324) wall_layer = std::min(wall_layer, p.position[i](0));
  EXPECT_NEAR(wall_layer, 0.0324 + 0.0015, 1e-12);

  const auto at_wall = build("0.0324", "0.01");  // 7.47 spacings, ending at the right wall
  ASSERT_EQ(columns(at_wall).size(), 7u);
  EXPECT_NEAR(columns(at_wall).back(), 0.0324 - 0.0015, 1e-12);
  EXPECT_NE(notes(at_wall).front().find("short at its min end"), std::string::npos);
}

// A fixed box (geometry.boxes) is a solid wall for the fluid: boundary particles fill it, and a
// fluid region that overlaps it is refused with the box's name.
TEST(SceneSetup, FixedBoxesAreWallsAndRegionsMustNotOverlapThem) {
  const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
  boxes:
    - {min: [0.07, 0], max: [0.09, 0.02]}
    - {min: [0.02, 0.06], max: [0.04, 0.08]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.05, 0.05]}
)";
  const auto solver = solver_from(text, "boxes.yaml");
  const auto& p = solver.particles();
  std::size_t in_box = 0, facing = 0;
  for (std::size_t i = p.fluid_count; i < p.size(); ++i) {
    const auto& x = p.position[i];
    if (!(x(0) > 0.07 && x(0) < 0.09 && x(1) > 0 && x(1) < 0.02)) continue;
    ++in_box;
    if (!p.is_dummy(i)) ++facing;
    EXPECT_EQ(p.moving_wall[i], 0);
  }
  EXPECT_EQ(in_box, 16u);  // the 4 x 4 lattice points of the box
  EXPECT_EQ(facing, 12u);  // its shell faces the fluid, the 2 x 2 core is dummy
  std::string overlapping = text;
  overlapping.replace(overlapping.find("max: [0.05, 0.05]}"), 18, "max: [0.05, 0.07]}");
  try {
    solver_from(overlapping, "boxes.yaml");
    FAIL() << "the overlap was not refused";
  } catch (const IsphError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("key 'fluid.regions[0]'"), std::string::npos) << what;
    EXPECT_NE(what.find("overlaps geometry.boxes[1]"), std::string::npos) << what;
  }
}

// A region's initial velocity reaches its particles; a particle faster than fluid.max_speed
// stops the run naming the particle, its speed and the bound.
TEST(SceneSetup, RegionVelocityAndTheSpeedBound) {
  const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
fluid:
  executable: isph
  particle_spacing: 0.005
  max_speed: 0.4
  regions:
    - {min: [0, 0], max: [0.1, 0.02]}
    - {min: [0.05, 0.06], max: [0.06, 0.07], velocity: [0.5, 0]}
)";
  auto solver = solver_from(text, "jet.yaml");
  const auto& p = solver.particles();
  int moving = 0;
  for (std::size_t i = 0; i < p.fluid_count; ++i)
    if (p.velocity[i](0) == 0.5) ++moving;
  EXPECT_EQ(moving, 4);
  try {
    solver.step(1e-3);
    FAIL() << "a particle at 0.5 m/s passed the 0.4 m/s bound";
  } catch (const IsphError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exceeds the bound 0.4 m/s (fluid.max_speed)"), std::string::npos) << what;
    EXPECT_NE(what.find("fluid particle id "), std::string::npos) << what;
  }
}

// fluid.relaxation alpha acts per step of the flow's own time scale, here (still water, so
// below the CFL limit) the body-force step 0.25 sqrt(h / g): a step dt relaxes by alpha dt over
// that step, the same as fluid.relaxation_time tau = 0.25 sqrt(h / g) / alpha, whatever dt; the
// pressures of the two agree to round-off at dt = 2 ms and at 1 ms.
TEST(SceneSetup, RelaxationIsARateOfTheFlowsOwnStep) {
  auto pressures = [](const std::string& relaxation, double dt) {
    const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: )" + std::to_string(dt) +
                             R"(}
geometry:
  tank: {min: [0, 0], max: [0.05, 0.1]}
fluid:
  executable: isph
  particle_spacing: 0.005
  )" + relaxation + R"(
  regions:
    - {min: [0, 0], max: [0.05, 0.05], jitter: 0.1}
)";
    auto solver = solver_from(text, "relax.yaml");
    for (int k = 0; k < static_cast<int>(std::lround(0.04 / dt)); ++k) solver.step(dt);
    return solver.particles().pressure;
  };
  const double flow_step = 0.25 * std::sqrt(1.3 * 0.005 / 9.81);
  const std::string tau = "relaxation_time: " + std::to_string(flow_step / 0.5);
  for (const double dt : {2e-3, 1e-3}) {
    const auto alpha = pressures("relaxation: 0.5", dt);
    const auto time = pressures(tau, dt);
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < alpha.size(); ++i) {
      worst = std::max(worst, std::abs(alpha[i] - time[i]));
      scale = std::max(scale, std::abs(alpha[i]));
    }
    ASSERT_GT(scale, 100.0);
    EXPECT_LT(worst / scale, 1e-6) << "dt = " << dt;
  }
}

// A 5 cm water layer in a tank 5 cm wide; `fluid_keys` end the fluid section (from line 11).
std::string water_layer_scene(const std::string& fluid_keys) {
  return R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.05, 0.1]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.05, 0.05]}
)" + fluid_keys;
}

// A porous zone of porosity 1 resists nothing: said at start.
TEST(SceneSetup, PorousZoneOfPorosityOneIsAWarning) {
  const auto solver = solver_from(
      water_layer_scene(
          "  porous_zones:\n    - {min: [0, 0], max: [0.05, 0.02], porosity: 1.0, d50: 0.01}\n"),
      "zone.yaml");
  bool warned = false;
  for (const auto& t : solver.active_terms())
    warned = warned || t.find("WARNING: every fluid.porous_zones entry has porosity 1") == 0;
  EXPECT_TRUE(warned);
}

// A solid wider than the fluid's spacing breaks the unresolved coupling's assumption: a NOTE up
// to twice the spacing, a WARNING beyond, each naming the widest solid and the spacing.
TEST(SceneSetup, ASolidWiderThanTheFluidSpacingIsSaid) {
  auto solver =
      solver_from(water_layer_scene("  interaction: {drag: ergun_wen_yu, buoyancy: archimedes}\n"),
                  "bead.yaml");
  const auto said = [&](double diameter) {
    SolidSample<2> beads;
    beads.id = {3, 7};
    beads.position = {Vec<2>(0.01, 0.02), Vec<2>(0.03, 0.02)};
    beads.velocity = {Vec<2>::Zero(), Vec<2>::Zero()};
    beads.diameter = {0.004, diameter};
    beads.density = {2500, 2500};
    solver.set_solids(beads);
    std::string out;
    for (const auto& t : solver.active_terms())
      if (t.find("fluid particle spacings wide") != std::string::npos) out = t;
    return out;
  };
  EXPECT_EQ(said(0.005), "") << "a solid as wide as the spacing is what the model assumes";
  const std::string note = said(0.0075);
  EXPECT_EQ(note.rfind("NOTE: solid id 7 is 1.5 fluid particle spacings wide", 0), 0u) << note;
  const std::string warning = said(0.015);
  EXPECT_EQ(warning.rfind("WARNING: solid id 7 is 3 fluid particle spacings wide", 0), 0u)
      << warning;
  EXPECT_NE(warning.find("fluid.particle_spacing: 0.005"), std::string::npos) << warning;
}

// A zone's porosity averages over every combination of the earlier zones it overlaps: more
// than 8 is refused at the zones' key, before any particle is made.
TEST(SceneSetup, RefusesAZoneOverlappingMoreThanEightEarlierOnes) {
  const auto same_zone_times = [](int count) {  // `count` zones over the same box
    std::string zones = "  porous_zones:\n";
    for (int k = 0; k < count; ++k)
      zones += "    - {min: [0, 0], max: [0.05, 0.02], porosity: 0.5, d50: 0.01}\n";
    return water_layer_scene(zones);
  };
  try {
    solver_from(same_zone_times(10), "zones.yaml");
    ADD_FAILURE() << "ten overlapping zones accepted";
  } catch (const IsphError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("zones.yaml:12:5: key 'fluid.porous_zones'"), std::string::npos) << what;
    EXPECT_NE(what.find("overlaps 9 zones listed before it"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(solver_from(same_zone_times(9), "zones.yaml"));
}

// The conservative momentum exchange rests on antisymmetric pairs and on the solids carrying the
// whole non-fluid share of the pressure force: a fixed porous zone, the corrected gradient or
// another resistance form is refused, naming its key and line.
TEST(SceneSetup, ConservativeExchangeRefusesWhatBreaksIt) {
  const auto scene_with = [](const std::string& extra) {
    return water_layer_scene(
        "  interaction: {drag: blended, buoyancy: archimedes, momentum: conservative}\n" + extra);
  };
  EXPECT_NO_THROW(solver_from(scene_with(""), "ok.yaml"));
  const std::vector<std::pair<std::string, std::string>> refused{
      {"  porous_zones:\n    - {min: [0, 0], max: [0.05, 0.02], porosity: 0.5, d50: 0.01}\n",
       "refused.yaml:13:5: key 'fluid.porous_zones'"},
      {"  pressure_gradient: corrected\n", "refused.yaml:12:22: key 'fluid.pressure_gradient'"},
      {"  resistance: {form: varans}\n", "refused.yaml:12:22: key 'fluid.resistance.form'"},
  };
  for (const auto& [extra, where] : refused) {
    try {
      solver_from(scene_with(extra), "refused.yaml");
      ADD_FAILURE() << "accepted: " << extra;
    } catch (const IsphError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(where), std::string::npos) << what;
      EXPECT_NE(what.find("momentum: conservative"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace cosim::isph
