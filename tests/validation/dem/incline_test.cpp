// A sphere on an incline (theta from the horizontal, friction mu):
//  - tan(theta) > 3.5 mu: it slides (and spins up) with a = g (sin(theta) - mu cos(theta));
//  - tan(theta) < 3.5 mu: it rolls without slip with a = 5/7 g sin(theta).
// Acceleration measured along the slope from the velocity between 0.1 s and 0.3 s; within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/dem/dem_solver.hpp"

using namespace cosim::dem;

namespace {

template <int D>
double slope_acceleration(double theta_deg, double mu) {
  const double theta = theta_deg * M_PI / 180.0, g = 9.81, d = 2.7e-3;
  ContactLaw law;
  law.normal_stiffness = 1000.0;
  law.restitution = 0.5;
  law.tangential_stiffness = 2.0 / 7.0 * law.normal_stiffness;
  law.friction = mu;
  DemSettings<D> s;
  s.contact = law;
  s.gravity = Vec<D>::Zero();
  s.gravity(D - 1) = -g;
  // Plane through the origin, normal (-sin, cos) in the x-vertical plane; down-slope (cos, sin)
  // has a negative vertical part when pointing +x: use the plane rising towards -x.
  Vec<D> normal = Vec<D>::Zero(), down = Vec<D>::Zero();
  normal(0) = std::sin(theta);
  normal(D - 1) = std::cos(theta);
  down(0) = std::cos(theta);
  down(D - 1) = -std::sin(theta);
  WallSet<D> walls;
  walls.planes.push_back({"incline", Vec<D>::Zero(), normal});
  ParticleStore<D> p;
  const double m = sphere_mass(2500, d);
  const double rest_overlap = m * g * std::cos(theta) / law.normal_stiffness;
  p.add(0, (0.5 * d - rest_overlap) * normal, Vec<D>::Zero(), d, 2500);
  DemSolver<D> solver(s, std::move(p), walls);
  const double h = solver.stable_dt();
  auto along = [&] { return solver.particles().velocity[0].dot(down); };
  solver.advance(0.1, static_cast<unsigned>(std::ceil(0.1 / h)));
  const double v1 = along(), t1 = solver.time();
  solver.advance(0.2, static_cast<unsigned>(std::ceil(0.2 / h)));
  return (along() - v1) / (solver.time() - t1);
}

}  // namespace

TEST(Incline, Sliding3D) {
  const double theta = 30, mu = 0.1, g = 9.81;
  ASSERT_GT(std::tan(theta * M_PI / 180), 3.5 * mu);
  const double expected = g * (std::sin(theta * M_PI / 180) - mu * std::cos(theta * M_PI / 180));
  EXPECT_NEAR(slope_acceleration<3>(theta, mu), expected, 0.01 * expected);
}

TEST(Incline, Rolling3D) {
  const double theta = 10, mu = 0.2, g = 9.81;
  ASSERT_LT(std::tan(theta * M_PI / 180), 3.5 * mu);
  const double expected = 5.0 / 7.0 * g * std::sin(theta * M_PI / 180);
  EXPECT_NEAR(slope_acceleration<3>(theta, mu), expected, 0.01 * expected);
}

TEST(Incline, Rolling2D) {
  const double theta = 20, mu = 0.2, g = 9.81;
  ASSERT_LT(std::tan(theta * M_PI / 180), 3.5 * mu);
  const double expected = 5.0 / 7.0 * g * std::sin(theta * M_PI / 180);
  EXPECT_NEAR(slope_acceleration<2>(theta, mu), expected, 0.01 * expected);
}

TEST(Incline, Sliding2D) {
  const double theta = 40, mu = 0.2, g = 9.81;
  const double expected = g * (std::sin(theta * M_PI / 180) - mu * std::cos(theta * M_PI / 180));
  EXPECT_NEAR(slope_acceleration<2>(theta, mu), expected, 0.01 * expected);
}
