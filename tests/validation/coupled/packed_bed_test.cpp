// Flow through a packed bed against the Ergun equation
// (configs/validation/coupled_packed_bed.yaml), in-process: the fluid library with a kinematic bed
// of beads placed by the DEM's scene setup.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../config_scene.hpp"
#include "../coupled_loop.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "cosim/isph/scene_setup.hpp"

namespace {

// The vertical moment sum_j V_j (dW/dr) y_ij^2 / r_ij of the kernel gradient at fluid particle i
// over all particles with a density: 1 where the particles sample the kernel well, so that the
// SPH gradient of a linear field is exact; below 1 where they are too few.
template <int D>
double gradient_moment_y(const cosim::isph::IsphSolver<D>& fluid, std::size_t i) {
  const auto& p = fluid.particles();
  const double support = fluid.kernel().support();
  double moment = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const cosim::Vec<D> r = p.position[i] - p.position[j];
    const double dist = r.norm();
    if (dist >= support || dist == 0.0 || !(p.density[j] > 0.0)) continue;
    moment -= p.mass[j] / p.density[j] * fluid.kernel().dw_dr(dist) * r(1) * r(1) / dist;
  }
  return moment;
}

// Ergun's equation holds for a uniform bed, so the test asserts the pressure gradient between a
// quarter and three quarters of the bed's length, away from the smoothed porosity of its ends
// (the drop across the whole bed is printed too: 12 rows with a kernel of 2-3 rows lose about a
// fifth of it to the ends). With the fluid's defaults the interior reads +35 %: the fluid in the
// bed, thinned to about 8 neighbours, reads gradients short (the moment printed: 0.83) and
// over-reads its mass. The scene names the adaptive smoothing length (the thinned fluid keeps
// its neighbours), the corrected gradient and the extrapolated wall pressure; the test also
// asserts that the liquid inside passes at the speed continuity asks for, so that the match is
// not bought with a wrong flow (docs/validation.md).
TEST(PackedBed, PressureDropMatchesErgun) {
  const auto scene = cosim::validation::load_config(
      "coupled_packed_bed.yaml", cosim::scene::scene_schema(cosim::isph::fluid_section_schema(),
                                                            cosim::dem::solid_section_schema()));
  const auto dem = cosim::dem::build_solver<2>(scene);
  // m/s, the bed's, downwards: the velocity of its fixed (kinematic) beads
  const double speed = -dem.particles().velocity[0](1);
  ASSERT_TRUE(dem.particles().fixed[0] && speed > 0.0) << "the scene's bed is not kinematic";
  const auto& beads = dem.particles();
  auto bed = cosim::validation::sample_of<2>(beads);
  double bed_lo = 1e9, bed_hi = -1e9;
  for (std::size_t k = 0; k < beads.size(); ++k) {
    bed_lo = std::min(bed_lo, beads.position[k](1) - beads.radius[k]);
    bed_hi = std::max(bed_hi, beads.position[k](1) + beads.radius[k]);
  }
  auto fluid = cosim::isph::build_solver<2>(scene, bed);
  fluid.set_solids(bed);
  fluid.relax_initial_state();
  const double dx = fluid.settings().spacing, rho = fluid.settings().density;
  const double mu = rho * fluid.settings().viscosity, g = 9.81, d = 2.0 * beads.radius[0];
  const double dt = 1e-3, t_end = 0.2;
  const double eps = 1.0 - std::numbers::pi / 6.0;  // touching spheres on a square lattice, slab d
  const double width = 0.0324;                      // m, the tank's
  double sum_excess = 0.0, sum_porosity = 0.0, sum_fluid_speed = 0.0, sum_drag = 0.0;
  double sum_gradient = 0.0, sum_interior_porosity = 0.0, sum_interior_speed = 0.0,
         sum_interior_drag = 0.0;
  std::size_t interior_beads = 0;
  double sum_moment = 0.0, sum_mass_ratio = 0.0;
  std::size_t moment_samples = 0;
  int samples = 0;
  while (fluid.time() < t_end - 1e-12) {
    fluid.set_solids(bed);
    const double step = std::min(dt, fluid.stable_dt());
    fluid.step(step);
    for (auto& x : bed.position) x(1) -= speed * step;
    const double shift = speed * fluid.time();
    if (fluid.time() < 0.1) continue;
    // Mean pressure and height of the fluid in a band below and one above the bed, two to four
    // spacings away from it (outside its smoothed edge).
    const auto& p = fluid.particles();
    // Bands 2 and 3: inside the bed, a quarter of its length from either end (away from the
    // smoothed porosity of its edges), for the pressure gradient of the uniform bed.
    const double lo = bed_lo - shift, hi = bed_hi - shift, quarter = 0.25 * (hi - lo);
    double p_sum[4] = {0, 0, 0, 0}, y_sum[4] = {0, 0, 0, 0};
    int n[4] = {0, 0, 0, 0};
    for (std::size_t i = 0; i < p.fluid_count; ++i) {
      const double y = p.position[i](1);
      const int band = y < lo - 2 * dx && y > lo - 4 * dx               ? 0
                       : y > hi + 2 * dx && y < hi + 4 * dx             ? 1
                       : y > lo + quarter - dx && y < lo + quarter + dx ? 2
                       : y > hi - quarter - dx && y < hi - quarter + dx ? 3
                                                                        : -1;
      if (band < 0) continue;
      p_sum[band] += p.pressure[i];
      y_sum[band] += y;
      ++n[band];
    }
    // The fluid inside: the gradient operator's moment and the mass per area against eps rho.
    double mass_inside = 0.0;
    for (std::size_t i = 0; i < p.fluid_count; ++i) {
      const double y = p.position[i](1);
      if (y <= lo + quarter || y >= hi - quarter) continue;
      mass_inside += p.mass[i];
      sum_moment += gradient_moment_y(fluid, i);
      ++moment_samples;
    }
    sum_mass_ratio += mass_inside / (width * 2.0 * quarter) / (eps * rho);
    ASSERT_GT(n[2], 0);
    ASSERT_GT(n[3], 0);
    const double y2 = y_sum[2] / n[2], y3 = y_sum[3] / n[3];
    sum_gradient += (p_sum[2] / n[2] - p_sum[3] / n[3]) / (y3 - y2) - rho * g;
    ASSERT_GT(n[0], 0);
    ASSERT_GT(n[1], 0);
    const double dp = p_sum[0] / n[0] - p_sum[1] / n[1];
    sum_excess += dp - rho * g * (y_sum[1] / n[1] - y_sum[0] / n[0]);
    ++samples;
    const auto& exchange = fluid.exchange();
    for (std::size_t k = 0; k < bed.size(); ++k) {
      const double y = bed.position[k](1);
      if (y > lo + quarter && y < hi - quarter) {
        sum_interior_porosity += exchange.porosity[k];
        sum_interior_speed += exchange.fluid_velocity[k](1);
        sum_interior_drag += exchange.drag[k](1);
        ++interior_beads;
      }
      sum_porosity += exchange.porosity[k];
      sum_fluid_speed += exchange.fluid_velocity[k](1);
      sum_drag += exchange.drag[k](1);
    }
  }
  const double length = bed_hi - bed_lo;
  const double ergun = (150.0 * mu * (1 - eps) * (1 - eps) * speed / (eps * eps * eps * d * d) +
                        1.75 * (1 - eps) * rho * speed * speed / (eps * eps * eps * d)) *
                       length;
  const double measured = sum_excess / samples;
  const double beads_n = static_cast<double>(bed.size() * samples);
  std::printf(
      "packed bed: pressure drop %.1f Pa, Ergun %.1f Pa (%+.1f %%), eps = %.3f; at the "
      "beads: eps %.3f, fluid velocity %.4f m/s (continuity: %.4f), drag / (eps d W) "
      "%.1f Pa\n",
      measured, ergun, 100.0 * (measured - ergun) / ergun, eps, sum_porosity / beads_n,
      sum_fluid_speed / beads_n, (1 - eps) * speed / eps, sum_drag / samples / (eps * d * width));
  const double gradient = sum_gradient / samples, ergun_gradient = ergun / length;
  std::printf(
      "packed bed interior: pressure gradient %.0f Pa/m, Ergun %.0f Pa/m (%+.1f %%); at the "
      "interior beads: eps %.3f, fluid velocity %.4f m/s, drag per bed volume %.0f Pa/m; the "
      "fluid there: gradient moment %.3f, mass per area / (eps rho) %.3f\n",
      gradient, ergun_gradient, 100.0 * (gradient - ergun_gradient) / ergun_gradient,
      sum_interior_porosity / static_cast<double>(interior_beads),
      sum_interior_speed / static_cast<double>(interior_beads),
      sum_interior_drag / static_cast<double>(interior_beads) / (d * d * d),
      sum_moment / static_cast<double>(moment_samples), sum_mass_ratio / samples);
  EXPECT_NEAR(gradient, ergun_gradient, 0.05 * ergun_gradient);
  // The liquid inside against continuity. On the defaults it reads 9 % slow (0.0100 against
  // 0.0110 m/s), and the fluid particles' own Darcy velocity there as much (0.0048 against
  // 0.0052 m/s): the fluid passes too little through the bed, not only the beads' reading of
  // it. An open defect (docs/validation.md), bounded at 10 % so that it cannot grow unseen.
  const double continuity = (1 - eps) * speed / eps;
  EXPECT_NEAR(sum_interior_speed / static_cast<double>(interior_beads), continuity,
              0.10 * continuity);
}

}  // namespace
