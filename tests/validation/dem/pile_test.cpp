// The angle of repose of glass beads by the fixed-funnel method (configs/validation/dem_pile.yaml):
// beads drain from a funnel onto a pedestal of fixed width roughened by a row of fixed beads; the
// heap's flanks come to rest at the angle of repose, and what overflows falls off the edges.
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
  auto solver = build_solver<2>(scene);
  const Heap heap = pour_heap<2>(scene, solver);
  std::printf(
      "pile%s: angle of repose %.1f degrees (left flank %.1f, right %.1f), apex %.1f d above the "
      "pedestal, core packing fraction %.3f (disc area), beads spilled %zu / %zu, kinetic "
      "energy left %.1e J at %.2f s\n",
      edits.empty() ? "" : (" (" + edits.back().second + ")").c_str(), heap.angle(), heap.flanks[0],
      heap.flanks[1], heap.apex / heap.mean_diameter, heap.packing, heap.spilled_low,
      heap.spilled_high, heap.kinetic, heap.time);
  return heap;
}

// The paper's beads on a rough base (a row of fixed beads): the angle is reported against the
// 22-25 degrees of dry glass beads (docs/validation.md); asserted is that a heap at rest forms
// over the whole pedestal and that its flanks stand between 15 and 30 degrees, for two pours.
TEST(Pile, FixedFunnelHeapReportsItsAngle) {
  const Heap first = pour({});
  const Heap second = pour({{"seed: 7", "seed: 8"}});
  const double angle = 0.5 * (first.angle() + second.angle());
  std::printf("pile: mean angle of repose of two pours %.1f degrees\n", angle);
  for (const Heap* h : {&first, &second}) {
    EXPECT_LT(h->kinetic, 1e-6) << "the heap has not come to rest";
    // The heap covers the pedestal: beads spilled over both edges.
    EXPECT_GT(h->spilled_low, 10u);
    EXPECT_GT(h->spilled_high, 10u);
    EXPECT_GT(h->packing, 0.75);  // a random packing of discs, about 0.82
    EXPECT_LT(h->packing, 0.91);  // hexagonal: 0.907
  }
  // A heap: not a monolayer (below 15, the 2D heap on the smooth pedestal: 9-13 degrees), nor
  // a column held up by the funnel.
  EXPECT_GT(angle, 15.0);
  EXPECT_LT(angle, 30.0);
}

}  // namespace
