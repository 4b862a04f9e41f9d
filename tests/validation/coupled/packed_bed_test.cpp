// Flow through a packed bed against the Ergun equation (configs/validation/coupled_packed_bed.yaml),
// in-process: the fluid library with a kinematic bed of beads placed by the DEM's scene setup.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "../config_scene.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "cosim/isph/scene_setup.hpp"

namespace {

using cosim::Vec;

TEST(PackedBed, PressureDropMatchesErgun) {
  const auto scene = cosim::validation::load_config(
      "coupled_packed_bed.yaml",
      cosim::scene::scene_schema(cosim::isph::fluid_section_schema(),
                                 cosim::dem::solid_section_schema()));
  const auto dem = cosim::dem::build_solver<2>(scene);
  const double speed = 0.01;  // m/s, the bed's, downwards
  cosim::isph::SolidSample<2> bed;
  const auto& beads = dem.particles();
  double bed_lo = 1e9, bed_hi = -1e9;
  for (std::size_t k = 0; k < beads.size(); ++k) {
    bed.id.push_back(beads.id[k]);
    bed.position.push_back(beads.position[k]);
    bed.velocity.emplace_back(0.0, -speed);
    bed.diameter.push_back(2.0 * beads.radius[k]);
    bed.density.push_back(beads.density[k]);
    bed_lo = std::min(bed_lo, beads.position[k](1) - 0.5 * 2.0 * beads.radius[k]);
    bed_hi = std::max(bed_hi, beads.position[k](1) + 0.5 * 2.0 * beads.radius[k]);
  }
  auto fluid = cosim::isph::build_solver<2>(scene);
  const double length_of_bed = bed_hi - bed_lo;
  const double dx = fluid.settings().spacing, rho = fluid.settings().density;
  const double mu = rho * fluid.settings().viscosity, g = 9.81, d = 2.7e-3;
  const double dt = 1e-3, t_end = 0.2;
  double sum_excess = 0.0;
  int samples = 0;
  while (fluid.time() < t_end - 1e-12) {
    for (auto& x : bed.position) x(1) -= speed * dt;
    const double shift = speed * (fluid.time() + dt);
    fluid.set_solids(bed);
    fluid.step(std::min(dt, fluid.stable_dt()));
    if (fluid.time() < 0.1) continue;
    // Mean pressure and height of the fluid in a band below and one above the bed, two to four
    // spacings away from it (outside its smoothed edge).
    const auto& p = fluid.particles();
    double p_sum[2] = {0, 0}, y_sum[2] = {0, 0};
    int n[2] = {0, 0};
    for (std::size_t i = 0; i < p.fluid_count; ++i) {
      const double y = p.position[i](1);
      const int band = y < bed_lo - shift - 2 * dx && y > bed_lo - shift - 4 * dx   ? 0
                       : y > bed_hi - shift + 2 * dx && y < bed_hi - shift + 4 * dx ? 1
                                                                                    : -1;
      if (band < 0) continue;
      p_sum[band] += p.pressure[i];
      y_sum[band] += y;
      ++n[band];
    }
    ASSERT_GT(n[0], 0);
    ASSERT_GT(n[1], 0);
    const double dp = p_sum[0] / n[0] - p_sum[1] / n[1];
    const double hydrostatic = rho * g * (y_sum[1] / n[1] - y_sum[0] / n[0]);
    sum_excess += dp - hydrostatic;
    if (std::getenv("PACKED_BED_DEBUG")) {
      const auto& ex = fluid.exchange();
      double eps_s = 0, vf = 0, fy = 0;
      int inner = 0;
      for (std::size_t k = 0; k < bed.size(); ++k) {
        fy += ex.drag[k](1);
        const double y = bed.position[k](1) - (bed_lo - shift);
        if (y < 3 * d || y > length_of_bed - 3 * d) continue;
        eps_s += ex.porosity[k];
        vf += ex.fluid_velocity[k](1);
        ++inner;
      }
      if (fluid.time() > 0.199) {
        double col[12] = {0}, ecol[12] = {0};
        int ncol[12] = {0};
        for (std::size_t k = 0; k < bed.size(); ++k) {
          const int c = std::min(11, static_cast<int>(bed.position[k](0) / d));
          col[c] += ex.fluid_velocity[k](1);
          ecol[c] += ex.porosity[k];
          ++ncol[c];
        }
        for (int c = 0; c < 12; ++c) std::printf("col %d vf %.4f eps %.3f\n", c, col[c] / ncol[c], ecol[c] / ncol[c]);
      }
      std::printf("t %.3f dp_excess %.1f eps_s %.3f vf %.4f sum drag/(d W) %.1f\n", fluid.time(),
                  dp - hydrostatic, eps_s / inner, vf / inner, fy / (d * 0.0324));
    }
    ++samples;
  }
  const double eps = 1.0 - std::numbers::pi / 6.0;  // touching spheres on a square lattice, slab d
  const double length = bed_hi - bed_lo;
  const double ergun = (150.0 * mu * (1 - eps) * (1 - eps) * speed / (eps * eps * eps * d * d) +
                        1.75 * (1 - eps) * rho * speed * speed / (eps * eps * eps * d)) *
                       length;
  const double measured = sum_excess / samples;
  std::printf("packed bed: pressure drop %.1f Pa, Ergun %.1f Pa (%+.1f %%), eps = %.3f, L = %.4f m\n",
              measured, ergun, 100.0 * (measured - ergun) / ergun, eps, length);
  EXPECT_NEAR(measured, ergun, 0.05 * ergun);
}

}  // namespace
