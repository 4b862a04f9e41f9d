// Hard cases of water and beads (tests/stability/scenes/), run in-process to their end with
// bounds checked at every step: the solvers themselves stop on a non-finite value or a particle
// through a wall (the test fails on that exception); here the mean fluid density (its volume),
// the energy and the pressure are bounded as well.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../validation/coupled_loop.hpp"
#include "cosim/common/scene_sections.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/isph/scene_schema.hpp"

namespace {

using namespace cosim;

scene::Scene load(const std::string& name) {
  return scene::Scene::load(
      std::string(COSIM_SOURCE_DIR) + "/tests/stability/scenes/" + name,
      scene::scene_schema(isph::fluid_section_schema(), dem::solid_section_schema()));
}

// Kinetic plus gravitational energy of fluid (interstitial velocity) and beads (J per unit
// depth for the fluid, J for the beads: each term is compared only with itself).
struct Energy {
  double fluid = 0.0, beads = 0.0;
  double beads_released = 0.0;  // J, the beads' potential energy above the tank floor
};

template <int D>
Energy energy_of(const validation::CoupledRun<D>& run) {
  Energy e;
  const auto& f = run.fluid.particles();
  const Vec<D> g = run.fluid.settings().gravity;
  for (std::size_t i = 0; i < f.fluid_count; ++i) {
    const Vec<D> v = f.velocity[i] / f.porosity[i];
    e.fluid += 0.5 * f.mass[i] * v.squaredNorm() - f.mass[i] * g.dot(f.position[i]);
  }
  const auto s = run.solid.energy();
  e.beads = s.kinetic + s.rotational + s.potential;
  const auto& p = run.solid.particles();
  for (std::size_t k = 0; k < p.size(); ++k)
    e.beads_released += p.mass[k] * g.norm() * (p.position[k](D - 1) - p.radius[k]);
  return e;
}

struct Bounds {
  double worst_density = 0.0;      // largest |mean interior density error|
  double worst_pressure = 0.0;     // Pa, largest |p|
  double total_energy_rise = 0.0;  // J/m, largest rise of fluid + beads / depth above the start
};

// `depth`: the slab a 2D bead stands for (its diameter), to add bead and fluid energies.
template <int D>
Bounds run_to_end(validation::CoupledRun<D>& run, double t_end, double dt_max, double depth) {
  Bounds b;
  const Energy e0 = energy_of(run);
  while (run.time() < t_end - 1e-12) {
    run.step(std::min(dt_max, t_end - run.time()));
    const auto& st = run.fluid.last_stats();
    b.worst_density = std::max(b.worst_density, std::abs(st.density_error_mean));
    for (double p : run.fluid.particles().pressure)
      b.worst_pressure = std::max(b.worst_pressure, std::abs(p));
    const Energy e = energy_of(run);
    b.total_energy_rise =
        std::max(b.total_energy_rise, (e.fluid + e.beads / depth) - (e0.fluid + e0.beads / depth));
  }
  return b;
}

// Not met yet (docs/validation.md): single-particle pressure spikes reach 10 kPa, 23 rho g H,
// and the total energy rises at the impact by 8 % of the beads' released potential energy.
TEST(CoupledHardCases, DISABLED_BeadCloudFallsIntoStillWater) {
  const auto scene = load("bead_cloud_into_water.yaml");
  validation::CoupledRun<2> run(scene);
  const double water_depth = 0.045, rho = 1000.0, g = 9.81;
  const Energy e0 = energy_of(run);
  const Bounds b = run_to_end(run, scene.root()["time"]["end"].as<double>(), 1e-4, 2.7e-3);
  double lowest = 1.0;
  for (const auto& x : run.solid.particles().position) lowest = std::min(lowest, x(1));
  std::printf(
      "bead cloud: mean density error <= %.4f, |p| <= %.0f Pa, largest rise of the total "
      "energy %.3g J/m (beads' potential energy above the floor %.3g J/m), lowest bead "
      "at %.4f m\n",
      b.worst_density, b.worst_pressure, b.total_energy_rise, e0.beads_released / 2.7e-3, lowest);
  EXPECT_LT(lowest, water_depth) << "the beads never entered the water";
  EXPECT_LT(b.worst_density, 0.01);
  // Pressure noise bounded: single-particle spikes at the impact reach a few times rho g H
  // (docs/validation.md); a blow-up would be orders of magnitude more.
  EXPECT_LT(b.worst_pressure, 10.0 * rho * g * water_depth);
  // Energy of water plus beads (per unit depth: a bead counts E / d, the slab it stands for)
  // never above its start: drag, viscosity and contacts only dissipate.
  EXPECT_LT(b.total_energy_rise, 0.01 * e0.beads_released / 2.7e-3);
}

// Not met yet (docs/validation.md): the bed does not stay at rest; the fluid at its top is
// stirred from the first steps by the density relaxation (beads drift 1.2 d in 1 s).
TEST(CoupledHardCases, DISABLED_DenseBedRestsUnderStillWater) {
  const auto scene = load("dense_bed_at_rest.yaml");
  auto poured = dem::build_solver<2>(scene);
  poured.advance(0.3, static_cast<unsigned>(std::ceil(0.3 / poured.stable_dt())));
  for (auto& v : poured.particles().velocity) v.setZero();
  for (auto& w : poured.particles().angular_velocity) w.setZero();
  validation::CoupledRun<2> run(scene, std::move(poured));
  const auto start = run.solid.particles().position;
  const double d = 2.7e-3;
  const Bounds b = run_to_end(run, scene.root()["time"]["end"].as<double>(), 1e-3, d);
  double drift = 0.0, fluid_speed = 0.0;
  const auto& p = run.solid.particles();
  for (std::size_t k = 0; k < p.size(); ++k)
    drift = std::max(drift, (p.position[k] - start[k]).norm());
  const auto& f = run.fluid.particles();
  for (std::size_t i = 0; i < f.fluid_count; ++i)
    fluid_speed = std::max(fluid_speed, (f.velocity[i] / f.porosity[i]).norm());
  std::printf(
      "dense bed: largest bead drift %.4f d, fluid speed %.4f m/s, mean density error "
      "<= %.4f, |p| <= %.0f Pa\n",
      drift / d, fluid_speed, b.worst_density, b.worst_pressure);
  EXPECT_LT(drift, 0.05 * d) << "beads creep";
  EXPECT_LT(b.worst_density, 0.01);
  EXPECT_LT(b.worst_pressure, 5.0 * 1000.0 * 9.81 * 0.05);
}

}  // namespace
