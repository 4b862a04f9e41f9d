// Hard cases of water and beads (tests/stability/scenes/), run in-process to their end with
// bounds checked at every step: the solvers themselves stop on a non-finite value or a particle
// through a wall (the test fails on that exception); here the mean fluid density (its volume),
// the energy and the pressure are bounded as well.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "../validation/coupled_loop.hpp"
#include "hard_case.hpp"

namespace {

using namespace cosim;

using stability::load_hard_case;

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

// A bed that should stay at rest, run to the scene's end (steps of 1 ms): the bounds and the
// largest bead drift (m), measured from `settle` (s) on; prints the drift, the largest fluid
// speed and the bounds, and checks that the energy of water and beads never rises above its
// start by 1 % of the still water's potential energy above the floor (nothing works on them).
std::pair<Bounds, double> run_at_rest(validation::CoupledRun<2>& run, const scene::Scene& scene,
                                      const char* name, double d, double settle = 0.0) {
  const double water_potential = energy_of(run).fluid;  // at rest: J/m above the floor
  Bounds b = settle > 0.0 ? run_to_end(run, settle, 1e-3, d) : Bounds{};
  const auto start = run.solid.particles().position;
  const Bounds rest = run_to_end(run, scene.root()["time"]["end"].as<double>(), 1e-3, d);
  b.worst_density = std::max(b.worst_density, rest.worst_density);
  b.worst_pressure = std::max(b.worst_pressure, rest.worst_pressure);
  // each phase's rise over its own start (the second starts lower or at most this much higher)
  b.total_energy_rise = std::max(b.total_energy_rise, rest.total_energy_rise);
  double drift = 0.0, fluid_speed = 0.0;
  const auto& p = run.solid.particles();
  for (std::size_t k = 0; k < p.size(); ++k)
    drift = std::max(drift, (p.position[k] - start[k]).norm());
  const auto& f = run.fluid.particles();
  for (std::size_t i = 0; i < f.fluid_count; ++i)
    fluid_speed = std::max(fluid_speed, (f.velocity[i] / f.porosity[i]).norm());
  std::printf(
      "%s: largest bead drift %.4f d, fluid speed %.4f m/s, mean density error <= %.4f, |p| <= "
      "%.0f Pa, energy rise %.3g J/m\n",
      name, drift / d, fluid_speed, b.worst_density, b.worst_pressure, b.total_energy_rise);
  EXPECT_LT(b.total_energy_rise, 0.01 * water_potential) << name;
  return {b, drift};
}

// The beads enter the surface at up to v = sqrt(2 g h), h the fall of the cloud's top bead. The
// peak pressure comes where the first beads enter: in incompressible water a bead that enters
// gives the water around it a pressure impulse of order rho v d, delivered within the step, so
// the peak is bounded by rho v d / dt above the hydrostatic pressure (and grows like 1 / dt).
TEST(CoupledHardCases, BeadCloudFallsIntoStillWater) {
  const auto scene = load_hard_case("bead_cloud_into_water.yaml");
  validation::CoupledRun<2> run(scene);
  const double water_depth = 0.045, rho = 1000.0, g = 9.81, d = 2.7e-3, dt = 1e-4;
  const Energy e0 = energy_of(run);
  double top = 0.0;  // m, the highest bead's centre at the start
  for (const auto& x : run.solid.particles().position) top = std::max(top, x(1));
  const double entry_speed = std::sqrt(2.0 * g * (top - 0.5 * d - water_depth));
  const Bounds b = run_to_end(run, scene.root()["time"]["end"].as<double>(), dt, d);
  double lowest = 1.0;
  for (const auto& x : run.solid.particles().position) lowest = std::min(lowest, x(1));
  std::printf(
      "bead cloud: mean density error <= %.4f, |p| <= %.0f Pa, largest rise of the total "
      "energy %.3g J/m (beads' potential energy above the floor %.3g J/m), lowest bead "
      "at %.4f m, the top bead entering at %.2f m/s\n",
      b.worst_density, b.worst_pressure, b.total_energy_rise, e0.beads_released / d, lowest,
      entry_speed);
  EXPECT_LT(lowest, water_depth) << "the beads never entered the water";
  EXPECT_LT(b.worst_density, 0.01);
  EXPECT_LT(b.worst_pressure, rho * g * water_depth + rho * entry_speed * d / dt);
  // Energy of water plus beads (per unit depth: a bead counts E / d, the slab it stands for)
  // never above its start: drag, viscosity and contacts only dissipate.
  EXPECT_LT(b.total_energy_rise, 0.01 * e0.beads_released / d);
}

// A dense bed (60 beads, eps about 0.4 in its interior) under still water. The DEM alone pours
// it (0.3 s); coupled, the water takes its share of the load in the first 0.2 s (a bead perched
// against the wall by the dry pour drops into a pocket then, by 1 d at about 0.1 s), and from
// then on no bead may creep: drift below 0.05 d over the next second. Volume and pressure are
// bounded over the whole run. It needs the adaptive smoothing of the defaults: with one h a
// fluid particle in the bed has too few neighbours for its kernel density to come down to
// eps rho0.
void dense_bed_rests(const char* name, const validation::SceneEdits& edits = {}) {
  const auto scene = load_hard_case("dense_bed_at_rest.yaml", edits);
  auto poured = dem::build_solver<2>(scene);
  poured.advance(0.3, static_cast<unsigned>(std::ceil(0.3 / poured.stable_dt())));
  for (auto& v : poured.particles().velocity) v.setZero();
  for (auto& w : poured.particles().angular_velocity) w.setZero();
  validation::CoupledRun<2> run(scene, std::move(poured));
  const double d = 2.7e-3;
  const auto [b, drift] = run_at_rest(run, scene, name, d, 0.2);
  EXPECT_LT(drift, 0.05 * d) << "beads creep";
  EXPECT_LT(b.worst_density, 0.01);
  EXPECT_LT(b.worst_pressure, 5.0 * 1000.0 * 9.81 * 0.05);
}

TEST(CoupledHardCases, DenseBedRestsUnderStillWater) {
  dense_bed_rests("dense bed");
}

// The same bed with the conservative momentum exchange (docs/coupling.md) and Eq. 26's buoyancy:
// with -V_s grad p instead, the kernel density's error enters the bed's hydrostatic gradient in
// that form and the beads drift beyond the bound, so a bed at rest names archimedes with it.
TEST(CoupledHardCases, DenseBedRestsWithTheConservativeExchange) {
  dense_bed_rests(
      "dense bed, conservative exchange",
      {{"buoyancy: pressure_gradient}", "buoyancy: archimedes, momentum: conservative}"}});
}

// A bead at ten times its terminal speed in clear water (eps -> 1 around it): the drag must
// brake it without the fluid blowing up.
TEST(CoupledHardCases, SingleFastBeadAtHighPorosity) {
  const auto scene = load_hard_case("fast_bead.yaml");
  validation::CoupledRun<2> run(scene);
  const double d = 2.7e-3, rho = 1000.0, g = 9.81, depth = 0.12;
  const auto& bead = run.solid.particles();
  const double kinetic0 = 0.5 * bead.mass[0] * bead.velocity[0].squaredNorm();
  const Bounds b = run_to_end(run, scene.root()["time"]["end"].as<double>(), 1e-4, d);
  const double speed = bead.velocity[0].norm();
  std::printf(
      "fast bead: speed 2.0 -> %.3f m/s, at y = %.4f m; mean density error <= %.4f, |p| <= "
      "%.0f Pa, total energy rise %.3g J/m (bead's kinetic energy %.3g J/m)\n",
      speed, bead.position[0](1), b.worst_density, b.worst_pressure, b.total_energy_rise,
      kinetic0 / d);
  EXPECT_LT(speed, 0.5) << "the drag did not brake the bead";
  EXPECT_GT(bead.position[0](1), 0.0);
  EXPECT_LT(b.worst_density, 0.01);
  // The pressure within ten times the hydrostatic one, and the energy of water and bead never
  // above its start by more than 1 % of the bead's kinetic energy (drag, viscosity and contacts
  // only dissipate).
  EXPECT_LT(b.worst_pressure, 10.0 * rho * g * depth);
  EXPECT_LT(b.total_energy_rise, 0.01 * kinetic0 / d);
}

// Forty beads thrown into still water at 1.5 m/s: large relative velocities where porosity
// jumps from 1 to dense.
TEST(CoupledHardCases, JetOfBeadsIntoStillWater) {
  const auto scene = load_hard_case("bead_jet.yaml");
  validation::CoupledRun<2> run(scene);
  const double d = 2.7e-3, rho = 1000.0, g = 9.81, depth = 0.045;
  const Energy e0 = energy_of(run);
  double kinetic0 = 0.0;
  const auto& p = run.solid.particles();
  for (std::size_t k = 0; k < p.size(); ++k)
    kinetic0 += 0.5 * p.mass[k] * p.velocity[k].squaredNorm();
  const Bounds b = run_to_end(run, scene.root()["time"]["end"].as<double>(), 1e-4, d);
  double lowest = 1.0;
  for (const auto& x : p.position) lowest = std::min(lowest, x(1));
  const double budget = (kinetic0 + e0.beads_released) / d;
  std::printf(
      "bead jet: lowest bead at %.4f m; mean density error <= %.4f, |p| <= %.0f Pa, total "
      "energy rise %.3g J/m (beads' kinetic + potential energy %.3g J/m)\n",
      lowest, b.worst_density, b.worst_pressure, b.total_energy_rise, budget);
  EXPECT_LT(lowest, depth) << "the jet never entered the water";
  EXPECT_LT(b.worst_density, 0.01);
  // Within ten times the hydrostatic plus the stagnation pressure of the jet (1.5 m/s).
  EXPECT_LT(b.worst_pressure, 10.0 * (rho * g * depth + 0.5 * rho * 1.5 * 1.5));
  // The energy of water and beads never above its start by more than 1 % of what the beads
  // bring.
  EXPECT_LT(b.total_energy_rise, 0.01 * budget);
}

// One row of beads on the floor of a still tank (1 s here; bench/stability runs 10 s).
TEST(CoupledHardCases, BeadsRestingOnTheFloorStayPut) {
  const auto scene = load_hard_case("beads_resting_on_floor.yaml");
  validation::CoupledRun<2> run(scene);
  const double d = 2.7e-3;
  const auto [b, drift] = run_at_rest(run, scene, "beads on the floor", d);
  EXPECT_LT(drift, 0.05 * d) << "beads creep";
  EXPECT_LT(b.worst_density, 0.01);
  // Single-particle noise of a few rho g H (docs/validation.md); a blow-up is far above.
  EXPECT_LT(b.worst_pressure, 5.0 * 1000.0 * 9.81 * 0.05);
}

}  // namespace
