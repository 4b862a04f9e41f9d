#include <gtest/gtest.h>

#include <omp.h>

#include <filesystem>
#include <random>

#include "cosim/common/hdf5_io.hpp"
#include "cosim/dem/dem_solver.hpp"

using namespace cosim::dem;

namespace {

ContactLaw glass(double friction = 0.2) {
  ContactLaw law;
  law.normal_stiffness = 1000.0;
  law.restitution = 0.5;
  law.tangential_stiffness = 2.0 / 7.0 * 1000.0;
  law.friction = friction;
  return law;
}

// A cloud of beads in free space with random velocities and spins.
template <int D>
DemSolver<D> cloud(std::size_t n, double friction, double rolling = 0.0) {
  ParticleStore<D> p;
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double d = 2.7e-3;
  const int side = static_cast<int>(std::ceil(std::pow(static_cast<double>(n), 1.0 / D)));
  for (std::size_t k = 0; k < n; ++k) {
    Vec<D> x, v;
    std::size_t rest = k;
    for (int a = 0; a < D; ++a, rest /= side) {
      x(a) = 1.02 * d * static_cast<double>(rest % side);
      v(a) = 0.2 * u(random);
    }
    p.add(k + 100, x, v, d * (1.0 + 0.1 * u(random)) / 1.1, 2500);
    for (int a = 0; a < (D == 2 ? 1 : 3); ++a) p.angular_velocity.back()(a) = 50.0 * u(random);
  }
  DemSettings<D> s;
  s.contact = glass(friction);
  s.contact->rolling_friction = rolling;
  return DemSolver<D>(s, std::move(p), {});
}

// Beads poured into a tank under gravity from the cloud's lattice: pairs, walls, friction and
// rolling resistance all act.
template <int D>
DemSolver<D> poured(std::size_t n) {
  auto free_cloud = cloud<D>(n, 0.3, 0.05);
  ParticleStore<D> p = free_cloud.particles();
  DemSettings<D> s = free_cloud.settings();
  s.gravity = Vec<D>::Zero();
  s.gravity(1) = -9.81;
  WallSet<D> walls;
  walls.add_tank(Vec<D>::Constant(-0.0015), Vec<D>::Constant(0.06));
  return DemSolver<D>(s, std::move(p), walls);
}

template <int D>
Vec<D> momentum(const ParticleStore<D>& p) {
  Vec<D> m = Vec<D>::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) m += p.mass[i] * p.velocity[i];
  return m;
}

template <int D>
Spin<D> angular_momentum(const ParticleStore<D>& p) {
  Spin<D> l = Spin<D>::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    l += moment<D>(p.position[i], p.mass[i] * p.velocity[i]) + p.inertia[i] * p.angular_velocity[i];
  }
  return l;
}

}  // namespace

TEST(ContactLaw, DampingRatioReproducesRestitution) {
  for (double e : {0.1, 0.5, 0.9, 1.0}) {
    ContactLaw law = glass();
    law.restitution = e;
    const double zeta = law.damping_ratio();
    EXPECT_NEAR(std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)), e, 1e-14);
  }
}

template <int D>
void check_conservation(double friction, double rolling) {
  auto solver = cloud<D>(400, friction, rolling);
  const Vec<D> p0 = momentum(solver.particles());
  const Spin<D> l0 = angular_momentum(solver.particles());
  const double e0 = solver.energy().kinetic;
  solver.advance(2000 * solver.stable_dt(), 2000);
  // The beads did collide: inelastic contacts took energy out.
  ASSERT_LT(solver.energy().kinetic, 0.9 * e0);
  const Vec<D> p1 = momentum(solver.particles());
  const Spin<D> l1 = angular_momentum(solver.particles());
  // Each particle computes only its own force, yet pair forces cancel to round-off.
  EXPECT_LT((p1 - p0).norm(), 1e-15) << p0.transpose() << " -> " << p1.transpose();
  EXPECT_LT((l1 - l0).norm(), 1e-12 * l0.norm()) << l0.transpose() << " -> " << l1.transpose();
}

TEST(DemSolver, ConservesMomentum2D) {
  check_conservation<2>(0.2, 0.0);
}
TEST(DemSolver, ConservesMomentum3D) {
  check_conservation<3>(0.2, 0.0);
}
TEST(DemSolver, ConservesMomentumWithRollingResistance3D) {
  check_conservation<3>(0.5, 0.1);
}

TEST(DemSolver, RefusesStepAboveStabilityLimit) {
  auto solver = cloud<2>(10, 0.2);
  const double limit = solver.stable_dt();
  try {
    solver.advance(3.5 * limit, 1);
    FAIL();
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("use at least 4 subcycles"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(solver.advance(3.5 * limit, 4));
}

TEST(DemSolver, NonFiniteForceNamesParticle) {
  auto solver = cloud<3>(10, 0.2);
  solver.particles().external_force[3](1) = std::nan("");
  try {
    solver.advance(solver.stable_dt(), 1);
    FAIL();
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("particle id 103: external force is not finite"),
              std::string::npos)
        << e.what();
  }
}

TEST(DemSolver, WithoutContactsParticlesPassThrough) {
  ParticleStore<2> p;
  p.add(0, Vec<2>(0, 0), Vec<2>(1, 0), 0.01, 1000);
  p.add(1, Vec<2>(0.02, 0), Vec<2>(-1, 0), 0.01, 1000);
  DemSolver<2> solver(DemSettings<2>{}, std::move(p), {});
  EXPECT_TRUE(std::isinf(solver.stable_dt()));
  solver.advance(0.02, 100);
  EXPECT_NEAR(solver.particles().position[0](0), 0.02, 1e-12);
  EXPECT_EQ(solver.springs_of(0).size(), 0u);
}

TEST(DemSolver, ContactHistoryIsKeptByPartnerId) {
  // Two beads pressed together and sheared: the spring must persist from step to step.
  ParticleStore<2> p;
  p.add(5, Vec<2>(0, 0), Vec<2>(0, 0.01), 2.7e-3, 2500);
  p.add(9, Vec<2>(2.69e-3, 0), Vec<2>(0, -0.01), 2.7e-3, 2500);
  DemSettings<2> s;
  s.contact = glass(0.5);
  s.rotation = false;
  DemSolver<2> solver(s, std::move(p), {});
  solver.advance(10 * solver.stable_dt(), 10);
  // The pair is evaluated once, by its lower index, which holds the spring.
  ASSERT_EQ(solver.springs_of(0).size(), 1u);
  EXPECT_EQ(solver.springs_of(0)[0].partner, 9u);
  EXPECT_EQ(solver.springs_of(1).size(), 0u);
  EXPECT_GT(solver.springs_of(0)[0].xi.norm(), 0.0);
}

// Each thread sums a block of particles, and pairs that cross blocks take a detour through the
// partner's reverse places: every particle's forces are still summed in one order, so the
// trajectories agree bit for bit whatever the thread count.
template <int D>
void expect_same_on_any_thread_count() {
  const int threads = omp_get_max_threads();
  auto run = [](int count) {
    omp_set_num_threads(count);
    auto solver = poured<D>(400);
    solver.advance(2000 * solver.stable_dt(), 2000);
    const auto contacts = solver.term_evaluations();
    EXPECT_GT(contacts.calls("friction"), 0u);
    return solver.particles();
  };
  const auto one = run(1);
  for (int count : {2, 3}) {
    const auto more = run(count);
    for (std::size_t i = 0; i < one.size(); ++i) {
      ASSERT_EQ(one.position[i], more.position[i])
          << count << " threads, particle id " << one.id[i];
      ASSERT_EQ(one.velocity[i], more.velocity[i])
          << count << " threads, particle id " << one.id[i];
      ASSERT_EQ(one.angular_velocity[i], more.angular_velocity[i])
          << count << " threads, particle id " << one.id[i];
    }
  }
  omp_set_num_threads(threads);
}

TEST(DemSolver, SameResultOnAnyThreadCount2D) {
  expect_same_on_any_thread_count<2>();
}
TEST(DemSolver, SameResultOnAnyThreadCount3D) {
  expect_same_on_any_thread_count<3>();
}

TEST(DemSolver, StateRoundTripIsBitwise) {
  auto a = cloud<3>(200, 0.2);
  a.advance(300 * a.stable_dt(), 300);
  const std::string path = std::filesystem::temp_directory_path() / "dem_state_test.h5";
  {
    cosim::io::StateWriter file(path);
    a.write_state(file);
    file.commit();
  }
  auto b = cloud<3>(200, 0.2);
  b.read_state(cosim::io::StateReader(path));
  a.advance(300 * a.stable_dt(), 300);
  b.advance(300 * b.stable_dt(), 300);
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    ASSERT_EQ(a.particles().position[i], b.particles().position[i]) << "particle " << i;
    ASSERT_EQ(a.particles().angular_velocity[i], b.particles().angular_velocity[i]);
  }
  std::filesystem::remove(path);
}
