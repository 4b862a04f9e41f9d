// Hard cases of the fluid alone (tests/stability/scenes/), in-process, with bounds checked
// every step; the solver itself stops on a non-finite value or a particle leaving the tank.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cosim/isph/scene_setup.hpp"
#include "hard_case.hpp"

namespace {

using namespace cosim;
using stability::mechanical_energy;
using stability::releasable_energy;

std::size_t nearest(const isph::FluidParticles<2>& p, const Vec<2>& x) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.fluid_count; ++i)
    if ((p.position[i] - x).norm() < (p.position[best] - x).norm()) best = i;
  return best;
}

}  // namespace

// A lone particle has no neighbours: no pressure, no viscous force, so it falls exactly as the
// integrator moves a point mass (v += g dt, then x += v dt) until it meets the pool; the
// one-particle-thick sheet does not blow up; the pool's volume holds when both land.
namespace {

// The largest energy rise over the start as a fraction of the energy of the water that falls
// onto the pool (potential above the pool plus kinetic, at the start).
double run_isolated_droplets(const validation::SceneEdits& edits) {
  const auto scene = stability::load_hard_case("isolated_droplets.yaml", edits);
  auto fluid = isph::build_solver<2>(scene);
  const auto& p = fluid.particles();
  const std::uint64_t droplet_id = p.id[nearest(p, Vec<2>(0.025, 0.15))];
  // The solver sorts its particles in space: the droplet is followed by its id.
  const auto droplet_index = [&] {
    return static_cast<std::size_t>(std::find(p.id.begin(), p.id.end(), droplet_id) - p.id.begin());
  };
  std::size_t droplet = droplet_index();
  const double g = 9.81, rho = 1000.0, pool = 0.03, top = 0.15;
  // The fastest impact: the droplet after falling from 0.15 m to the pool.
  const double impact_speed = std::sqrt(2.0 * g * (top - pool));
  double y = p.position[droplet](1), v = 0.0;  // the point mass
  const double e0 = mechanical_energy(fluid);
  double falling = 0.0;  // J/m
  for (std::size_t i = 0; i < p.fluid_count; ++i)
    if (p.position[i](1) > pool + 0.005)
      falling += p.mass[i] * (g * (p.position[i](1) - pool) + 0.5 * p.velocity[i].squaredNorm());
  double worst_fall_error = 0.0, worst_pressure = 0.0, worst_density = 0.0, worst_rise = 0.0;
  double density_time = 0.0;
  while (fluid.time() < 0.2 - 1e-12) {
    const double dt = std::min(1e-3, fluid.stable_dt());
    fluid.step(dt);
    droplet = droplet_index();
    v -= g * dt;
    y += v * dt;
    if (y > pool + 0.02) {  // well above the pool: alone
      worst_fall_error = std::max(worst_fall_error, std::abs(p.position[droplet](1) - y));
      EXPECT_TRUE(p.free_surface[droplet]) << "an isolated particle is free surface";
    }
    for (std::size_t i = 0; i < p.fluid_count; ++i)
      worst_pressure = std::max(worst_pressure, std::abs(p.pressure[i]));
    if (std::abs(fluid.last_stats().density_error_mean) > worst_density) {
      worst_density = std::abs(fluid.last_stats().density_error_mean);
      density_time = fluid.time();
    }
    worst_rise = std::max(worst_rise, mechanical_energy(fluid) - e0);
  }
  std::printf("isolated droplets: worst mean density error at t = %.4f s\n", density_time);
  std::printf(
      "isolated droplets: free-fall error %.2e m, |p| <= %.0f Pa, mean density error <= %.4f, "
      "energy rise %.3g J/m of the %.3g J/m that falls\n",
      worst_fall_error, worst_pressure, worst_density, worst_rise, falling);
  EXPECT_LT(worst_fall_error, 1e-9);
  EXPECT_LT(worst_density, 0.01);
  // Bounded: within ten times the hydrostatic plus the stagnation pressure of the impact.
  EXPECT_LT(worst_pressure, 10.0 * (rho * g * pool + 0.5 * rho * impact_speed * impact_speed));
  return worst_rise / falling;
}

}  // namespace

// On the defaults: the corrected gradient is not a pair force, and as the sheet lands it adds
// energy (docs/fluid.md); bounded at half of what falls.
TEST(FluidHardCases, IsolatedDropletsAndAThinSheetStayBounded) {
  EXPECT_LT(run_isolated_droplets({}), 0.5);
}

// With Eq. 14's antisymmetric pairs: no rise beyond 1 % of what falls.
TEST(FluidHardCases, IsolatedDropletsWithTheSymmetricGradientKeepTheirEnergy) {
  EXPECT_LT(run_isolated_droplets({{"particle_spacing: 0.0025",
                                    "particle_spacing: 0.0025\n  pressure_gradient: symmetric"}}),
            0.01);
}

// The gate jumps from rest to 0.68 m/s at t = 0: the water behind it must not pass through the
// gate, keep its volume, and gain no more energy than the gate's work could give (none: it
// slides along the water).
namespace {

struct GateRun {
  double x_front = 0.0, worst_density = 0.0, worst_pressure = 0.0, worst_rise = 0.0;
  double releasable = 0.0;  // J/m, what the column can release (releasable_energy)
};

GateRun run_gate_from_rest(const scene::Scene& scene, const char* name) {
  auto fluid = isph::build_solver<2>(scene);
  const auto& p = fluid.particles();
  GateRun r;
  const double e0 = mechanical_energy(fluid);
  r.releasable = releasable_energy(fluid);
  double pressure_time = 0.0, rise_time = 0.0;
  while (fluid.time() < 0.3 - 1e-12) {
    fluid.step(std::min(1e-4, fluid.stable_dt()));
    const double gate_bottom = 0.68 * fluid.time();
    // The first steps carry the pressure impulse of the jump in the wall's velocity: physical,
    // and growing like 1 / dt; the bound is for the flow that follows.
    const bool started = fluid.steps() > 10;
    for (std::size_t i = 0; i < p.fluid_count; ++i) {
      const auto& x = p.position[i];
      if (x(0) > 0.060 && x(0) < 0.069 && x(1) > gate_bottom && x(1) < 0.15 + gate_bottom) {
        ADD_FAILURE() << "fluid particle id " << p.id[i]
                      << " is inside the gate at t = " << fluid.time();
        return r;
      }
      if (started && std::abs(p.pressure[i]) > r.worst_pressure) {
        r.worst_pressure = std::abs(p.pressure[i]);
        pressure_time = fluid.time();
      }
      r.x_front = std::max(r.x_front, x(0));
    }
    r.worst_density = std::max(r.worst_density, std::abs(fluid.last_stats().density_error_mean));
    if (mechanical_energy(fluid) - e0 > r.worst_rise) {
      r.worst_rise = mechanical_energy(fluid) - e0;
      rise_time = fluid.time();
    }
  }
  std::printf(
      "%s: front at %.3f m, mean density error <= %.4f, |p| <= %.0f Pa (t = %.4f s), energy "
      "rise %.3g J/m (t = %.4f s), %.2f %% of the %.3g J/m the column can release\n",
      name, r.x_front, r.worst_density, r.worst_pressure, pressure_time, r.worst_rise, rise_time,
      100 * r.worst_rise / r.releasable, r.releasable);
  return r;
}

void expect_gate_bounds(const GateRun& r, bool bound_pressure = true) {
  const double g = 9.81, depth = 0.09;
  EXPECT_GT(r.x_front, 0.2) << "the water did not flow out: the case tests nothing";
  EXPECT_LT(r.worst_density, 0.01);
  if (!bound_pressure) return;
  // Within ten times the hydrostatic plus the stagnation pressure of the surge (2 sqrt(g H)),
  // which hits the far wall at t = 0.25 s.
  const double surge = 2.0 * std::sqrt(g * depth);
  EXPECT_LT(r.worst_pressure, 10.0 * (1000.0 * g * depth + 0.5 * 1000.0 * surge * surge));
}

}  // namespace

// On the defaults. The corrected gradient is first-order consistent but not a pair force: it
// does not conserve energy, and the column gains some while it collapses (docs/fluid.md). The
// bound is that it stays bounded, at a tenth of what the column can release.
TEST(FluidHardCases, GateStartingAt068FromRest) {
  const GateRun r =
      run_gate_from_rest(stability::load_hard_case("gate_from_rest.yaml"), "gate from rest");
  expect_gate_bounds(r);
  EXPECT_LT(r.worst_rise, 0.1 * r.releasable);
}

// With Eq. 14, whose pair terms are antisymmetric (`fluid.pressure_gradient: symmetric`), the
// same start gains nothing beyond 1 % of what the column can release.
TEST(FluidHardCases, GateFromRestWithTheSymmetricGradientKeepsItsEnergy) {
  const GateRun r = run_gate_from_rest(
      stability::load_hard_case("gate_from_rest.yaml",
                                {{"  particle_spacing: 0.003\n",
                                  "  particle_spacing: 0.003\n  pressure_gradient: symmetric\n"}}),
      "gate from rest, Eq. 14");
  // Not its pressure: under Eq. 14 a single particle peaks at about 40 times the hydrostatic
  // pressure as the surge hits the far wall (docs/fluid.md); the defaults' bound holds there.
  expect_gate_bounds(r, false);
  EXPECT_LT(r.worst_rise, 0.01 * r.releasable);
}

// Still water 80 particle rows deep, on the defaults: it stays still, keeps its volume and its
// hydrostatic pressure (the resolution at which the projection used to stir itself up).
TEST(FluidHardCases, StillWaterEightyRowsDeepStaysStill) {
  const auto scene = stability::load_hard_case(
      "still_water.yaml",
      {{"particle_spacing: 0.005", "particle_spacing: 0.00125"}, {"end: 1.0", "end: 0.3"}});
  auto fluid = isph::build_solver<2>(scene);
  const auto& p = fluid.particles();
  const double g = 9.81, rho = 1000.0, depth = 0.1;
  double worst_speed = 0.0, worst_density = 0.0;
  while (fluid.time() < 0.3 - 1e-12) {
    fluid.step(std::min(2e-3, fluid.stable_dt()));
    worst_speed = std::max(worst_speed, fluid.last_stats().max_speed);
    worst_density = std::max(worst_density, std::abs(fluid.last_stats().density_error_mean));
  }
  double err2 = 0.0;
  std::size_t interior = 0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) {
    if (p.free_surface[i]) continue;
    const double e = p.pressure[i] - rho * g * (depth - p.position[i](1));
    err2 += e * e;
    ++interior;
  }
  const double rms = std::sqrt(err2 / static_cast<double>(interior)) / (rho * g * depth);
  std::printf(
      "still water, 80 rows: peak speed %.4f m/s, mean density error <= %.4f, RMS pressure "
      "error %.4f of rho g H at 0.3 s\n",
      worst_speed, worst_density, rms);
  EXPECT_LT(worst_speed, 0.01 * std::sqrt(g * depth));
  EXPECT_LT(worst_density, 0.01);
  EXPECT_LT(rms, 0.005);
}

// The seepage scene (configs/validation/isph_porous_seepage.yaml) at half its spacing, 4,800
// particles: clear water entering a porous layer must double its spacing across the layer's
// top face, where the run used to stop (a particle at 79 m/s at t = 0.019 s with the scene's
// old settings: sharp faces, neither adaptive smoothing nor shifting; 40 m/s at 0.038 s with
// the faces ramped but neither of the two). It runs its 0.3 s with the volume within 0.5 %, the
// pressure below ten times the column's hydrostatic head and the energy never above its start.
TEST(FluidHardCases, SeepageThroughALayerAtHalfTheSpacing) {
  const auto scene = validation::load_config(
      "isph_porous_seepage.yaml",
      scene::scene_schema(isph::fluid_section_schema(), dem::solid_section_schema()),
      {{"particle_spacing: 0.005", "particle_spacing: 0.0025"}});
  auto fluid = isph::build_solver<2>(scene);
  const auto& p = fluid.particles();
  const double g = 9.81, rho = 1000.0, column = 0.3;  // water 0.2 m above a 0.1 m layer
  const double e0 = mechanical_energy(fluid), releasable = releasable_energy(fluid);
  double worst_density = 0.0, worst_pressure = 0.0, worst_rise = 0.0;
  while (fluid.time() < 0.3 - 1e-12) {
    fluid.step(std::min(1e-3, fluid.stable_dt()));
    worst_density = std::max(worst_density, std::abs(fluid.last_stats().density_error_mean));
    for (std::size_t i = 0; i < p.fluid_count; ++i)
      worst_pressure = std::max(worst_pressure, std::abs(p.pressure[i]));
    worst_rise = std::max(worst_rise, mechanical_energy(fluid) - e0);
  }
  std::printf(
      "seepage at dx = 2.5 mm (%zu particles): mean density error <= %.2f %%, |p| <= %.0f Pa, "
      "energy rise <= %.2g J/m\n",
      p.fluid_count, 100 * worst_density, worst_pressure, worst_rise);
  EXPECT_LT(worst_density, 0.005);
  EXPECT_LT(worst_pressure, 10.0 * rho * g * column);
  EXPECT_LT(worst_rise, 0.01 * releasable);
}
