#include <gtest/gtest.h>

#include <random>
#include <set>

#include "cosim/common/cell_grid.hpp"

using namespace cosim;

template <int D>
void check_against_brute_force() {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<D>> points(2000);
  for (auto& p : points) {
    for (int a = 0; a < D; ++a) p(a) = u(random);
  }
  points.push_back(Vec<D>::Constant(50.0));  // a far outlier must not explode the grid
  const double reach = 0.05;
  CellGrid<D> grid;
  grid.build(points, reach);
  for (std::size_t i = 0; i < points.size(); i += 7) {
    std::set<int> found, expected;
    grid.for_each_near(points[i], [&](int j) {
      if ((points[j] - points[i]).norm() < reach) found.insert(j);
    });
    for (std::size_t j = 0; j < points.size(); ++j) {
      if ((points[j] - points[i]).norm() < reach) expected.insert(static_cast<int>(j));
    }
    ASSERT_EQ(found, expected) << "point " << i;
  }
}

TEST(CellGrid, FindsEveryNeighbour2D) {
  check_against_brute_force<2>();
}
TEST(CellGrid, FindsEveryNeighbour3D) {
  check_against_brute_force<3>();
}
