#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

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
    std::set<int> found_with_points;
    grid.for_each_near_point(points[i], [&](int j, const Vec<D>& xj) {
      ASSERT_EQ(xj, points[j]);
      if ((xj - points[i]).norm() < reach) found_with_points.insert(j);
    });
    ASSERT_EQ(found_with_points, found) << "point " << i;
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

// A NaN coordinate would make the cell-size search loop forever.
TEST(CellGrid, RefusesAPointThatIsNotFinite) {
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    std::vector<Vec<2>> points = {Vec<2>(0.0, 0.0), Vec<2>(bad, 0.5), Vec<2>(1.0, 1.0)};
    CellGrid<2> grid;
    try {
      grid.build(points, 0.1);
      FAIL() << "a point at " << bad << " was accepted";
    } catch (const std::domain_error& e) {
      EXPECT_NE(std::string(e.what()).find("point 1"), std::string::npos) << e.what();
    }
  }
}
