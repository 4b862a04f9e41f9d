// The fluid side of the overlap model: drag laws, porosity from solids, exact action-reaction.
#include "cosim/isph/solid_interaction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace cosim::isph {
namespace {

constexpr double kRho = 1000.0, kNu = 1e-6, kMu = kRho * kNu;
constexpr double kD = 2.7e-3;
const double kVs = std::numbers::pi * kD * kD * kD / 6.0;
// A tank far wider than the cases below: no wall truncates their kernels.
template <int D>
Vec<D> kFarLo() {
  return Vec<D>::Constant(-1.0);
}
template <int D>
Vec<D> kFarHi() {
  return Vec<D>::Constant(1.0);
}

DragInputs inputs(double eps, double speed) {
  return {eps, kD, kVs, speed, kRho, kMu, 200.0, 1.1};
}

TEST(DragLaw, AkbariIsEq37WithTheEpsFactorsOfEq11) {
  // Eq. 37 with Eq. 11: F = rho_bar (a eps v_r + b eps^2 |v_r| v_r) V_s / (1 - eps), a and b of
  // Eqs. 9-10 with D50 = d; it must expand to Eq. 38, which drag_factor implements.
  for (double eps : {0.35, 0.5, 0.8, 0.95}) {
    for (double v : {1e-4, 0.01, 0.3}) {
      const double a = 200.0 * kNu * (1 - eps) * (1 - eps) / (eps * eps * eps * kD * kD);
      const double b = 1.1 * (1 - eps) / (eps * eps * eps * kD);
      const double eq37 = eps * kRho * (a * eps * v + b * eps * eps * v * v) * kVs / (1 - eps);
      EXPECT_NEAR(drag_factor(DragLaw::Akbari, inputs(eps, v)) * v, eq37, 1e-12 * eq37);
    }
  }
}

TEST(DragLaw, AkbariLosesItsViscousTermAsPorosityGoesToOne) {
  const double slow = 1e-5;
  const double at_one = drag_factor(DragLaw::Akbari, inputs(1.0, slow));
  const double stokes = 3.0 * std::numbers::pi * kMu * kD;
  EXPECT_LT(at_one, 0.01 * stokes);  // what the paper names as its weak point
}

TEST(DragLaw, WenYuOfALoneSphereIsSchillerNaumann) {
  for (double v : {1e-4, 0.01, 0.3, 3.0}) {
    const double re = kRho * kD * v / kMu;
    const double expected =
        0.5 * schiller_naumann(re) * kRho * v * v * std::numbers::pi * kD * kD / 4.0;
    const double f = drag_factor(DragLaw::ErgunWenYu, inputs(1.0, v)) * v;
    EXPECT_NEAR(f, expected, 1e-10 * expected) << "v = " << v;
  }
}

TEST(DragLaw, BlendIsSmoothAcrossTheSwitchAndMatchesEachLawAwayFromIt) {
  const double v = 0.05;
  const double below = drag_factor(DragLaw::Blended, inputs(0.8 - 1e-7, v));
  const double above = drag_factor(DragLaw::Blended, inputs(0.8 + 1e-7, v));
  EXPECT_NEAR(below, above, 1e-5 * below);
  // The switched law jumps there.
  const double jump = drag_factor(DragLaw::ErgunWenYu, inputs(0.8 - 1e-7, v)) /
                      drag_factor(DragLaw::ErgunWenYu, inputs(0.8 + 1e-7, v));
  EXPECT_GT(std::abs(jump - 1.0), 0.05);
  for (double eps : {0.4, 0.6}) {
    const double e = drag_factor(DragLaw::ErgunWenYu, inputs(eps, v));
    EXPECT_NEAR(drag_factor(DragLaw::Blended, inputs(eps, v)), e, 0.01 * e);
  }
  const double w = drag_factor(DragLaw::ErgunWenYu, inputs(0.97, v));
  EXPECT_NEAR(drag_factor(DragLaw::Blended, inputs(0.97, v)), w, 0.01 * w);
}

TEST(DragLaw, TerminalSpeedBalancesTheSubmergedWeight) {
  for (DragLaw law : {DragLaw::Akbari, DragLaw::ErgunWenYu, DragLaw::Blended}) {
    const double v = terminal_speed(law, 0.9, kD, 2500.0, kRho, kNu, 9.81);
    const double drag = drag_factor(law, inputs(0.9, v)) * v;
    EXPECT_NEAR(drag, 1500.0 * kVs * 9.81, 1e-9 * drag) << drag_law_name(law);
  }
  // Stokes regime of a lone sphere.
  const double nu = 1e-2;
  const double stokes = 1500.0 * 9.81 * kD * kD / (18.0 * kRho * nu);
  EXPECT_NEAR(terminal_speed(DragLaw::ErgunWenYu, 1.0, kD, 2500.0, kRho, nu, 9.81), stokes,
              0.01 * stokes);
}

// A square lattice of fluid particles (spacing dx) and a finer lattice of solids.
template <int D>
FluidParticles<D> fluid_lattice(int n, double dx, double porosity) {
  FluidParticles<D> p;
  const int count = D == 2 ? n * n : n * n * n;
  for (int k = 0; k < count; ++k) {
    Vec<D> x;
    int rest = k;
    for (int a = 0; a < D; ++a) {
      x(a) = (rest % n + 0.5) * dx;
      rest /= n;
    }
    p.add(static_cast<std::uint64_t>(k), x, Vec<D>::Zero(), kRho * porosity * std::pow(dx, D));
  }
  p.fluid_count = p.size();
  for (auto& e : p.porosity) e = porosity;
  return p;
}

TEST(Porosity, UniformBedGivesItsSolidFractionInside) {
  // Beads of diameter d on a square lattice of spacing s in a 2D slab of depth d: the solid
  // fraction is (pi d^3 / 6) / (d s^2).
  const double dx = kD, s = 1.2 * kD;
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  SolidInteraction<2> interaction({DragLaw::Akbari, std::nullopt, 0.3, 0.0, 200.0, 1.1}, kernel,
                                  kRho, kNu, Vec<2>(0, -9.81), kFarLo<2>(), kFarHi<2>());
  SolidSample<2> solids;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) {
      solids.id.push_back(static_cast<std::uint64_t>(i * 40 + j));
      solids.position.emplace_back((i + 0.5) * s, (j + 0.5) * s);
      solids.velocity.emplace_back(0.0, 0.0);
      solids.diameter.push_back(kD);
      solids.density.push_back(2500.0);
    }
  }
  interaction.set_solids(solids);
  const auto fluid = fluid_lattice<2>(40, dx, 1.0);
  const auto fraction = interaction.solid_fraction(fluid).value;
  const double expected = std::numbers::pi * kD * kD / 6.0 / (s * s);
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const Vec<2> x = fluid.position[i];
    if (x.minCoeff() < 4 * dx || x.maxCoeff() > 36 * dx) continue;
    EXPECT_NEAR(fraction[i], expected, 0.03 * expected) << "particle " << i;
  }
}

// Eq. 22 beside the walls: each bead's kernel is normalized over its part inside the tank at the
// fluid particle, so a bed filling the tank reads its solid fraction up to the walls and into
// the corners, and the tank holds the volume of its beads, however wide their kernels (here
// 1.3 d against the fluid's 1.3 dx at dx = d / 3).
TEST(Porosity, ABedFillingTheTankReadsItsSolidFractionUpToTheWalls) {
  const double dx = kD / 3, width = 24 * kD;
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  SolidInteraction<2> interaction({DragLaw::Akbari, std::nullopt, 0.3, 0.0, 200.0, 1.1}, kernel,
                                  kRho, kNu, Vec<2>(0, -9.81), Vec<2>::Zero(),
                                  Vec<2>::Constant(width));
  SolidSample<2> solids;
  double solid_volume = 0.0;
  for (int i = 0; i < 24; ++i) {
    for (int j = 0; j < 24; ++j) {
      solids.id.push_back(static_cast<std::uint64_t>(i * 24 + j));
      solids.position.emplace_back((i + 0.5) * kD, (j + 0.5) * kD);
      solids.velocity.emplace_back(0.0, 0.0);
      solids.diameter.push_back(kD);
      solids.density.push_back(2500.0);
    }
  }
  interaction.set_solids(solids);
  for (std::size_t k = 0; k < solids.size(); ++k) solid_volume += interaction.porosity_volume(k);
  const auto fluid = fluid_lattice<2>(72, dx, 1.0);  // the tank's lattice at dx
  const auto fraction = interaction.solid_fraction(fluid).value;
  double held = 0.0, corner = 0.0, wall = 0.0, lo = 1.0, hi = 0.0;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    held += fraction[i] * dx * dx;
    const Vec<2>& x = fluid.position[i];
    if (x.maxCoeff() < kD) corner = std::max(corner, fraction[i]);
    if (x(0) < kD && x(1) > 6 * kD && x(1) < 18 * kD) wall = std::max(wall, fraction[i]);
    if (x.minCoeff() > 6 * kD && x.maxCoeff() < 18 * kD) {
      lo = std::min(lo, fraction[i]);
      hi = std::max(hi, fraction[i]);
    }
  }
  std::printf(
      "bed filling the tank: solid fraction %.4f - %.4f inside, up to %.4f at a wall, "
      "%.4f in a corner; %.4f of its volume held\n",
      lo, hi, wall, corner, held / solid_volume);
  // Touching beads on a square lattice; the kernel sums of discrete beads read a few per cent
  // off beside a wall, and the corner's share of a radial kernel is near, not equal to, the
  // product of the two walls' shares.
  const double interior = std::numbers::pi / 6.0;
  EXPECT_NEAR(lo, interior, 0.02 * interior);
  EXPECT_NEAR(hi, interior, 0.02 * interior);
  EXPECT_NEAR(wall, interior, 0.05 * interior) << "the solid fraction at a wall";
  EXPECT_NEAR(corner, interior, 0.1 * interior) << "the corner's solid fraction";
  EXPECT_NEAR(held, solid_volume, 0.02 * solid_volume);
}

// coupling_width: the coupling kernel's smoothing length over the fluid's (the reaction then
// reaches fluid particles beyond the fluid kernel's support, which the balance must include).
template <int D>
void check_exchange_balance(double coupling_width = 1.0) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dx = kD;
  const Kernel<D> kernel(KernelType::WendlandC2, 1.3 * dx);
  SolidInteraction<D> interaction(
      {DragLaw::Blended, BuoyancyModel::PressureGradient, 0.3, 0.0, 200.0, 1.1, coupling_width},
      kernel, kRho, kNu, Vec<D>::UnitY() * -9.81, kFarLo<D>(), kFarHi<D>());
  auto fluid = fluid_lattice<D>(D == 2 ? 30 : 10, dx, 0.6);
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    for (int a = 0; a < D; ++a) {
      fluid.position[i](a) += 0.2 * dx * (u(random) - 0.5);
      fluid.velocity[i](a) = 0.1 * (u(random) - 0.5);
    }
    fluid.pressure[i] = 1000.0 * u(random);
  }
  SolidSample<D> solids;
  const double span = (D == 2 ? 30 : 10) * dx;
  for (int k = 0; k < 60; ++k) {
    Vec<D> x, v;
    for (int a = 0; a < D; ++a) {
      x(a) = span * (0.1 + 0.8 * u(random));
      v(a) = 0.3 * (u(random) - 0.5);
    }
    solids.id.push_back(static_cast<std::uint64_t>(100 + k));
    solids.position.push_back(x);
    solids.velocity.push_back(v);
    solids.diameter.push_back(kD);
    solids.density.push_back(2500.0);
  }
  interaction.set_solids(solids);
  std::vector<double> volume(fluid.size());
  for (std::size_t i = 0; i < fluid.size(); ++i)
    volume[i] = fluid.mass[i] / (kRho * fluid.porosity[i]);
  CellGrid<D> grid;
  grid.build(fluid.position, kernel.support());
  std::vector<Vec<D>> on_fluid;
  const auto exchange = interaction.exchange(fluid, volume, grid, on_fluid);
  Vec<D> total = Vec<D>::Zero();
  double scale = 0.0;
  for (std::size_t k = 0; k < solids.size(); ++k) {
    total += exchange.drag[k];
    scale += exchange.drag[k].norm();
  }
  for (const auto& f : on_fluid) total += interaction.force_depth(0) * f;
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(total.norm(), 1e-13 * scale) << "drag on solids plus its reaction on the fluid";
  // Buoyancy -V_s grad p is not a reaction pair (Eq. 6 carries it), so the sent force differs.
  double buoyancy = 0.0;
  for (std::size_t k = 0; k < solids.size(); ++k)
    buoyancy += (exchange.force[k] - exchange.drag[k]).norm();
  EXPECT_GT(buoyancy, 0.0);
}

TEST(Exchange, DragAndReactionSumToZeroIn2D) {
  check_exchange_balance<2>();
}
TEST(Exchange, DragAndReactionSumToZeroIn3D) {
  check_exchange_balance<3>();
}
TEST(Exchange, DragAndReactionSumToZeroWithAWideCouplingKernel) {
  check_exchange_balance<2>(2.0);
  check_exchange_balance<3>(2.0);
}

// With a wider coupling kernel the fluid velocity read at a solid averages over more fluid: in
// a uniform flow it is still that flow (the weights stay normalized), and the reaction reaches
// fluid particles outside the fluid kernel's support.
TEST(Exchange, WideCouplingKernelReadsAUniformFlowAndSpreadsTheReaction) {
  const double dx = kD;
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  auto fluid = fluid_lattice<2>(30, dx, 1.0);
  for (auto& v : fluid.velocity) v = Vec<2>(0.05, -0.02);
  std::vector<double> volume(fluid.size());
  for (std::size_t i = 0; i < fluid.size(); ++i) volume[i] = fluid.mass[i] / kRho;
  SolidSample<2> solid;
  solid.id = {1};
  solid.position = {Vec<2>(15.2 * dx, 14.9 * dx)};
  solid.velocity = {Vec<2>::Zero()};
  solid.diameter = {kD};
  solid.density = {2500.0};
  std::size_t reached[2] = {0, 0};
  for (int w = 0; w < 2; ++w) {
    SolidInteraction<2> interaction(
        {DragLaw::ErgunWenYu, std::nullopt, 0.3, 0.0, 200.0, 1.1, w == 0 ? 1.0 : 2.0}, kernel, kRho,
        kNu, Vec<2>::UnitY() * -9.81, kFarLo<2>(), kFarHi<2>());
    interaction.set_solids(solid);
    CellGrid<2> grid;
    grid.build(fluid.position, kernel.support());
    std::vector<Vec<2>> on_fluid;
    const auto exchange = interaction.exchange(fluid, volume, grid, on_fluid);
    EXPECT_NEAR(exchange.fluid_velocity[0](0), 0.05, 1e-12);
    EXPECT_NEAR(exchange.fluid_velocity[0](1), -0.02, 1e-12);
    for (const auto& f : on_fluid) reached[w] += f.norm() > 0.0;
  }
  EXPECT_GT(reached[1], 3 * reached[0]) << "the wide kernel should spread the reaction";
}

// Still water beside a wall: the buoyancy -V_s grad p of a bead touching the wall is the
// hydrostatic rho g V_s, upwards, whatever the wall particles' pressures (they are the PPE's
// boundary condition, not the pressure at their place; with them in the gradient a bead beside
// a wall in still water was pushed off it by up to half its weight, the dense bed of the
// stability suite).
TEST(Exchange, BuoyancyBesideAWallIsHydrostatic) {
  const double dx = kD, g = 9.81, depth = 30 * dx;
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  auto fluid = fluid_lattice<2>(30, dx, 1.0);
  for (std::size_t i = 0; i < fluid.size(); ++i)
    fluid.pressure[i] = kRho * g * (depth - fluid.position[i](1));
  for (int column = 0; column < 3; ++column) {  // the wall at x = 0 and two dummy rows behind
    for (int row = 0; row < 30; ++row) {
      const Vec<2> x(-(column + 0.5) * dx, (row + 0.5) * dx);
      fluid.add(static_cast<std::uint64_t>(1000 + 30 * column + row), x, Vec<2>::Zero(),
                kRho * dx * dx, 0, column > 0);
      fluid.pressure.back() = 0.5 * kRho * g * (depth - x(1));  // far from the fluid's
    }
  }
  std::vector<double> volume(fluid.size(), dx * dx);
  SolidSample<2> bead;
  bead.id = {1};
  bead.position = {Vec<2>(0.5 * kD, 15.3 * dx)};
  bead.velocity = {Vec<2>::Zero()};
  bead.diameter = {kD};
  bead.density = {2500.0};
  SolidInteraction<2> interaction(
      {std::nullopt, BuoyancyModel::PressureGradient, 0.3, 0.0, 200.0, 1.1}, kernel, kRho, kNu,
      Vec<2>::UnitY() * -g, kFarLo<2>(), kFarHi<2>());
  interaction.set_solids(bead);
  CellGrid<2> grid;
  grid.build(fluid.position, kernel.support());
  std::vector<Vec<2>> on_fluid;
  const auto exchange = interaction.exchange(fluid, volume, grid, on_fluid);
  const double archimedes = kRho * g * kVs;
  EXPECT_NEAR(exchange.force[0](1), archimedes, 0.01 * archimedes);
  EXPECT_LT(std::abs(exchange.force[0](0)), 0.01 * archimedes) << "pushed off the wall";
}

}  // namespace
}  // namespace cosim::isph
