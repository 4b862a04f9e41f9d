// An elastic (e = 1), frictionless gas in a closed box without gravity: total energy (kinetic +
// spring) must not drift. CI size: 2000 discs / 1000 spheres over 2e4 steps, drift below
// 0.1 %; the 10k-particle, 1e5-step version is bench/dem_energy (docs/validation.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include "cosim/dem/dem_solver.hpp"

using namespace cosim::dem;

namespace {

template <int D>
double energy_drift(std::size_t n, unsigned steps) {
  ContactLaw law;
  law.normal_stiffness = 1000.0;
  law.restitution = 1.0;
  const double d = 2.7e-3;
  const int side = static_cast<int>(std::ceil(std::pow(static_cast<double>(n), 1.0 / D)));
  const double box = side * 1.5 * d;
  WallSet<D> walls;
  for (int a = 0; a < D; ++a) {
    Vec<D> e = Vec<D>::Zero();
    e(a) = 1;
    walls.planes.push_back({"min", Vec<D>::Zero(), e});
    walls.planes.push_back({"max", Vec<D>::Constant(box), -e});
  }
  ParticleStore<D> p;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    Vec<D> x, v;
    std::size_t rest = k;
    for (int a = 0; a < D; ++a, rest /= side) {
      x(a) = (0.75 + 1.5 * static_cast<double>(rest % side)) * d;
      v(a) = 0.5 * u(random);
    }
    p.add(k, x, v, d, 2500);
  }
  DemSettings<D> s;
  s.contact = law;
  s.rotation = false;
  s.steps_per_contact = std::getenv("COSIM_SPC") ? std::atof(std::getenv("COSIM_SPC")) : 40;
  DemSolver<D> solver(s, std::move(p), walls);
  const double e0 = solver.energy().total();
  const double h = solver.stable_dt();
  double worst = 0;
  for (unsigned k = 0; k < steps; k += 1000) {
    solver.advance(1000 * h, 1000);
    worst = std::max(worst, std::abs(solver.energy().total() - e0) / e0);
    if (std::getenv("COSIM_VERBOSE")) std::printf("%u %.3e\n", k, (solver.energy().total() - e0) / e0);
  }
  EXPECT_GT(solver.contact_summary().particle_contacts + solver.contact_summary().wall_contacts, 0u);
  return worst;
}

}  // namespace

TEST(EnergyConservation, ElasticGas2D) { EXPECT_LT(energy_drift<2>(2000, 20000), 1e-3); }
TEST(EnergyConservation, ElasticGas3D) { EXPECT_LT(energy_drift<3>(1000, 20000), 1e-3); }
