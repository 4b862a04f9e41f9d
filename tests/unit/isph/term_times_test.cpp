// Effects on demand: a term the scene leaves out is never evaluated (zero calls), one it names
// is evaluated every step, and a term another implies (viscosity by turbulence, porosity by a
// porous zone or by solids) comes with it.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "cosim/common/scene_sections.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "cosim/isph/scene_setup.hpp"

namespace cosim::isph {
namespace {

const char* kBase = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
  GATE
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.05, 0.05]}
  EXTRA
)";

std::map<std::string, std::uint64_t> calls_after_steps(const std::string& extra,
                                                       const std::string& gate = "",
                                                       bool with_solids = false) {
  std::string text = kBase;
  text.replace(text.find("GATE"), 4, gate);
  text.replace(text.find("EXTRA"), 5, extra);
  const auto scene = scene::Scene::parse(
      text, "terms.yaml",
      scene::scene_schema(fluid_section_schema(), scene::unchecked_section("solid")));
  SolidSample<2> solids;
  if (with_solids) {
    solids.id = {1, 2};
    solids.position = {Vec<2>(0.02, 0.01), Vec<2>(0.03, 0.01)};
    solids.velocity = {Vec<2>::Zero(), Vec<2>::Zero()};
    solids.diameter = {2.7e-3, 2.7e-3};
    solids.density = {2500.0, 2500.0};
  }
  auto solver = build_solver<2>(scene, solids);
  for (int k = 0; k < 3; ++k) {
    solver.set_solids(solids);
    solver.step(1e-3);
  }
  std::map<std::string, std::uint64_t> calls;
  for (const auto& e : solver.term_times().entries()) calls[e.name] = e.calls;
  return calls;
}

void expect_exactly(const std::map<std::string, std::uint64_t>& calls,
                    const std::set<std::string>& named) {
  for (const auto& term : named) {
    EXPECT_EQ(calls.count(term) ? calls.at(term) : 0u, 3u) << term << " should run every step";
  }
  for (const auto& [term, n] : calls) {
    if (!named.count(term))
      ADD_FAILURE() << term << " ran " << n << " times, the scene names it not";
  }
}

// Particle shifting is numerics, part of the default formulation: it runs unless the scene
// sets it to 0; then a bare fluid evaluates nothing optional.
TEST(EffectsOnDemand, ABareFluidEvaluatesNoOptionalTerm) {
  expect_exactly(calls_after_steps("viscosity: false"), {"particle_shifting"});
  expect_exactly(calls_after_steps("viscosity: false\n  shifting: 0"), {});
}

TEST(EffectsOnDemand, EachNamedTermRunsAndNoOther) {
  expect_exactly(calls_after_steps("shifting: 0"), {"viscosity"});
  expect_exactly(calls_after_steps("viscosity: false\n  shifting: 0\n  smagorinsky: 0.12"),
                 {"turbulence", "viscosity"});
  expect_exactly(calls_after_steps("viscosity: false\n  shifting: 0.1"), {"particle_shifting"});
  expect_exactly(calls_after_steps("viscosity: false\n  shifting: 0\n  porous_zones:\n    - "
                                   "{min: [0.02, 0], max: [0.04, 0.05], porosity: 0.4, d50: 0.01}"),
                 {"porosity", "porous_resistance"});
  expect_exactly(
      calls_after_steps("viscosity: false\n  shifting: 0",
                        "gate: {min: [0.06, 0], max: [0.075, 0.08], velocity: [0, 0.68]}"),
      {"moving_walls"});
  // The same box fixed (geometry.boxes): boundary particles, but no moving-wall term.
  expect_exactly(calls_after_steps("viscosity: false\n  shifting: 0",
                                   "boxes: [{min: [0.06, 0], max: [0.075, 0.08]}]"),
                 {});
}

TEST(EffectsOnDemand, SolidsBringPorosityAndTheirForces) {
  expect_exactly(calls_after_steps("viscosity: false\n  shifting: 0\n  interaction: {drag: "
                                   "blended, buoyancy: archimedes}",
                                   "", true),
                 {"porosity", "solid_forces"});
  // Named but without solids to act on: nothing is computed.
  expect_exactly(calls_after_steps("viscosity: false\n  shifting: 0\n  interaction: {drag: "
                                   "blended, buoyancy: archimedes}"),
                 {});
}

}  // namespace
}  // namespace cosim::isph
