// Cell-linked neighbour search, rebuilt every force evaluation: particles are counting-sorted
// into cubic cells no smaller than the largest contact distance, so every contact partner of a
// particle lies in its own or an adjacent cell. The grid keeps a copy of the points in cell
// order, so that a search reads neighbouring positions from contiguous memory.
#pragma once

#include <algorithm>
#include <vector>

#include "cosim/common/vector_types.hpp"

namespace cosim {

template <int D>
class CellGrid {
 public:
  // Throws std::domain_error naming the first point that is not finite.
  void build(const std::vector<Vec<D>>& points, double min_cell_size);

  // Calls visit(j) for every point in the cells around `p` (including p's own index).
  template <typename Visit>
  void for_each_near(const Vec<D>& p, Visit&& visit) const {
    for_each_in_block(p, [&](long k) { visit(sorted_[k]); });
  }

  // Calls visit(j, x_j) for the same points, with x_j read from the grid's cell-ordered copy.
  template <typename Visit>
  void for_each_near_point(const Vec<D>& p, Visit&& visit) const {
    for_each_in_block(p, [&](long k) { visit(sorted_[k], sorted_points_[k]); });
  }

  // The same points as runs of consecutive ones: visit(indices, points, count) per run, so that
  // a caller's loop over a run reads contiguous memory.
  template <typename Visit>
  void for_each_near_run(const Vec<D>& p, Visit&& visit) const {
    for_each_span(p, [&](long first, long last) {
      visit(sorted_.data() + first, sorted_points_.data() + first, last - first);
    });
  }

  double cell_size() const { return cell_; }
  // The point indices ordered by cell (row by row, x fastest), each cell's in input order.
  const std::vector<int>& cell_order() const { return sorted_; }

 private:
  // Calls visit(first, last) for the runs [first, last) of cell-ordered slots that make up the
  // cells around `p` (one run per row of cells).
  template <typename Visit>
  void for_each_span(const Vec<D>& p, Visit&& visit) const {
    Eigen::Array<long, D, 1> c = cell_of(p);
    Eigen::Array<long, D, 1> lo = (c - 1).max(0);
    Eigen::Array<long, D, 1> hi = (c + 1).min(dims_ - 1);
    if constexpr (D == 2) {
      for (long y = lo(1); y <= hi(1); ++y) {
        const long row = y * dims_(0);
        visit(start_[row + lo(0)], start_[row + hi(0) + 1]);
      }
    } else {
      for (long z = lo(2); z <= hi(2); ++z) {
        for (long y = lo(1); y <= hi(1); ++y) {
          const long row = (z * dims_(1) + y) * dims_(0);
          visit(start_[row + lo(0)], start_[row + hi(0) + 1]);
        }
      }
    }
  }

  template <typename Visit>
  void for_each_in_block(const Vec<D>& p, Visit&& visit) const {
    for_each_span(p, [&](long first, long last) {
      for (long k = first; k < last; ++k) visit(k);
    });
  }

  Eigen::Array<long, D, 1> cell_of(const Vec<D>& p) const {
    Eigen::Array<long, D, 1> c;
    for (int a = 0; a < D; ++a) {
      c(a) = std::clamp(static_cast<long>((p(a) - origin_(a)) / cell_), 0L, dims_(a) - 1);
    }
    return c;
  }
  long linear(const Eigen::Array<long, D, 1>& c) const {
    return D == 2 ? c(1) * dims_(0) + c(0) : (c(D - 1) * dims_(1) + c(1)) * dims_(0) + c(0);
  }

  Vec<D> origin_;
  double cell_ = 1.0;
  Eigen::Array<long, D, 1> dims_;
  std::vector<long> start_;            // per cell (+1): first index into sorted_
  std::vector<int> sorted_;            // point indices ordered by cell
  std::vector<Vec<D>> sorted_points_;  // the points in the same order
};

}  // namespace cosim
