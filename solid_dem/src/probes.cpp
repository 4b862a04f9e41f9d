#include "cosim/dem/probes.hpp"

#include <limits>
#include <stdexcept>

namespace cosim::dem {

template <int D>
std::vector<double> measure_probe(const DemSolver<D>& solver, const probes::Probe& probe) {
  if (!probes::measured_by_solid(probe))
    throw std::invalid_argument("the DEM does not measure " + probes::kind_name(probe.kind) +
                                " probes");
  const Vec<D>& force = probe.target == "gate" ? solver.moving_wall_force() : solver.wall_force();
  std::vector<double> out(D, std::numeric_limits<double>::quiet_NaN());
  if (solver.steps() > 0)
    for (int a = 0; a < D; ++a) out[static_cast<std::size_t>(a)] = force(a);
  return out;
}

template std::vector<double> measure_probe<2>(const DemSolver<2>&, const probes::Probe&);
template std::vector<double> measure_probe<3>(const DemSolver<3>&, const probes::Probe&);

}  // namespace cosim::dem
