// Fluid validation on the scenes of configs/validation/ (in-process, at CI resolution).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "../config_scene.hpp"
#include "cosim/isph/probes.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "cosim/isph/scene_setup.hpp"

using namespace cosim::isph;

namespace {

cosim::scene::Key schema() {
  return cosim::scene::scene_schema(fluid_section_schema(),
                                    cosim::scene::unchecked_section("solid"));
}

// Steps to t_end as cosim would: never a sliver of a step at the end (the density relaxation
// scales with 1/dt^2), the last two steps split evenly instead. Returns the largest mean
// interior density error of those steps (the volume error).
template <int D>
double run_to(IsphSolver<D>& solver, double t_end, double dt_max) {
  double worst = 0.0;
  while (solver.time() < t_end - 1e-12) {
    const double dt = std::min(dt_max, solver.stable_dt());
    const double remaining = t_end - solver.time();
    solver.step(remaining <= dt ? remaining : remaining < 2 * dt ? 0.5 * remaining : dt);
    worst = std::max(worst, std::abs(solver.last_stats().density_error_mean));
  }
  return worst;
}

}  // namespace

// All PPE solvers give the same pressure, to their tolerance, on the same steps (hydrostatic
// column, 30 steps of 2 ms). The iterative ones are held to 1e-10 here, far below the default,
// so that a difference is the solver's and not the stopping rule's.
TEST(Ppe, SolversAgree) {
  std::vector<std::vector<double>> pressures;
  for (const char* solver : {"cholmod", "umfpack", "cg_jacobi", "cg_ic", "bicgstab", "cg_amg"}) {
    if (!ppe_solver_available(ppe_solver_from_name(solver))) continue;  // a build without hypre
    const auto scene = cosim::validation::load_config(
        "isph_hydrostatic.yaml", schema(),
        {{"particle_spacing: 0.005", std::string("particle_spacing: 0.005\n  ppe: {solver: ") +
                                         solver + ", tolerance: 1.0e-10}"}});
    auto fluid = build_solver<2>(scene);
    for (int k = 0; k < 30; ++k) fluid.step(2e-3);
    pressures.push_back(fluid.particles().pressure);
  }
  double scale = 0.0;
  for (double p : pressures[0]) scale = std::max(scale, std::abs(p));
  ASSERT_GT(scale, 1000.0);  // about rho g H = 1960 Pa: the solve did something
  for (std::size_t s = 1; s < pressures.size(); ++s) {
    double worst = 0.0;
    for (std::size_t i = 0; i < pressures[0].size(); ++i) {
      worst = std::max(worst, std::abs(pressures[s][i] - pressures[0][i]));
    }
    EXPECT_LT(worst / scale, 1e-6) << "solver " << s << " differs from cholmod";
  }
}

// Dam break (Martin & Moyce geometry, dx = a/20) to T = t sqrt(2g/a) = 3: no particle leaves
// the tank, mass is exact (constant particle masses, none lost), and the interior density
// stays within 0.5 % of its reference at every step (volume conservation). The surge front is
// compared with the experiment at the three measured points in T = [1, 3] (10 %) with
// the time origin of the experiment moved by the finite release of its column, dT = 0.175
// (the correction Lethe's Martin & Moyce benchmark applies, not fitted to this code); the raw
// error, without it, is printed and only guarded against regression (docs/validation.md).
TEST(DamBreak, FrontMatchesMartinMoyceAndVolumeIsKept) {
  const auto scene = cosim::validation::load_config("isph_dam_break.yaml", schema());
  auto fluid = build_solver<2>(scene);
  const double a = 0.1, g = 9.81;
  const std::size_t n = fluid.particles().fluid_count;
  double mass0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) mass0 += fluid.particles().mass[i];
  double worst_density = 0.0;
  cosim::probes::Probe front_probe;  // the front probe {kind: front, of: fluid, direction: [1, 0]}
  front_probe.kind = cosim::probes::Kind::Front;
  front_probe.target = "fluid";
  front_probe.direction = {1.0, 0.0};
  std::vector<std::pair<double, double>> front;  // (T, Z)
  while (fluid.time() * std::sqrt(2 * g / a) < 3.05) {
    fluid.step(std::min(1e-3, fluid.stable_dt()));
    worst_density = std::max(worst_density, std::abs(fluid.last_stats().density_error_mean));
    front.emplace_back(fluid.time() * std::sqrt(2 * g / a),
                       measure_probe(fluid, front_probe)[0] / a);
  }
  double mass = 0.0;
  for (std::size_t i = 0; i < n; ++i) mass += fluid.particles().mass[i];
  EXPECT_EQ(fluid.particles().fluid_count, n);
  EXPECT_NEAR(mass, mass0, 1e-12 * mass0);  // the same masses, summed in another order
  EXPECT_LT(worst_density, 5e-3) << "mean interior density error reached " << worst_density;
  std::printf("dam break: largest mean interior density error %.2f %%\n", 100 * worst_density);
  // Martin & Moyce, a = 2.25 in: Z at T = 1.22, 2.00, 2.55.
  const double t_ref[] = {1.219, 1.997, 2.547}, z_ref[] = {1.474, 2.292, 2.995};
  const double release_offset = 0.175;  // dT of the experiment's column release
  const auto front_at = [&](double t) {
    for (std::size_t s = 1; s < front.size(); ++s) {
      if (front[s].first >= t) {
        const double w = (t - front[s - 1].first) / (front[s].first - front[s - 1].first);
        return front[s - 1].second + w * (front[s].second - front[s - 1].second);
      }
    }
    return front.back().second;
  };
  for (int k = 0; k < 3; ++k) {
    const double raw = (front_at(t_ref[k]) - z_ref[k]) / z_ref[k];
    const double corrected = (front_at(t_ref[k] - release_offset) - z_ref[k]) / z_ref[k];
    std::printf(
        "dam break: T = %.3f Martin & Moyce Z = %.3f; ours %+.1f %% with the release offset "
        "dT = %.3f, %+.1f %% without\n",
        t_ref[k], z_ref[k], 100 * corrected, release_offset, 100 * raw);
    EXPECT_LT(std::abs(corrected), 0.10) << "front error at T = " << t_ref[k];
    // Without the offset the front leads by 12-18 % (an inviscid collapse released at once);
    // a lead beyond 20 % would be a change of the solver, not of the experiment's clock.
    EXPECT_LT(std::abs(raw), 0.20) << "raw front error at T = " << t_ref[k];
  }
}

// Still water: after 2 s the interior pressure is within 1 % of rho g h (RMS over interior
// particles, relative to rho g H), the surface is still at 0.2 m within one spacing, and the
// peak speed stays below 1e-3 sqrt(g H), on the defaults.
TEST(Hydrostatic, StaysInPlace) {
  const auto scene = cosim::validation::load_config("isph_hydrostatic.yaml", schema());
  auto fluid = build_solver<2>(scene);
  const double worst_density = run_to(fluid, 2.0, 2e-3);
  const auto& p = fluid.particles();
  double top = 0.0, speed = 0.0, err2 = 0.0;
  std::size_t interior = 0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) {
    top = std::max(top, p.position[i](1));
    speed = std::max(speed, p.velocity[i].norm());
    if (!p.free_surface[i]) {
      const double e = p.pressure[i] - 1000 * 9.81 * (0.2 - p.position[i](1));
      err2 += e * e;
      ++interior;
    }
  }
  const double rms = std::sqrt(err2 / interior) / (1000 * 9.81 * 0.2);
  std::printf(
      "hydrostatic at 2 s: RMS pressure error %.4f of rho g H, peak speed %.4f m/s "
      "(%.2e sqrt(gH)), top particle %.4f m\n",
      rms, speed, speed / std::sqrt(9.81 * 0.2), top);
  EXPECT_LT(rms, 0.01);
  EXPECT_NEAR(top, 0.1975, 0.005);
  EXPECT_LT(speed, 1e-3 * std::sqrt(9.81 * 0.2));
  std::printf("hydrostatic: largest mean interior density error %.3f %%\n", 100 * worst_density);
  EXPECT_LT(worst_density, 0.005);  // the volume within 0.5 % over every run
}

namespace {

// Porous dam break of Liu et al. (1999) at dx = 10 mm, the scene with `edits`: water passes
// through the porous dam (the level behind it rises above the initial 25 mm layer while the
// reservoir stays above it), no particle is lost, and the RMS distance of the free surface from
// each of the five measured profiles is printed and kept below `tolerance` (m), and the mean
// interior density error (the volume) below `volume_tolerance` at every step.
void porous_dam_break(const cosim::validation::SceneEdits& edits, double tolerance,
                      double volume_tolerance) {
  const auto scene = cosim::validation::load_config("isph_porous_dam_break.yaml", schema(), edits);
  auto fluid = build_solver<2>(scene);
  const std::size_t n = fluid.particles().fluid_count;
  std::ifstream data(std::string(COSIM_SOURCE_DIR) +
                     "/tests/validation/data/liu_1999_porous_dam_break.csv");
  std::vector<std::array<double, 3>> measured;
  for (std::string line; std::getline(data, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::array<double, 3> row{};
    std::sscanf(line.c_str(), "%lf,%lf,%lf", &row[0], &row[1], &row[2]);
    measured.push_back(row);
  }
  ASSERT_GT(measured.size(), 50u) << "the measured profiles did not load";
  auto surface = [&](double x) {  // a water-level probe on the floor at x
    cosim::probes::Probe gauge;
    gauge.kind = cosim::probes::Kind::WaterLevel;
    gauge.position = {x, 0.0};
    gauge.direction = {0.0, 1.0};
    return measure_probe(fluid, gauge)[0];
  };
  double worst_density = 0.0;
  const double dt = scene.root()["time"]["dt"].as<double>();
  for (double t : {0.35, 0.75, 1.15, 1.55, 1.95}) {
    worst_density = std::max(worst_density, run_to(fluid, t, dt));
    double sum = 0.0;
    int count = 0;
    for (const auto& row : measured) {
      if (std::abs(row[0] - t) > 1e-9) continue;
      const double e = surface(row[1]) - row[2];
      sum += e * e;
      ++count;
    }
    std::printf("porous dam break t = %.2f s: RMS free-surface error %.4f m over %d points\n", t,
                std::sqrt(sum / count), count);
    EXPECT_LT(std::sqrt(sum / count), tolerance) << "free-surface profile at t = " << t << " s";
  }
  std::printf("porous dam break: largest mean interior density error %.2f %%\n",
              100 * worst_density);
  EXPECT_LT(worst_density, volume_tolerance);
  EXPECT_EQ(fluid.particles().fluid_count, n);
  EXPECT_GT(surface(0.75), 0.04) << "no water came through the dam";
  EXPECT_GT(surface(0.10), surface(0.75)) << "the reservoir fell below the downstream level";
}

}  // namespace

// The scene: the resistance constants of Jensen et al. (2014), with which the published VOF
// reproduction of this case runs (OpenFOAM's porousDamBreak). Bounds: 0.02 m for each profile
// and the volume within 0.5 % (docs/validation.md has the figures).
TEST(PorousDamBreak, ProfilesWithinTwoCentimetresWithJensenConstants) {
  porous_dam_break({}, 0.02, 0.005);
}

// Akbari's alpha_c = 200, beta_c = 1.1 (the solver's defaults): the dam passes its water 16-23 %
// too easily and the late profiles are 0.023-0.027 m off (measured 0.016 / 0.017 / 0.023 / 0.024
// / 0.027 m, volume 0.55 %); 0.03 m fails if the resistance loses its form again (Eq. 6 as
// printed: 0.032-0.047 m).
TEST(PorousDamBreak, AkbariConstantsWithinThreeCentimetres) {
  porous_dam_break({{"alpha_c: 500, beta_c: 2.117", "alpha_c: 200, beta_c: 1.1"}}, 0.03, 0.01);
}

namespace {

// kg m/s (per unit depth in 2D): the fluid's momentum, with the interstitial velocity.
Eigen::Vector2d momentum_of(const IsphSolver<2>& solver) {
  const auto& p = solver.particles();
  Eigen::Vector2d total = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < p.fluid_count; ++i)
    total += p.mass[i] * p.velocity[i] / p.porosity[i];
  return total;
}

// The force probe a scene names as {kind: force, on: target}: what a user's probes.csv reads.
Eigen::Vector2d force_probe(const IsphSolver<2>& fluid, const std::string& target) {
  cosim::probes::Probe probe;
  probe.kind = cosim::probes::Kind::Force;
  probe.target = target;
  const auto f = measure_probe(fluid, probe);
  return {f[0], f[1]};
}

// Steps to t_end (steps of at most dt_max) and returns the largest imbalance of the fluid's
// momentum, |d(sum m v) - dt (M g - F_walls)| / (dt M |g|), F_walls the fluid's force on all
// walls as its force probe reads it; `after_step` sees the solver after each step.
template <typename AfterStep>
double worst_momentum_imbalance(IsphSolver<2>& fluid, double t_end, double dt_max,
                                AfterStep&& after_step) {
  double mass = 0.0;
  for (std::size_t i = 0; i < fluid.particles().fluid_count; ++i) mass += fluid.particles().mass[i];
  const Eigen::Vector2d weight = mass * fluid.settings().gravity;
  double worst = 0.0;
  while (fluid.time() < t_end - 1e-12) {
    const Eigen::Vector2d before = momentum_of(fluid);
    const double dt = std::min(dt_max, fluid.stable_dt());
    fluid.step(dt);
    const Eigen::Vector2d walls = force_probe(fluid, "walls");
    const Eigen::Vector2d imbalance = momentum_of(fluid) - before - dt * (weight - walls);
    worst = std::max(worst, imbalance.norm() / (dt * weight.norm()));
    after_step(fluid);
  }
  return worst;
}

// What the gate-force tests read at each step of `isph_gate_force.yaml`, by the force probes:
// the gate's force while it holds the column (0.2-0.5 s), the walls' force after the release,
// the volume.
struct GateForceSample {
  double force_sum = 0.0, largest_after_release = 0.0, worst_density = 0.0;
  int samples = 0;
  void observe(const IsphSolver<2>& fluid) {
    worst_density = std::max(worst_density, std::abs(fluid.last_stats().density_error_mean));
    if (fluid.time() > 0.2 && fluid.time() <= 0.5) {
      force_sum += force_probe(fluid, "gate")(0);
      ++samples;
    }
    if (fluid.time() > 0.5)
      largest_after_release = std::max(largest_after_release, force_probe(fluid, "walls").norm());
  }
  double mean_force() const { return force_sum / samples; }
};

constexpr double kGateHydrostatic = 0.5 * 1000.0 * 9.81 * 0.1 * 0.1;  // N/m, rho g H^2 / 2

}  // namespace

// A column held by a gate, then released by the gate rising (`isph_gate_force.yaml`): the force
// on the gate at rest against the hydrostatic one.
TEST(GateForce, HydrostaticOnTheGate) {
  const auto scene = cosim::validation::load_config("isph_gate_force.yaml", schema());
  auto fluid = build_solver<2>(scene);
  GateForceSample gate;
  while (fluid.time() < 0.7 - 1e-12) {
    fluid.step(std::min(1e-3, fluid.stable_dt()));
    gate.observe(fluid);
  }
  std::printf(
      "gate: mean force %.2f N/m over 0.2-0.5 s, hydrostatic %.2f N/m (%+.2f %%); largest wall "
      "force after the release %.1f N/m; largest mean interior density error %.3f %%\n",
      gate.mean_force(), kGateHydrostatic, 100.0 * (gate.mean_force() / kGateHydrostatic - 1.0),
      gate.largest_after_release, 100 * gate.worst_density);
  // 5 %: the pressure integrated over the gate's wetted face (docs/fluid.md).
  EXPECT_NEAR(gate.mean_force(), kGateHydrostatic, 0.05 * kGateHydrostatic);
  EXPECT_GT(gate.largest_after_release, 0.0);
  EXPECT_LT(gate.worst_density, 0.005);  // the volume within 0.5 % over every run
}

// The same scene with Eq. 14 (`pressure_gradient: symmetric`), whose pairs give their two
// particles equal and opposite momentum: the fluid's momentum balances at every step, d(sum m
// v) = dt (M g - F_walls), F_walls the fluid's force on all walls as the solver reports it, to
// round-off; the gate's force is the walls' pair terms, about 2 % below the hydrostatic one.
TEST(GateForce, MomentumBalancedEveryStepWithTheSymmetricGradient) {
  const auto scene = cosim::validation::load_config(
      "isph_gate_force.yaml", schema(),
      {{"particle_spacing: 0.005", "particle_spacing: 0.005\n  pressure_gradient: symmetric"}});
  auto fluid = build_solver<2>(scene);
  GateForceSample gate;
  const double worst_imbalance =
      worst_momentum_imbalance(fluid, 0.7, 1e-3, [&](const IsphSolver<2>& f) { gate.observe(f); });
  std::printf(
      "gate: mean force %.2f N/m over 0.2-0.5 s, hydrostatic %.2f N/m (%+.2f %%); largest "
      "momentum imbalance %.2g dt M g; largest wall force after the release %.1f N/m; largest "
      "mean interior density error %.3f %%\n",
      gate.mean_force(), kGateHydrostatic, 100.0 * (gate.mean_force() / kGateHydrostatic - 1.0),
      worst_imbalance, gate.largest_after_release, 100 * gate.worst_density);
  EXPECT_NEAR(gate.mean_force(), kGateHydrostatic, 0.05 * kGateHydrostatic);
  // Round-off: each step's sums run over some 1,000 particles and their pairs.
  EXPECT_LT(worst_imbalance, 1e-9);
  EXPECT_GT(gate.largest_after_release, 0.0);
  EXPECT_LT(gate.worst_density, 0.005);  // the volume within 0.5 % over every run
}

// The same balance with the sub-particle-scale eddy viscosity, which differs from particle to
// particle (the dam break of `isph_dam_break.yaml` with `smagorinsky: 0.12` and Eq. 14): each
// pair uses the mean of its two viscosities, so it still exchanges equal and opposite momentum.
TEST(GateForce, MomentumBalancedWithTheEddyViscosity) {
  const auto scene = cosim::validation::load_config(
      "isph_dam_break.yaml", schema(),
      {{"particle_spacing: 0.005",
        "particle_spacing: 0.005\n  smagorinsky: 0.12\n  pressure_gradient: symmetric"}});
  auto fluid = build_solver<2>(scene);
  const double worst = worst_momentum_imbalance(fluid, 0.2, 1e-3, [](const IsphSolver<2>&) {});
  std::printf("dam break with smagorinsky 0.12: largest momentum imbalance %.2g dt M g\n", worst);
  EXPECT_LT(worst, 1e-9);
}

// Seepage through a porous layer (configs/validation/isph_porous_seepage.yaml): the water above
// the layer drains through it. The model's answer (Eq. 6 integrated over the water column, p =
// 0 at the surface and below the layer) is an ODE for the height H above the layer: the
// surface's fall over 0.3 s within 10 % of it, the volume within 0.5 % at every step, no
// particle lost, mass exact. (The layer once passed a third of the model's rate:
// the water just outside a zone, where the smoothed porosity is still below 1, had D50 = 0 and
// so an infinite resistance.)
namespace {

template <int D>
void check_seepage_against_the_model(const cosim::scene::Scene& scene) {
  auto fluid = build_solver<D>(scene);
  const auto& p = fluid.particles();
  const std::size_t n = p.fluid_count;
  double mass0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) mass0 += p.mass[i];
  const double top = 0.4, length = 0.1, g = 9.81;
  const double dx = fluid.settings().spacing;
  const Vec<D> lo = fluid.settings().tank_lo, hi = fluid.settings().tank_hi;
  // The surface: the median over the tank's columns (dx wide; dx x dx in 3D) of the top
  // particle above the layer.
  std::array<std::size_t, D - 1> cells{};
  std::size_t columns = 1;
  for (int a = 0; a < D - 1; ++a) {
    cells[a] = static_cast<std::size_t>(std::lround((hi(a) - lo(a)) / dx));
    columns *= cells[a];
  }
  auto height = [&] {
    std::vector<double> column_top(columns, -1.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (p.position[i](D - 1) < top) continue;
      std::size_t c = 0;
      for (int a = D - 2; a >= 0; --a) {
        const auto k = static_cast<std::size_t>(std::max(0.0, (p.position[i](a) - lo(a)) / dx));
        c = c * cells[a] + std::min(cells[a] - 1, k);
      }
      column_top[c] = std::max(column_top[c], p.position[i](D - 1));
    }
    std::sort(column_top.begin(), column_top.end());
    const std::size_t m = columns / 2;
    const double median = columns % 2 ? column_top[m] : 0.5 * (column_top[m - 1] + column_top[m]);
    return median + 0.5 * dx - top;
  };
  const double h0 = height();
  const double worst_density = run_to(fluid, 0.3, 1e-3);
  const double fall = h0 - height();
  // The ODE with the scene's constants (explicit steps of 1e-5 s).
  const PorousZone<D>& zone = fluid.settings().porous_zones.at(0);
  const double eps = zone.porosity, d50 = zone.d50, nu = fluid.settings().viscosity;
  const double cr = 1.0 + 0.34 * (1.0 - eps) / eps;  // Eq. 7
  const double a = fluid.settings().resistance.alpha_c * nu * (1 - eps) * (1 - eps) /
                   (eps * eps * eps * d50 * d50);  // Eq. 9
  const double b =
      fluid.settings().resistance.beta_c * (1 - eps) / (eps * eps * eps * d50);  // Eq. 10
  // Eq. 6 as printed resists with eps rho (a u + b u |u|), the volume-averaged forms with
  // rho (...); the VARANS equation has the layer's inertia C_r / eps where Eq. 6 has C_r.
  using Form = PorousResistance::Form;
  const Form form = fluid.settings().resistance.form;
  const double weight = form == Form::eq6 ? eps : 1.0;
  const double inertia = form == Form::varans ? cr / eps : cr;
  double h = h0, u = 0.0;
  for (double t = 0.0; t < 0.3 - 1e-12; t += 1e-5) {
    const double du = (-g * (h + length) - weight * length * (a * u + b * u * std::abs(u))) /
                      (h + inertia * length);
    u += 1e-5 * du;
    h += 1e-5 * u;
  }
  const double model_fall = h0 - h;
  double mass = 0.0;
  for (std::size_t i = 0; i < n; ++i) mass += p.mass[i];
  std::printf(
      "porous seepage (%dD, %s): the surface fell %.4f m in 0.3 s, the model's ODE %.4f m (%.0f %% "
      "of "
      "it); Darcy velocity at the end: model %.3f m/s; largest mean interior density error "
      "%.2f %%\n",
      D,
      form == Form::varans            ? "VARANS"
      : form == Form::volume_averaged ? "volume-averaged resistance"
                                      : "Eq. 6",
      fall, model_fall, 100.0 * fall / model_fall, -u, 100 * worst_density);
  EXPECT_EQ(p.fluid_count, n);
  EXPECT_LT(worst_density, 0.005);          // the volume within 0.5 % over every validation run
  EXPECT_NEAR(mass, mass0, 1e-12 * mass0);  // the same masses, summed in another order
  EXPECT_NEAR(fall, model_fall, 0.1 * model_fall);
}

}  // namespace

TEST(PorousSeepage, DrainsAtTheModelsRate) {
  check_seepage_against_the_model<2>(
      cosim::validation::load_config("isph_porous_seepage.yaml", schema()));
}

// The same with `resistance: {form: volume_averaged}` (the porous dam break's form): the
// resistance weighs 1 / eps times more, and the layer drains at that model's slower rate.
TEST(PorousSeepage, DrainsAtTheVolumeAveragedModelsRate) {
  check_seepage_against_the_model<2>(cosim::validation::load_config(
      "isph_porous_seepage.yaml", schema(),
      {{"particle_spacing: 0.005",
        "particle_spacing: 0.005\n  resistance: {form: volume_averaged}"}}));
}

// The same case in 3D (configs/validation/isph_porous_seepage_3d.yaml, a square tank of 10 x 10
// columns): the 3D path of the zones' porosity, their ramps and the adaptive smoothing length.
TEST(PorousSeepage, ThreeDimensional) {
  check_seepage_against_the_model<3>(
      cosim::validation::load_config("isph_porous_seepage_3d.yaml", schema()));
}

// `resistance: {form: varans}`: the same resistance as volume_averaged, with the layer's
// inertia C_r / eps of the volume-averaged momentum equation (Eq. 6 has C_r).
TEST(PorousSeepage, DrainsAtTheVaransModelsRate) {
  check_seepage_against_the_model<2>(cosim::validation::load_config(
      "isph_porous_seepage.yaml", schema(),
      {{"particle_spacing: 0.005", "particle_spacing: 0.005\n  resistance: {form: varans}"}}));
}
