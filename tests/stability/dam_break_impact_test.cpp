// Hard case: the dam break of configs/validation/isph_dam_break.yaml run on until the surge has
// hit the far wall, run up it and overturned (0.6 s). Every step: no value is NaN or infinite
// (the solver checks), no particle leaves the tank, the interior density error (volume) stays
// within 1 %, and the mechanical energy stays bounded: gravity is the only source and the walls
// are fixed, so the energy may rise above its start only by the scheme's own error.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cosim/isph/scene_setup.hpp"
#include "hard_case.hpp"

namespace {

using namespace cosim;

struct ImpactRun {
  double worst_density = 0.0, worst_rise = 0.0, x_max = 0.0;
};

ImpactRun run_impact(const validation::SceneEdits& keys, const char* name) {
  validation::SceneEdits edits = {{"end: 0.28", "end: 0.6"}};
  edits.insert(edits.end(), keys.begin(), keys.end());
  const auto scene = validation::load_config(
      "isph_dam_break.yaml",
      scene::scene_schema(isph::fluid_section_schema(), scene::unchecked_section("solid")), edits);
  auto fluid = isph::build_solver<2>(scene);
  const auto& p = fluid.particles();
  const double e0 = stability::mechanical_energy(fluid);
  const double releasable = stability::releasable_energy(fluid);
  ImpactRun r;
  while (fluid.time() < 0.6 - 1e-12) {
    fluid.step(std::min(1e-3, fluid.stable_dt()));  // throws on NaN or a particle leaving
    r.worst_density = std::max(r.worst_density, std::abs(fluid.last_stats().density_error_mean));
    r.worst_rise = std::max(r.worst_rise, (stability::mechanical_energy(fluid) - e0) / releasable);
    for (std::size_t i = 0; i < p.fluid_count; ++i) r.x_max = std::max(r.x_max, p.position[i](0));
  }
  std::printf(
      "dam-break impact (%s): front reached x = %.3f m, largest mean density error %.4f, "
      "largest energy rise %.4f of what the column can release\n",
      name, r.x_max, r.worst_density, r.worst_rise);
  EXPECT_GT(r.x_max, 0.59) << "the surge did not reach the far wall: the case tests nothing";
  EXPECT_LT(r.worst_density, 0.01);
  return r;
}

}  // namespace

// On the defaults: the corrected gradient is not a pair force and does not conserve energy
// (docs/fluid.md); bounded at a tenth of what the column can release.
TEST(DamBreak, ImpactOnTheFarWallStaysBounded) {
  EXPECT_LT(run_impact({}, "defaults").worst_rise, 0.1);
}

// With Eq. 14's antisymmetric pair terms the energy rises by no more than 1 %.
TEST(DamBreak, ImpactWithTheSymmetricGradientKeepsItsEnergy) {
  const auto r = run_impact(
      {{"particle_spacing: 0.005", "particle_spacing: 0.005\n  pressure_gradient: symmetric"}},
      "Eq. 14");
  EXPECT_LT(r.worst_rise, 0.01);
}
