// Momentum balance of fluid plus beads (configs/validation/coupled_momentum_balance.yaml, issue
// 5): with the conservative momentum exchange the fluid's and the beads' momentum change every
// coupling step by gravity and the walls alone, to round-off; Akbari's Eq. 6 (the paper's form)
// is measured on the same scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "../config_scene.hpp"
#include "../coupled_loop.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/isph/scene_schema.hpp"

namespace {

using namespace cosim;

// kg m/s (per unit depth in 2D): the fluid's momentum, with the interstitial velocity.
template <int D>
Vec<D> fluid_momentum(const isph::IsphSolver<D>& fluid) {
  const auto& p = fluid.particles();
  Vec<D> total = Vec<D>::Zero();
  for (std::size_t i = 0; i < p.fluid_count; ++i)
    total += p.mass[i] * p.velocity[i] / p.porosity[i];
  return total;
}

// m: the depth of the slab a 2D bead stands for (the fluid receives its force over this depth);
// 1 in 3D.
template <int D>
double slab_depth(const isph::IsphSolver<D>& fluid, const dem::DemSolver<D>& solid, std::size_t k) {
  if constexpr (D == 3) return 1.0;
  const double depth = fluid.settings().interaction->slab_depth;
  return depth > 0.0 ? depth : 2.0 * solid.particles().radius[k];
}

// kg m/s (per unit depth in 2D): the beads' momentum, each over the depth of its slab.
template <int D>
Vec<D> bead_momentum(const isph::IsphSolver<D>& fluid, const dem::DemSolver<D>& solid) {
  const auto& p = solid.particles();
  Vec<D> total = Vec<D>::Zero();
  for (std::size_t k = 0; k < p.size(); ++k)
    total += p.mass[k] * p.velocity[k] / slab_depth(fluid, solid, k);
  return total;
}

struct Imbalance {
  double fluid = 0.0;      // largest |d P_f - dt (M_f g - F_walls - sum_k F_k / depth_k)|
  double total = 0.0;      // largest |d (P_f + P_s) - dt (M g - F_walls - W / depth)|
  double bead_drop = 0.0;  // m, the mean fall of the beads over the run
  double largest_bead_wall_force = 0.0;  // N: the beads' force W on the walls (the floor)
};

// Runs the scene `name` of configs/validation/ with `edits` and returns the largest imbalances
// over its steps, each over dt |M g| (M: fluid plus beads, per unit depth in 2D).
template <int D>
Imbalance run_balance(const std::string& name, const validation::SceneEdits& edits) {
  const auto scene = validation::load_config(
      name, scene::scene_schema(isph::fluid_section_schema(), dem::solid_section_schema()), edits);
  validation::CoupledRun<D> run(scene);
  const double dt_max = scene.root()["time"]["dt"].as<double>();
  const double t_end = scene.root()["time"]["end"].as<double>();
  auto& fluid = run.fluid;
  auto& solid = run.solid;
  const Vec<D> g = fluid.settings().gravity;
  double fluid_mass = 0.0, bead_mass = 0.0;
  for (std::size_t i = 0; i < fluid.particles().fluid_count; ++i)
    fluid_mass += fluid.particles().mass[i];
  for (std::size_t k = 0; k < solid.particles().size(); ++k)
    bead_mass += solid.particles().mass[k] / slab_depth(fluid, solid, k);
  const double scale = (fluid_mass + bead_mass) * g.norm();
  double y0 = 0.0;
  for (const auto& x : solid.particles().position) y0 += x(D - 1);
  Imbalance out;
  while (run.time() < t_end - 1e-12) {
    // The momentum the step starts from, with the porosity of the last step: the step's update
    // of the porosity at the beads' new places is part of what is checked.
    const Vec<D> fluid_before = fluid_momentum(fluid);
    const Vec<D> beads_before = bead_momentum(fluid, solid);
    const double dt = run.step(std::min(dt_max, t_end - run.time()));
    const auto& st = fluid.last_stats();
    Vec<D> walls;
    for (int a = 0; a < D; ++a) walls(a) = st.wall_force[static_cast<std::size_t>(a)];
    Vec<D> on_beads = Vec<D>::Zero();  // (per unit depth in 2D) from the fluid
    for (std::size_t k = 0; k < solid.particles().size(); ++k)
      on_beads += fluid.exchange().force[k] / slab_depth(fluid, solid, k);
    // the beads' mean force on the walls (per unit depth in 2D: all beads have one diameter here)
    const Vec<D> on_walls = solid.wall_force() / slab_depth(fluid, solid, 0);
    const Vec<D> fluid_change = fluid_momentum(fluid) - fluid_before;
    const Vec<D> total_change = fluid_change + bead_momentum(fluid, solid) - beads_before;
    out.fluid = std::max(
        out.fluid, (fluid_change - dt * (fluid_mass * g - walls - on_beads)).norm() / (dt * scale));
    out.total = std::max(
        out.total, (total_change - dt * ((fluid_mass + bead_mass) * g - walls - on_walls)).norm() /
                       (dt * scale));
    out.largest_bead_wall_force = std::max(out.largest_bead_wall_force, solid.wall_force().norm());
  }
  double y1 = 0.0;
  for (const auto& x : solid.particles().position) y1 += x(D - 1);
  out.bead_drop = (y0 - y1) / static_cast<double>(solid.particles().size());
  return out;
}

}  // namespace

// The exchange's weights sum to one at every bead and each pair of fluid particles (and each
// fluid-wall pair) exchanges equal and opposite pressure and viscous forces, so the balance
// holds to the round-off of sums over 400 (2D) or 1,200 (3D) fluid particles and their pairs (see
// docs/validation.md); 1e-9 leaves room for that and fails at any missing term.
template <int D = 2>
void expect_conserved(const char* name, const validation::SceneEdits& edits = {},
                      const std::string& scene = "coupled_momentum_balance.yaml") {
  const Imbalance m = run_balance<D>(scene, edits);
  std::printf(
      "%s: largest momentum imbalance per step %.2g dt M g (fluid alone against its forces "
      "%.2g); beads fell %.1f mm on average\n",
      name, m.total, m.fluid, 1e3 * m.bead_drop);
  EXPECT_GT(m.largest_bead_wall_force, 0.0) << "no bead reached the floor: its term was not tested";
  EXPECT_GT(m.bead_drop, 0.005) << "the cloud did not sink: nothing was tested";
  EXPECT_LT(m.fluid, 1e-9);
  EXPECT_LT(m.total, 1e-9);
}

TEST(MomentumBalance, FluidPlusBeadsConservedToRoundOff) {
  expect_conserved("conservative exchange, buoyancy -V_s grad p");
}

// The same in 3D (coupled_momentum_balance_3d.yaml: 20 beads in a 30 mm square tank).
TEST(MomentumBalance, FluidPlusBeadsConservedToRoundOffIn3D) {
  expect_conserved<3>("3D, conservative exchange, buoyancy -V_s grad p", {},
                      "coupled_momentum_balance_3d.yaml");
}

TEST(MomentumBalance, FluidPlusBeadsConservedWithArchimedesBuoyancy) {
  expect_conserved("conservative exchange, buoyancy Eq. 26",
                   {{"buoyancy: pressure_gradient", "buoyancy: archimedes"}});
}

// Eq. 6 gives the fluid the weight m g / eps and divides the drag's reaction by eps C_r: fluid
// plus beads change their momentum by more than their weight. The test shows that the check
// above sees it (an imbalance far above round-off) and prints by how much.
TEST(MomentumBalance, Eq6FormIsNotConservative) {
  const Imbalance m = run_balance<2>("coupled_momentum_balance.yaml",
                                     {{"momentum: conservative", "momentum: eq6"}});
  std::printf("eq6 exchange: largest momentum imbalance per step %.3g dt M g; beads fell %.1f mm\n",
              m.total, 1e3 * m.bead_drop);
  EXPECT_GT(m.total, 1e-4);
}
