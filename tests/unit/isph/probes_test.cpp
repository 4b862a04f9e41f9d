// The fluid's probes on a still column (the hydrostatic validation scene, run 0.3 s): each
// reads what hydrostatics says, and a point outside the water reads empty.
#include "cosim/isph/probes.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

// The walls carry the water's weight, rho g H W per unit depth, downwards.
TEST_F(StillColumn, ForceOnTheWallsIsTheWeight) {
  const auto f = measure_probe(*column_, probe(probes::Kind::Force, {}, {}, "walls"));
  ASSERT_EQ(f.size(), 2u);
  const double weight = kRho * kG * kDepth * 0.1;
  EXPECT_NEAR(f[1], -weight, 0.01 * weight);
  EXPECT_NEAR(f[0], 0.0, 0.01 * weight);
}
