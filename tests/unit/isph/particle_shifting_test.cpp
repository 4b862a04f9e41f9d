// Particle shifting (particle_shifting.hpp) on hand-made lattices: it restores a displaced
// particle and the shear mode of a square lattice (the mode the SPH kernel's own concentration
// gradient amplifies), it is zero on a flat free surface at rest, it moves a rate of the flow's
// own step, and in the solver it leaves still water still at small steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cosim/isph/particle_shifting.hpp"
#include "solver_from_text.hpp"

namespace cosim::isph {
namespace {

constexpr double dx = 0.01;

// A block of nx x ny lattice points (spacing dx, volume dx^2 each), all fluid; the top row is
// free surface when `surface`. Neighbours by brute force with the fluid's Wendland kernel.
struct Lattice {
  FluidParticles<2> p;
  NeighbourList<2> nbrs;
  std::vector<double> volume;
  Kernel<2> kernel{KernelType::WendlandC2, 1.3 * dx};
  int nx, ny;

  Lattice(int columns, int rows, bool surface) : nx(columns), ny(rows) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        p.add(static_cast<std::uint64_t>(j * nx + i), Vec<2>(i * dx, j * dx), Vec<2>::Zero(),
              1000.0 * dx * dx);
    p.fluid_count = p.size();
    if (surface)
      for (int i = 0; i < nx; ++i) p.free_surface[static_cast<std::size_t>((ny - 1) * nx + i)] = 1;
    volume.assign(p.size(), dx * dx);
  }
  std::size_t at(int i, int j) const { return static_cast<std::size_t>(j * nx + i); }
  void find_neighbours() {
    nbrs = {};
    nbrs.start.push_back(0);
    for (std::size_t a = 0; a < p.size(); ++a) {
      for (std::size_t b = 0; b < p.size(); ++b) {
        const Vec<2> r = p.position[a] - p.position[b];
        const double d = r.norm();
        if (a == b || d >= kernel.support()) continue;
        nbrs.index.push_back(static_cast<int>(b));
        nbrs.r.push_back(r);
        nbrs.w.push_back(kernel.w(d));
        nbrs.f.push_back(kernel.dw_dr(d) / d);
      }
      nbrs.start.push_back(nbrs.index.size());
    }
  }
  std::vector<Vec<2>> shift(double coefficient, double dt, double flow_step) {
    find_neighbours();
    const ParticleShifting<2> shifting({coefficient, false}, dx, kernel);
    std::vector<Vec<2>> out;
    shifting.compute(p, nbrs, volume, {}, dt, flow_step, out);
    return out;
  }
  bool interior(int i, int j) const { return i >= 3 && i < nx - 3 && j >= 3 && j < ny - 3; }
};

TEST(ParticleShifting, RestoresADisplacedParticle) {
  Lattice l(15, 15, false);
  const Vec<2> offset(0.1 * dx, 0.05 * dx);
  l.p.position[l.at(7, 7)] += offset;
  const auto shift = l.shift(0.25, 1.0, 1.0);
  const Vec<2>& back = shift[l.at(7, 7)];
  EXPECT_LT(back.dot(offset), 0.0) << "the shift does not oppose the displacement";
  EXPECT_LT(back.norm(), offset.norm()) << "the shift overshoots";
}

// Alternate columns displaced along y by +-eps: the shear mode at k = (pi / dx, 0). The
// concentration gradient of the fluid's kernel (h = 1.3 dx) pushes it on (a square lattice is a
// saddle of its C); the shifting kernel (h_s = dx) pulls every interior particle back.
TEST(ParticleShifting, DampsTheShearModeOfASquareLattice) {
  Lattice l(15, 15, false);
  const double eps = 0.02 * dx;
  for (int j = 0; j < l.ny; ++j)
    for (int i = 0; i < l.nx; ++i) l.p.position[l.at(i, j)](1) += (i % 2 ? eps : -eps);
  const auto shift = l.shift(0.25, 1.0, 1.0);
  int checked = 0;
  for (int j = 0; j < l.ny; ++j) {
    for (int i = 0; i < l.nx; ++i) {
      if (!l.interior(i, j)) continue;
      const double displaced = i % 2 ? eps : -eps;
      EXPECT_LT(shift[l.at(i, j)](1) * displaced, 0.0) << "particle (" << i << ", " << j << ")";
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
  // The fluid kernel's own concentration gradient at the same particles points the other way:
  // shifting along -grad C with it would amplify the mode.
  l.find_neighbours();
  const std::size_t c = l.at(7, 7);
  Vec<2> grad_c = Vec<2>::Zero();
  for (std::size_t k = l.nbrs.begin(c); k < l.nbrs.end(c); ++k)
    grad_c += l.volume[l.nbrs.neighbour(k)] * l.nbrs.gradient(k);
  EXPECT_GT(-grad_c(1) * eps, 0.0) << "the fluid kernel's gradient damps the mode after all";
}

// On a lattice at rest with a flat free surface every shift is zero: the band below the surface
// keeps no outward part, and the interior's concentration is uniform.
TEST(ParticleShifting, VanishesOnAFlatSurfaceAtRest) {
  Lattice l(12, 10, true);
  const auto shift = l.shift(0.25, 1.0, 1.0);
  double largest = 0.0;
  for (int j = 3; j < l.ny; ++j)  // the block has no walls: its sides and bottom are left out
    for (int i = 3; i < l.nx - 3; ++i) largest = std::max(largest, shift[l.at(i, j)].norm());
  EXPECT_LT(largest, 1e-12 * dx);
}

// D = A dx^2 per step of the flow's own time scale: a step a tenth of it shifts a tenth as far.
TEST(ParticleShifting, ShiftsAsARateOfTheFlowsOwnStep) {
  Lattice l(15, 15, false);
  l.p.position[l.at(7, 7)] += Vec<2>(0.05 * dx, 0.0);
  const double full = l.shift(0.25, 1e-3, 1e-3)[l.at(7, 7)].norm();
  const double tenth = l.shift(0.25, 1e-4, 1e-3)[l.at(7, 7)].norm();
  ASSERT_GT(full, 0.0);
  EXPECT_NEAR(tenth, 0.1 * full, 1e-9 * full);
}

// The largest speed (m/s) of still water 0.045 m deep at dx = 3 mm over 0.03 s of steps of
// 1e-4 s (the bead cloud's tank without its beads).
double still_water_peak_speed(const std::string& shifting) {
  auto solver = solver_from(R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.03, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.099, 0.15]}
fluid:
  executable: isph
  particle_spacing: 0.003
)" + shifting + R"(
  regions:
    - {min: [0, 0], max: [0.099, 0.045]}
)",
                            "still.yaml");
  double peak = 0.0;
  for (int k = 0; k < 300; ++k) {
    solver.step(1e-4);
    for (std::size_t i = 0; i < solver.particles().fluid_count; ++i)
      peak = std::max(peak, solver.particles().velocity[i].norm());
  }
  return peak;
}

// Steps twenty times shorter than the flow's own do not make shifting stir still water.
TEST(ParticleShifting, LeavesStillWaterStillAtSmallSteps) {
  const double shifted = still_water_peak_speed("");
  const double none = still_water_peak_speed("  shifting: 0");
  const double travelled = still_water_peak_speed("  shifting_distance: travelled\n  shifting: 2");
  std::printf(
      "still water at dt = 1e-4 s, peak speed over 0.03 s: default shifting %.5f m/s, travelled "
      "%.5f m/s, none %.5f m/s\n",
      shifted, travelled, none);
  EXPECT_LT(shifted, 2.0 * none + 1e-3) << "shifting stirs still water";
  EXPECT_LT(travelled, 2.0 * none + 1e-3) << "travelled shifting stirs still water";
}

}  // namespace
}  // namespace cosim::isph
