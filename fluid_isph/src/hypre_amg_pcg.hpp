// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG (algebraic multigrid).
// The only file that knows about hypre and MPI: hypre is built on MPI, so the first solver
// created starts MPI as a singleton (one rank, no mpirun) and the process finalizes it at exit.
#pragma once

#include <Eigen/Sparse>
#include <memory>

namespace cosim::isph {

struct AmgPcgResult {
  int iterations = 0;
  bool converged = false;
};

// True when the project was built with hypre (the `cg_amg` PPE solver exists).
bool hypre_available();

class HypreAmgPcg {
 public:
  HypreAmgPcg(double tolerance, int max_iterations);
  ~HypreAmgPcg();
  HypreAmgPcg(const HypreAmgPcg&) = delete;
  HypreAmgPcg& operator=(const HypreAmgPcg&) = delete;

  // `a` symmetric positive definite in compressed rows; `x` holds the initial guess.
  AmgPcgResult solve(const Eigen::SparseMatrix<double, Eigen::RowMajor>& a,
                     const Eigen::VectorXd& b, Eigen::VectorXd& x);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cosim::isph
