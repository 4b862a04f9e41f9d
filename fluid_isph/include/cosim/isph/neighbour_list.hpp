// The pairs of particles within a kernel's reach, in compressed rows (CSR): pair k of particle i
// (k in [start[i], start[i + 1])) is particle j = index[k], with r_ij = x_i - x_j = r[k], the
// kernel W_ij = w[k] and F_ij = (dW/dr) / r = f[k], so that grad_i W_ij = F_ij r_ij.
#pragma once

#include <cstddef>
#include <vector>

#include "cosim/common/vector_types.hpp"

namespace cosim::isph {

template <int D>
struct NeighbourList {
  std::vector<std::size_t> start;  // size n + 1
  std::vector<int> index;
  std::vector<Vec<D>> r;
  std::vector<double> w, f;

  std::size_t begin(std::size_t i) const { return start[i]; }
  std::size_t end(std::size_t i) const { return start[i + 1]; }
  std::size_t neighbour(std::size_t k) const { return static_cast<std::size_t>(index[k]); }
  std::size_t pairs() const { return index.size(); }
  // grad_i W_ij of pair k
  Vec<D> gradient(std::size_t k) const { return f[k] * r[k]; }
};

}  // namespace cosim::isph
