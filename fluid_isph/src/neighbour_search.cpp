#include "cosim/isph/neighbour_search.hpp"

#include <omp.h>

#include <cmath>

namespace cosim::isph {

template <int D>
void NeighbourSearch<D>::find(const CellGrid<D>& grid, const std::vector<Vec<D>>& position,
                              const std::vector<std::uint8_t>& skip, const Kernel<D>& kernel,
                              const std::vector<double>& smoothing, NeighbourList<D>& pairs) {
  const std::size_t n = position.size();
  const bool adaptive = !smoothing.empty();
  const double support = kernel.support();
  const double support_per_h = support / kernel.h();
  pairs.start.assign(n + 1, 0);
  blocks_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  std::vector<std::size_t> offset(blocks_.size() + 1, 0);
  // One pass over the candidates: each thread keeps the pairs of its own contiguous block of
  // particles, writing every candidate and advancing only past those in reach (no branch to
  // mispredict on a test that fails two times in three), then copies them to their place.
#pragma omp parallel
  {
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t first = n * t / threads, last = n * (t + 1) / threads;
    Block& block = blocks_[t];
    std::size_t m = 0;
    for (std::size_t i = first; i < last; ++i) {
      if (skip[i] == 0) {
        const Vec<D> xi = position[i];
        const int self = static_cast<int>(i);
        const double hi = adaptive ? smoothing[i] : 0.0;
        grid.for_each_near_run(xi, [&](const int* index, const Vec<D>* x, long count) {
          if (const std::size_t room = m + static_cast<std::size_t>(count);
              block.index.size() < room) {  // every candidate of the run is written
            block.index.resize(2 * room);
            block.r.resize(2 * room);
            block.r2.resize(2 * room);
          }
          for (long c = 0; c < count; ++c) {
            const Vec<D> r = xi - x[c];
            const double r2 = r.squaredNorm();
            const int j = index[c];
            const double reach =
                adaptive ? support_per_h * 0.5 * (hi + smoothing[static_cast<std::size_t>(j)])
                         : support;
            block.index[m] = j;
            block.r[m] = r;
            block.r2[m] = r2;
            m += static_cast<std::size_t>((r2 < reach * reach) & (j != self));
          }
        });
      }
      pairs.start[i + 1] = m;  // within the block, for now
    }
    block.size = m;
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t b = 0; b < threads; ++b) offset[b + 1] = offset[b] + blocks_[b].size;
      pairs.index.resize(offset[threads]);
      pairs.r.resize(offset[threads]);
      pairs.w.resize(offset[threads]);
      pairs.f.resize(offset[threads]);
    }
    const std::size_t base = offset[t];
    std::size_t k = 0;  // into the block
    for (std::size_t i = first; i < last; ++i) {
      const std::size_t row_end = pairs.start[i + 1];
      for (; k < row_end; ++k) {
        const std::size_t slot = base + k;
        const double dist = std::sqrt(block.r2[k]);
        pairs.index[slot] = block.index[k];
        pairs.r[slot] = block.r[k];
        if (adaptive) {
          const double h = 0.5 * (smoothing[i] + smoothing[pairs.neighbour(slot)]);
          pairs.w[slot] = kernel.w_at(dist, h);
          pairs.f[slot] = dist > 0 ? kernel.dw_dr_at(dist, h) / dist : 0.0;
        } else {
          pairs.w[slot] = kernel.w(dist);
          pairs.f[slot] = dist > 0 ? kernel.dw_dr(dist) / dist : 0.0;
        }
      }
      pairs.start[i + 1] = base + row_end;
    }
  }
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

}  // namespace cosim::isph
