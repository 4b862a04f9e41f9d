// The angle of repose of glass beads by the fixed-funnel method (configs/validation/dem_pile.yaml):
// beads drain from a funnel onto a pedestal of fixed width; the heap's flanks come to rest at the
// angle of repose, and what overflows falls off the pedestal's edges.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "../config_scene.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"
#include "heap.hpp"

namespace {

using namespace cosim::dem;
using cosim::validation::Heap;
using cosim::validation::pour_heap;

// Runs the 2D scene with `edits` and prints what the heap measures.
Heap pour(const std::vector<std::pair<std::string, std::string>>& edits) {
  const auto scene = cosim::validation::load_config(
      "dem_pile.yaml",
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema()),
      edits);
  const Heap heap = pour_heap<2>(scene, build_solver<2>(scene));
  std::printf(
      "pile%s: angle of repose %.1f degrees (left flank %.1f, right %.1f), apex %.1f d above the "
      "pedestal, core packing fraction %.3f (disc area), beads spilled %zu / %zu, kinetic "
      "energy left %.1e J at %.2f s\n",
      edits.empty() ? "" : (" (" + edits.back().second + ")").c_str(), heap.angle(), heap.flanks[0],
      heap.flanks[1], heap.apex / heap.mean_diameter, heap.packing, heap.spilled_low,
      heap.spilled_high, heap.kinetic, heap.time);
  return heap;
}

// The paper's beads: the angle is reported against the 22-25 degrees of dry glass beads
// (docs/validation.md: below it, mu = 0.2 is a slippery glass); asserted is that a heap at rest
// forms over the whole pedestal, and that more friction makes it steeper, as it does in
// experiments and simulations (Zhou et al. 2001): mu 0.5 with rolling friction 0.1.
TEST(Pile, FixedFunnelHeapReportsItsAngle) {
  const Heap first = pour({});
  const Heap second = pour({{"seed: 7", "seed: 8"}});
  const Heap rough =
      pour({{"friction: 0.2, rolling_friction: 0.05", "friction: 0.5, rolling_friction: 0.1"}});
  const double angle = 0.5 * (first.angle() + second.angle());
  std::printf("pile: mean angle of repose of two pours %.1f degrees; with mu = 0.5: %.1f\n", angle,
              rough.angle());
  for (const Heap* h : {&first, &second, &rough}) {
    EXPECT_LT(h->kinetic, 1e-6) << "the heap has not come to rest";
    // The heap covers the pedestal: beads spilled over both edges.
    EXPECT_GT(h->spilled_low, 10u);
    EXPECT_GT(h->spilled_high, 10u);
    EXPECT_GT(h->packing, 0.75);  // a random packing of discs, about 0.82
    EXPECT_LT(h->packing, 0.91);  // hexagonal: 0.907
  }
  EXPECT_GT(angle, 5.0) << "no heap";
  EXPECT_GT(rough.angle(), angle + 4.0) << "friction does not steepen the heap";
}

}  // namespace
