#include "cosim/common/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cosim {

template <int D>
void CellGrid<D>::build(const std::vector<Vec<D>>& points, double min_cell_size) {
  const std::size_t n = points.size();
  Vec<D> lo = Vec<D>::Constant(0.0), hi = Vec<D>::Constant(0.0);
  if (n > 0) {
    lo = points[0];
    hi = points[0];
    for (std::size_t i = 0; i < n; ++i) {
      if (!points[i].allFinite()) {
        throw std::domain_error("cell grid: point " + std::to_string(i) +
                                " has a coordinate that is not finite");
      }
      lo = lo.cwiseMin(points[i]);
      hi = hi.cwiseMax(points[i]);
    }
  }
  cell_ = min_cell_size > 0 ? min_cell_size : 1.0;
  // A particle flung far away must not blow up the cell count: grow the cells instead.
  const double max_cells = 8.0 * static_cast<double>(n) + 64.0;
  while (true) {
    double cells = 1.0;
    for (int a = 0; a < D; ++a) cells *= std::floor((hi(a) - lo(a)) / cell_) + 1.0;
    if (cells <= max_cells) break;
    cell_ *= 2.0;
  }
  origin_ = lo;
  long total = 1;
  for (int a = 0; a < D; ++a) {
    dims_(a) = static_cast<long>(std::floor((hi(a) - lo(a)) / cell_)) + 1;
    total *= dims_(a);
  }
  start_.assign(static_cast<std::size_t>(total) + 1, 0);
  std::vector<long> cell_index(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_index[i] = linear(cell_of(points[i]));
    ++start_[static_cast<std::size_t>(cell_index[i]) + 1];
  }
  for (long c = 0; c < total; ++c) start_[c + 1] += start_[c];
  sorted_.resize(n);
  std::vector<long> fill(start_.begin(), start_.end() - 1);
  sorted_points_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const long slot = fill[cell_index[i]]++;
    sorted_[slot] = static_cast<int>(i);
    sorted_points_[slot] = points[i];
  }
}

template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace cosim
