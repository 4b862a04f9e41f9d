// The fixed-funnel measurement of the angle of repose, in 2D and 3D (configs/validation/
// dem_pile*.yaml): beads drain from a funnel onto a pedestal, geometry.boxes[0], below the
// funnel's outlet, geometry.boxes[1]; the flanks of the heap on the pedestal come to rest at the
// angle of repose. Shared by validation.dem.Pile and bench/dem_pile.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "cosim/common/cell_grid.hpp"
#include "cosim/common/scene.hpp"
#include "cosim/dem/dem_solver.hpp"

namespace cosim::validation {

struct Heap {
  std::vector<double> flanks;  // degrees: the slope of each flank (2 in 2D, 4 in 3D)
  double apex = 0.0;           // m above the pedestal
  double mean_diameter = 0.0;  // m
  double packing = 0.0;        // area (2D) or volume (3D) fraction of the heap's core
  double kinetic = 0.0;        // J left at the end
  std::size_t spilled_low = 0, spilled_high = 0;  // beads off the pedestal's edges along x
  double time = 0.0;                              // s simulated
  double angle() const {
    double sum = 0.0;
    for (double f : flanks) sum += f;
    return flanks.empty() ? 0.0 : sum / static_cast<double>(flanks.size());
  }
};

namespace heap_detail {

// Least-squares slope of y over x.
inline double slope_of(const std::vector<double>& x, const std::vector<double>& y) {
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

}  // namespace heap_detail

// Measures the heap of `solver`'s beads on the scene's pedestal; the vertical is the last axis.
template <int D>
Heap measure_heap(const scene::Scene& scene, const dem::DemSolver<D>& solver) {
  Heap heap;
  heap.kinetic = solver.energy().kinetic;
  heap.time = solver.time();
  const auto& p = solver.particles();
  const auto boxes = scene.root()["geometry"]["boxes"];
  const Vec<D> lo = scene::as_vec<D>(boxes[0]["min"]), hi = scene::as_vec<D>(boxes[0]["max"]);
  const int up = D - 1;
  const double outlet = boxes[1]["min"][up].as<double>();
  const Vec<D> centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  // The heap stands on the pedestal's top, or on the fixed beads that roughen it.
  double base = hi(up);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.fixed[k] && p.position[k](up) > hi(up))
      base = std::max(base, p.position[k](up) + p.radius[k]);
  }
  double d = 0.0;
  for (double r : p.radius) d += 2.0 * r / static_cast<double>(p.size());
  heap.mean_diameter = d;
  std::vector<std::size_t> on_pedestal;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec<D>& x = p.position[k];
    if (p.fixed[k]) continue;
    if (x(up) < hi(up)) {
      (x(0) < centre(0) ? heap.spilled_low : heap.spilled_high) += 1;
      continue;
    }
    bool over = x(up) < outlet;
    for (int a = 0; a < up; ++a) over = over && std::abs(x(a) - centre(a)) < half(a);
    if (over) on_pedestal.push_back(k);
  }
  // Along each horizontal axis, through the centre (in 3D a strip one diameter wide): the
  // highest bead top per column one diameter wide, and each flank's slope between 20 % and 90 %
  // of the half-width.
  for (int a = 0; a < up; ++a) {
    const std::size_t columns = static_cast<std::size_t>(std::floor(2.0 * half(a) / d));
    const double width = 2.0 * half(a) / static_cast<double>(columns);
    std::vector<double> top(columns, base);
    for (std::size_t k : on_pedestal) {
      const Vec<D>& x = p.position[k];
      bool in_strip = true;
      for (int b = 0; b < up; ++b)
        in_strip = in_strip && (b == a || std::abs(x(b) - centre(b)) < d);
      if (!in_strip) continue;
      const std::size_t c = std::min(columns - 1, static_cast<std::size_t>((x(a) - lo(a)) / width));
      top[c] = std::max(top[c], x(up) + p.radius[k]);
    }
    for (const double side : {-1.0, 1.0}) {
      std::vector<double> distance, height;
      for (std::size_t c = 0; c < columns; ++c) {
        const double x = side * (lo(a) + (static_cast<double>(c) + 0.5) * width - centre(a));
        if (x < 0.2 * half(a) || x > 0.9 * half(a)) continue;
        distance.push_back(x);
        height.push_back(top[c]);
      }
      heap.flanks.push_back(distance.size() < 3
                                ? 0.0
                                : std::atan(-heap_detail::slope_of(distance, height)) * 180.0 /
                                      std::numbers::pi);
    }
    heap.apex = std::max(heap.apex, *std::max_element(top.begin(), top.end()) - base);
  }
  // Solid fraction of the core, sampled on points d/10 (2D) or d/5 (3D) apart: the middle half
  // of the pedestal, from d/2 above it to half the apex height.
  std::vector<Vec<D>> centres;
  double r_max = 0.0;
  for (std::size_t k : on_pedestal) {
    centres.push_back(p.position[k]);
    r_max = std::max(r_max, p.radius[k]);
  }
  if (centres.empty()) return heap;
  CellGrid<D> grid;
  grid.build(centres, 2.0 * r_max);
  const double step = (D == 2 ? 0.1 : 0.2) * d;
  Vec<D> from, to;
  for (int a = 0; a < up; ++a) {
    from(a) = centre(a) - 0.5 * half(a);
    to(a) = centre(a) + 0.5 * half(a);
  }
  from(up) = base + 0.5 * d;
  to(up) = base + 0.5 * heap.apex;
  std::size_t covered = 0, points = 0;
  Eigen::Array<long, D, 1> n;
  for (int a = 0; a < D; ++a) n(a) = std::max(0L, static_cast<long>((to(a) - from(a)) / step));
  for (long k = 0; k < n.prod(); ++k) {
    long rest = k;
    Vec<D> x;
    for (int a = 0; a < D; ++a) {
      x(a) = from(a) + (static_cast<double>(rest % n(a)) + 0.5) * step;
      rest /= n(a);
    }
    ++points;
    bool inside = false;
    grid.for_each_near(x, [&](int j) {
      const double r = p.radius[on_pedestal[static_cast<std::size_t>(j)]];
      inside = inside || (x - centres[static_cast<std::size_t>(j)]).squaredNorm() < r * r;
    });
    covered += inside;
  }
  heap.packing = points > 0 ? static_cast<double>(covered) / static_cast<double>(points) : 0.0;
  return heap;
}

// Runs the scene until the beads are at rest (after 0.5 s at least; at most to time.end) and
// measures the heap.
template <int D>
Heap pour_heap(const scene::Scene& scene, dem::DemSolver<D>& solver) {
  const double t_end = scene.root()["time"]["end"].as<double>();
  const unsigned substeps = static_cast<unsigned>(std::ceil(0.05 / solver.stable_dt()));
  while (solver.time() < t_end - 1e-9) {
    solver.advance(0.05, substeps);
    if (solver.time() > 0.5 && solver.energy().kinetic < 1e-8) break;
  }
  return measure_heap<D>(scene, solver);
}

}  // namespace cosim::validation
