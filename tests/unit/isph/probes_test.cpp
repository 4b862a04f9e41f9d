// The fluid's probes on a still column (the hydrostatic validation scene, run 0.3 s): each
// reads what hydrostatics says, and a point outside the water reads empty.
#include "cosim/isph/probes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver_from_text.hpp"

using namespace cosim;
using namespace cosim::isph;

namespace {

constexpr double kDepth = 0.2, kRho = 1000.0, kG = 9.81, kDx = 0.005;

const char* kColumn = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.3, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.3]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.1, 0.2]}
)";

probes::Probe probe(probes::Kind kind, std::vector<double> position,
                    std::vector<double> direction = {}, std::string target = "") {
  probes::Probe p;
  p.kind = kind;
  p.position = std::move(position);
  p.direction = std::move(direction);
  p.target = std::move(target);
  return p;
}

class StillColumn : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    column_ = new IsphSolver<2>(solver_from(kColumn, "column.yaml"));
    std::vector<probes::Probe> faces;
    for (const char* face : {"tank.x_min", "tank.x_max", "tank.y_min", "tank.y_max"})
      faces.push_back(probe(probes::Kind::Force, {}, {}, face));
    track_probed_walls(*column_, faces);
    while (column_->time() < 0.3 - 1e-12) column_->step(std::min(2e-3, column_->stable_dt()));
  }
  static void TearDownTestSuite() { delete column_; }
  static double read(const probes::Probe& p) { return measure_probe(*column_, p).front(); }
  static IsphSolver<2>* column_;
};
IsphSolver<2>* StillColumn::column_ = nullptr;

}  // namespace

// Within 1 % of rho g H from the floor's face to just below the surface, at the column's
// middle and one spacing from a side wall.
TEST_F(StillColumn, PressureIsHydrostatic) {
  const double scale = kRho * kG * kDepth;
  for (double x : {0.05, kDx}) {
    for (double y = 0.0; y <= 0.18 + 1e-9; y += 0.02) {
      const double p = read(probe(probes::Kind::Pressure, {x, y}));
      EXPECT_NEAR(p, kRho * kG * (kDepth - y), 0.01 * scale) << "at x = " << x << ", y = " << y;
    }
  }
}

// A sensor 2 cm wide on the side wall reads the mean of the linear pressure over it, the
// pressure at its centre; one across the surface the mean over its wet half and its dry half,
// rho g (h/2)^2 / (2 h) for a width h centred on the surface.
TEST_F(StillColumn, SensorOnTheWallReadsItsMeanPressure) {
  auto sensor = [](double y, double width) {
    auto p = probe(probes::Kind::Pressure, {0.1, y}, {-1.0, 0.0});
    p.diameter = width;
    return read(p);
  };
  const double scale = kRho * kG * kDepth;
  for (double y : {0.02, 0.1, 0.17})
    EXPECT_NEAR(sensor(y, 0.02), kRho * kG * (kDepth - y), 0.01 * scale) << "at y = " << y;
  const double across = sensor(kDepth, 0.04);
  std::printf("sensor across the surface: %.2f Pa, hydrostatic %.2f Pa\n", across,
              kRho * kG * 0.02 * 0.02 / 2 / 0.04);
  EXPECT_NEAR(across, kRho * kG * 0.02 * 0.02 / 2 / 0.04, 0.01 * scale);
  EXPECT_TRUE(std::isnan(sensor(0.28, 0.02)));  // dry
}

TEST_F(StillColumn, WaterLevelIsTheDepthWithinHalfASpacing) {
  for (double x : {0.05, 0.5 * kDx, 0.1 - 0.5 * kDx}) {
    EXPECT_NEAR(read(probe(probes::Kind::WaterLevel, {x, 0.0}, {0.0, 1.0})), kDepth, 0.5 * kDx)
        << "at x = " << x;
  }
  // From a foot raised into the water, the height above it; from one in the air, dry.
  EXPECT_NEAR(read(probe(probes::Kind::WaterLevel, {0.05, 0.05}, {0.0, 1.0})), kDepth - 0.05,
              0.5 * kDx);
  EXPECT_EQ(read(probe(probes::Kind::WaterLevel, {0.05, 0.25}, {0.0, 1.0})), 0.0);
}

TEST_F(StillColumn, PointsOutsideTheWaterReadEmpty) {
  EXPECT_TRUE(std::isnan(read(probe(probes::Kind::Pressure, {0.05, 0.25}))));
  EXPECT_TRUE(std::isnan(read(probe(probes::Kind::Pressure, {0.05, -0.05}))));  // in the floor
  const auto v = measure_probe(*column_, probe(probes::Kind::Velocity, {0.05, 0.25}));
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(std::isnan(v[0]) && std::isnan(v[1]));
  // Inside, the still water's speed (well below 1 mm/s).
  const auto inside = measure_probe(*column_, probe(probes::Kind::Velocity, {0.05, 0.1}));
  EXPECT_LT(std::hypot(inside[0], inside[1]), 1e-3);
}

// The column's top and its side against the wall, to half a spacing.
TEST_F(StillColumn, FrontIsTheWatersFurthestEdge) {
  EXPECT_NEAR(read(probe(probes::Kind::Front, {}, {0.0, 1.0}, "fluid")), kDepth, 0.5 * kDx);
  EXPECT_NEAR(read(probe(probes::Kind::Front, {}, {1.0, 0.0}, "fluid")), 0.1, 0.5 * kDx);
}

// The walls carry the water's weight, rho g H W per unit depth, downwards: the floor all of it,
// each side wall rho g H^2 / 2 outwards, the lid nothing.
TEST_F(StillColumn, ForceOnTheWallsIsTheWeight) {
  auto force = [](const char* on) {
    const auto f = measure_probe(*column_, probe(probes::Kind::Force, {}, {}, on));
    EXPECT_EQ(f.size(), 2u);
    return Eigen::Vector2d(f[0], f[1]);
  };
  const double weight = kRho * kG * kDepth * 0.1, side = 0.5 * kRho * kG * kDepth * kDepth;
  const Eigen::Vector2d all = force("walls");
  EXPECT_NEAR(all.y(), -weight, 0.01 * weight);
  EXPECT_NEAR(all.x(), 0.0, 0.01 * weight);
  EXPECT_NEAR(force("tank.y_min").y(), -weight, 0.01 * weight);
  EXPECT_NEAR(force("tank.x_min").x(), -side, 0.02 * side);
  EXPECT_NEAR(force("tank.x_max").x(), side, 0.02 * side);
  EXPECT_EQ(force("tank.y_max").norm(), 0.0);
  // The faces together are the whole.
  const Eigen::Vector2d faces =
      force("tank.x_min") + force("tank.x_max") + force("tank.y_min") + force("tank.y_max");
  EXPECT_NEAR((faces - all).norm(), 0.0, 1e-9 * weight);
}

// A block on the floor under 0.1 m of still water, 0.06 m wide and 0.04 m tall: the water
// presses it down by the weight of the water above it, rho g (H - h) w (its underside is on
// the floor, not wetted), and its sides' pressures cancel.
TEST(FluidProbes, ForceOnABoxOnTheFloor) {
  auto fluid = solver_from(R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.3, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.2, 0.15]}
  boxes:
    - {min: [0.07, 0.0], max: [0.13, 0.04]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.07, 0.1]}
    - {min: [0.13, 0], max: [0.2, 0.1]}
    - {min: [0.07, 0.04], max: [0.13, 0.1]}
)",
                           "block.yaml");
  const auto block = probe(probes::Kind::Force, {}, {}, "boxes.0");
  track_probed_walls(fluid, {block});
  while (fluid.time() < 0.3 - 1e-12) fluid.step(std::min(2e-3, fluid.stable_dt()));
  const auto f = measure_probe(fluid, block);
  const double load = kRho * kG * (0.1 - 0.04) * 0.06;
  std::printf("block: force (%.3f, %.3f) N/m, rho g (H - h) w = %.3f N/m\n", f[0], f[1], load);
  EXPECT_NEAR(f[1], -load, 0.03 * load);
  EXPECT_NEAR(f[0], 0.0, 0.03 * load);
}

// A gate and a fixed box in one tank, the water moving past both: the force on the moving walls
// is the gate's alone (the box's viscous and keep-out shares are not in it), and the walls one
// by one make the whole.
TEST(FluidProbes, TheMovingWallsForceIsTheGatesAlone) {
  auto fluid = solver_from(R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.3, 0.15]}
  gate: {min: [0.1, 0.0], max: [0.115, 0.12], velocity: [0, 0.5]}
  boxes:
    - {min: [0.2, 0.0], max: [0.22, 0.03]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.1, 0.1]}
)",
                           "gate_and_box.yaml");
  const std::vector<WallTarget> walls = {
      {WallTarget::Kind::Box, 0},      {WallTarget::Kind::Box, 1},
      {WallTarget::Kind::TankFace, 0}, {WallTarget::Kind::TankFace, 1},
      {WallTarget::Kind::TankFace, 2}, {WallTarget::Kind::TankFace, 3}};
  fluid.track_forces_on(walls);
  double largest_on_box = 0.0;
  while (fluid.time() < 0.1 - 1e-12) {
    fluid.step(std::min(1e-3, fluid.stable_dt()));
    const auto& st = fluid.last_stats();
    const auto& tracked = fluid.tracked_wall_forces();
    const Eigen::Vector2d moving(st.moving_wall_force[0], st.moving_wall_force[1]);
    const Eigen::Vector2d all(st.wall_force[0], st.wall_force[1]);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const auto& f : tracked) sum += f;
    EXPECT_NEAR((tracked[0] - moving).norm(), 0.0, 1e-9 * (1.0 + moving.norm()));
    EXPECT_NEAR((sum - all).norm(), 0.0, 1e-9 * (1.0 + all.norm()));
    largest_on_box = std::max(largest_on_box, tracked[1].norm());
  }
  EXPECT_GT(largest_on_box, 0.0) << "the water never reached the box";
}
