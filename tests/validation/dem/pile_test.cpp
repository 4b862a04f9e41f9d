// The angle of repose of glass beads by the fixed-funnel method (configs/validation/dem_pile.yaml):
// beads drain from a funnel onto a pedestal of fixed width; the heap's flanks come to rest at the
// angle of repose, and what overflows falls off the pedestal's edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "../config_scene.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"

namespace {

using namespace cosim::dem;

// Least-squares slope of y over x.
double slope_of(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

struct Heap {
  double left = 0.0, right = 0.0;                   // degrees, slope of each flank
  double apex = 0.0;                                // m above the pedestal
  double packing = 0.0;                             // area fraction of the heap's core
  double kinetic = 0.0;                             // J left at the end
  std::size_t spilled_left = 0, spilled_right = 0;  // beads that fell off each edge
  double angle() const { return 0.5 * (left + right); }
};

// Runs the scene with `edits` until the beads are at rest (at most time.end) and measures the
// heap on the pedestal (geometry.boxes[0]), below the funnel's outlet (geometry.boxes[1]).
Heap pour(const std::vector<std::pair<std::string, std::string>>& edits) {
  const auto scene = cosim::validation::load_config(
      "dem_pile.yaml",
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema()),
      edits);
  auto solver = build_solver<2>(scene);
  const double t_end = scene.root()["time"]["end"].as<double>();
  const unsigned substeps = static_cast<unsigned>(std::ceil(0.05 / solver.stable_dt()));
  while (solver.time() < t_end - 1e-9) {
    solver.advance(0.05, substeps);
    if (solver.time() > 0.5 && solver.energy().kinetic < 1e-8) break;
  }
  Heap heap;
  heap.kinetic = solver.energy().kinetic;
  const auto& p = solver.particles();
  const auto boxes = scene.root()["geometry"]["boxes"];
  const double x0 = boxes[0]["min"][0].as<double>(), x1 = boxes[0]["max"][0].as<double>();
  const double base = boxes[0]["max"][1].as<double>();
  const double outlet = boxes[1]["min"][1].as<double>();
  const double centre = 0.5 * (x0 + x1), half = 0.5 * (x1 - x0);
  double d = 0.0;
  for (double r : p.radius) d += 2.0 * r / static_cast<double>(p.size());
  // The heap's surface: the highest bead top per column one mean diameter wide.
  const std::size_t columns = static_cast<std::size_t>(std::floor(2.0 * half / d));
  const double width = 2.0 * half / static_cast<double>(columns);
  std::vector<double> top(columns, base);
  std::vector<std::size_t> heap_beads;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double x = p.position[k](0) - x0, y = p.position[k](1);
    if (y < base) {
      (x < half ? heap.spilled_left : heap.spilled_right) += 1;
      continue;
    }
    if (x < 0.0 || x >= 2.0 * half || y > outlet) continue;
    heap_beads.push_back(k);
    const std::size_t c = std::min(columns - 1, static_cast<std::size_t>(x / width));
    top[c] = std::max(top[c], y + p.radius[k]);
  }
  // Each flank between 20 % and 90 % of the half-width from the centre.
  std::vector<double> lx, ly, rx, ry;
  for (std::size_t c = 0; c < columns; ++c) {
    const double x = x0 + (static_cast<double>(c) + 0.5) * width - centre;
    if (std::abs(x) < 0.2 * half || std::abs(x) > 0.9 * half) continue;
    (x < 0 ? lx : rx).push_back(std::abs(x));
    (x < 0 ? ly : ry).push_back(top[c]);
  }
  heap.left = degrees(std::atan(-slope_of(lx, ly)));
  heap.right = degrees(std::atan(-slope_of(rx, ry)));
  heap.apex = *std::max_element(top.begin(), top.end()) - base;
  // Area fraction of the core, sampled on points d/10 apart: the middle half of the pedestal,
  // from d/2 above it to half the apex height.
  const double step = 0.1 * d, y0 = base + 0.5 * d, y1 = base + 0.5 * heap.apex;
  std::size_t covered = 0, points = 0;
  for (double x = centre - 0.5 * half; x < centre + 0.5 * half; x += step) {
    for (double y = y0; y < y1; y += step) {
      ++points;
      for (std::size_t k : heap_beads) {
        const double dx = x - p.position[k](0), dy = y - p.position[k](1);
        if (dx * dx + dy * dy < p.radius[k] * p.radius[k]) {
          ++covered;
          break;
        }
      }
    }
  }
  heap.packing = points > 0 ? static_cast<double>(covered) / static_cast<double>(points) : 0.0;
  std::printf(
      "pile%s: angle of repose %.1f degrees (left flank %.1f, right %.1f), apex %.1f d above the "
      "pedestal, core packing fraction %.3f (disc area), beads spilled %zu / %zu, kinetic "
      "energy left %.1e J\n",
      edits.empty() ? "" : (" (" + edits.back().second + ")").c_str(), heap.angle(), heap.left,
      heap.right, heap.apex / d, heap.packing, heap.spilled_left, heap.spilled_right, heap.kinetic);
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
    EXPECT_GT(h->spilled_left, 10u);
    EXPECT_GT(h->spilled_right, 10u);
    EXPECT_GT(h->packing, 0.75);  // a random packing of discs, about 0.82
    EXPECT_LT(h->packing, 0.91);  // hexagonal: 0.907
  }
  EXPECT_GT(angle, 5.0) << "no heap";
  EXPECT_GT(rough.angle(), angle + 4.0) << "friction does not steepen the heap";
}

}  // namespace
