// Scene checks of the fluid setup that name what is wrong and where.
#include <gtest/gtest.h>

#include <string>

#include "cosim/common/scene_sections.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "cosim/isph/scene_setup.hpp"

namespace cosim::isph {
namespace {

IsphSolver<2> build(const std::string& tank_width) {
  const std::string text = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [)" +
                           tank_width + R"(, 0.1]}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0], max: [)" +
                           tank_width + R"(, 0.05]}
)";
  const auto scene = scene::Scene::parse(
      text, "gap.yaml",
      scene::scene_schema(fluid_section_schema(), scene::unchecked_section("solid")));
  return build_solver<2>(scene);
}

TEST(SceneSetup, RefusesARegionThatLeavesAGapAtASideWall) {
  EXPECT_NO_THROW(build("0.033"));  // 11 spacings
  try {
    build("0.0324");  // 10.8 spacings: a 2.4 mm gap at x = 0.0324
    FAIL() << "the gap was not refused";
  } catch (const IsphError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gap.yaml:10:7: key 'fluid.regions[0]'"), std::string::npos) << what;
    EXPECT_NE(what.find("2.4 mm gap at the wall"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cosim::isph
