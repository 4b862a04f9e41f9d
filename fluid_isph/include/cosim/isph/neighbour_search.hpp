// The fluid's pair search: every pair of particles within the kernel's reach, with the kernel's
// value and gradient factor, into a NeighbourList.
#pragma once

#include <cstdint>
#include <vector>

#include "cosim/common/cell_grid.hpp"
#include "cosim/isph/kernel.hpp"
#include "cosim/isph/neighbour_list.hpp"

namespace cosim::isph {

template <int D>
class NeighbourSearch {
 public:
  // The pairs (i, j != i) of `position` closer than the kernel's support, for every i that
  // `skip` does not mark (its row stays empty; it is still found as a neighbour), in the order
  // the grid visits them. With `smoothing` (one h per particle) a pair's kernel is that of the
  // pair's mean h, and its reach support / h times that; empty: the kernel's own h. `grid` must
  // be built on `position` with cells no smaller than the largest reach.
  void find(const CellGrid<D>& grid, const std::vector<Vec<D>>& position,
            const std::vector<std::uint8_t>& skip, const Kernel<D>& kernel,
            const std::vector<double>& smoothing, NeighbourList<D>& pairs);

 private:
  // One thread's pairs for its block of particles, before they go to their place in the list.
  struct Block {
    std::vector<int> index;
    std::vector<Vec<D>> r;
    std::vector<double> r2;
    std::size_t size = 0;
  };
  std::vector<Block> blocks_;
};

}  // namespace cosim::isph
