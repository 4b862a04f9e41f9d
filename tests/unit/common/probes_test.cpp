// The probes section of a scene and the measurements cosim makes on the beads.
#include "cosim/common/probes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cosim/common/scene.hpp"
#include "cosim/orchestrator/run.hpp"

using namespace cosim;

namespace {

const char* kScene = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 0.001}
geometry:
  tank: {min: [0, 0], max: [0.3, 0.2]}
  gate: {min: [0.1, 0], max: [0.11, 0.2], velocity: [0, 0.5]}
fluid:
  executable: isph
  particle_spacing: 0.01
  regions:
    - {min: [0, 0], max: [0.1, 0.1]}
)";

// The same with beads.
const std::string kCoupled = std::string(kScene) + R"(solid:
  executable: dem
  particles:
    - {id: 1, position: [0.2, 0.05], diameter: 0.002, density: 2500}
)";

scene::Scene with_probes(const std::string& probes, const std::string& base = kScene) {
  return scene::Scene::parse(base + "probes:\n" + probes, "probes.yaml",
                             orchestrator::full_scene_schema());
}

// The single issue of a scene that is refused.
scene::SceneIssue refusal(const std::string& probes, const std::string& base = kScene) {
  try {
    with_probes(probes, base);
  } catch (const scene::SceneError& e) {
    EXPECT_EQ(e.issues().size(), 1u) << e.what();
    return e.issues().front();
  }
  ADD_FAILURE() << "the probes were accepted:\n" << probes;
  return {};
}

probes::Beads beads_of(const std::vector<std::array<double, 2>>& centres, double diameter) {
  probes::Beads beads;
  for (const auto& c : centres) {
    beads.coordinate[0].push_back(c[0]);
    beads.coordinate[1].push_back(c[1]);
    beads.diameter.push_back(diameter);
  }
  return beads;
}

}  // namespace

TEST(Probes, SceneListsThemInOrderWithTheirOwners) {
  const auto scene = with_probes(R"(  - {name: gauge, kind: water_level, position: [0.05, 0]}
  - {name: load, kind: force, wall: gate, interval: 0.01}
  - {name: run-out, kind: front, of: beads, direction: [2, 0]}
)",
                                 kCoupled);
  const auto list = probes::probes_of(scene.root());
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].name, "gauge");
  EXPECT_EQ(list[0].direction, (std::vector<double>{0.0, 1.0}));  // up: against gravity
  EXPECT_DOUBLE_EQ(list[0].interval, 0.0);
  EXPECT_TRUE(probes::measured_by_fluid(list[0]) && !probes::measured_by_solid(list[0]));
  EXPECT_EQ(list[1].target, "gate");
  EXPECT_DOUBLE_EQ(list[1].interval, 0.01);
  EXPECT_TRUE(probes::measured_by_fluid(list[1]) && probes::measured_by_solid(list[1]));
  EXPECT_EQ(list[2].direction, (std::vector<double>{1.0, 0.0}));  // normalized
  EXPECT_TRUE(probes::measured_from_solid_state(list[2]) && !probes::measured_by_fluid(list[2]));
  EXPECT_EQ(probes::value_count(list[1].kind, 2), 2u);
  EXPECT_EQ(probes::value_count(list[0].kind, 3), 1u);
}

TEST(Probes, RefusesWhatAKindCannotUse) {
  auto issue = refusal("  - {name: p, kind: pressure}\n");
  EXPECT_EQ(issue.key, "probes[0].position");
  EXPECT_NE(issue.message.find("required for a pressure probe"), std::string::npos);
  issue = refusal("  - {name: p, kind: pressure, position: [0.05, 0.05], wall: gate}\n");
  EXPECT_EQ(issue.key, "probes[0].wall");
  EXPECT_NE(issue.message.find("does not apply to a pressure probe"), std::string::npos);
  issue = refusal("  - {name: f, kind: front, of: fluid}\n");
  EXPECT_EQ(issue.key, "probes[0].direction");
  issue = refusal("  - {name: f, kind: front, of: fluid, direction: [0, 0]}\n");
  EXPECT_EQ(issue.key, "probes[0].direction");
  issue = refusal("  - {name: 'a b', kind: force, wall: walls}\n");
  EXPECT_EQ(issue.key, "probes[0].name");
  issue = refusal("  - {name: p, kind: presure, position: [0.05, 0.05]}\n");
  EXPECT_EQ(issue.key, "probes[0].kind");
  EXPECT_EQ(issue.line, 13);  // the probe's own line
}

TEST(Probes, RefusesWhatTheSceneCannotMeasure) {
  auto issue = refusal(R"(  - {name: p, kind: pressure, position: [0.05, 0.05]}
  - {name: p, kind: velocity, position: [0.05, 0.05]}
)");
  EXPECT_EQ(issue.key, "probes[1].name");
  EXPECT_NE(issue.message.find("names two probes"), std::string::npos);
  issue = refusal("  - {name: bed, kind: bed_height, position: [0.05, 0]}\n");
  EXPECT_NE(issue.message.find("no 'solid' section"), std::string::npos);
  std::string no_gate = kScene;
  no_gate.erase(no_gate.find("  gate:"), no_gate.find("fluid:") - no_gate.find("  gate:"));
  issue = refusal("  - {name: load, kind: force, wall: gate}\n", no_gate);
  EXPECT_EQ(issue.key, "probes[0].wall");
  EXPECT_NE(issue.message.find("no geometry.gate"), std::string::npos);
  issue = refusal("  - {name: load, kind: force, wall: tank.z_max}\n");
  EXPECT_NE(issue.message.find("2D tank has no z faces"), std::string::npos);
  issue = refusal("  - {name: load, kind: force, wall: boxes.0}\n");
  EXPECT_NE(issue.message.find("the scene has 0 geometry.boxes"), std::string::npos);
  issue = refusal("  - {name: load, kind: force, wall: tank.left}\n");
  EXPECT_EQ(issue.key, "probes[0].wall");
  EXPECT_NE(issue.message.find("is no wall"), std::string::npos);
  issue = refusal("  - {name: s, kind: pressure, position: [0.05, 0.05], diameter: 0.01}\n");
  EXPECT_EQ(issue.key, "probes[0].position");
  EXPECT_NE(issue.message.find("sits on the face of a wall"), std::string::npos);
  issue = refusal("  - {name: s, kind: velocity, position: [0.3, 0.05], diameter: 0.01}\n");
  EXPECT_EQ(issue.key, "probes[0].diameter");
  // On the tank's far wall: its normal points back into the water.
  const auto sensor = probes::probes_of(
      with_probes("  - {name: s, kind: pressure, position: [0.3, 0.05], diameter: 0.01}\n").root());
  EXPECT_EQ(sensor[0].direction, (std::vector<double>{-1.0, 0.0}));
  EXPECT_DOUBLE_EQ(sensor[0].diameter, 0.01);
  EXPECT_EQ(probes::force_target("tank.y_max").axis, 1);
  EXPECT_TRUE(probes::force_target("tank.y_max").max);
  EXPECT_EQ(probes::force_target("boxes.12").box, 12);
}

// A heap of four touching beads and one thrown ahead on its own: the front is the leading edge
// of the heap's furthest bead (two others within 1.5 d of it), the lone bead does not count.
TEST(Probes, BeadFrontIgnoresALoneBead) {
  const double d = 0.002;
  const auto beads =
      beads_of({{0.010, 0.001}, {0.012, 0.001}, {0.014, 0.001}, {0.012, 0.003}, {0.030, 0.001}}, d);
  EXPECT_DOUBLE_EQ(probes::bead_front(beads, {1.0, 0.0}), 0.014 + 0.5 * d);
  EXPECT_DOUBLE_EQ(probes::bead_front(beads, {-1.0, 0.0}), -0.010 + 0.5 * d);  // the back edge
  EXPECT_TRUE(std::isnan(probes::bead_front(beads_of({{0.0, 0.0}}, d), {1.0, 0.0})));
}

// A stack of two beads: a line through their centres leaves the top one at its top; a line
// off the centre by a at its chord's end, sqrt(r^2 - a^2) above the centre; a line that misses
// every bead reads 0.
TEST(Probes, BedHeightIsWhereTheLineLeavesTheHighestBead) {
  const double d = 0.002, r = 0.001;
  const auto beads = beads_of({{0.01, 0.001}, {0.01, 0.003}}, d);
  const std::vector<double> up = {0.0, 1.0};
  EXPECT_DOUBLE_EQ(probes::bed_height(beads, {0.01, 0.0}, up), 0.004);
  EXPECT_NEAR(probes::bed_height(beads, {0.0105, 0.0}, up),
              0.003 + std::sqrt(r * r - 0.0005 * 0.0005), 1e-15);
  EXPECT_NEAR(probes::bed_height(beads, {0.01, 0.001}, up), 0.003, 1e-15);  // from a raised foot
  EXPECT_EQ(probes::bed_height(beads, {0.02, 0.0}, up), 0.0);
}
