#include "cosim/dem/probes.hpp"

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace cosim::dem {

namespace {

// The index in walls() (planes, then boxes) of the wall a force probe names one by one; none for
// the gate and all walls.
template <int D>
std::optional<std::size_t> wall_index(const DemSolver<D>& solver, const probes::Probe& probe) {
  const probes::ForceTarget target = probes::force_target(probe.target);
  std::string name;
  if (target.kind == probes::ForceTarget::Kind::TankFace) {
    name = WallSet<D>::tank_face_name(target.axis, target.max);
  } else if (target.kind == probes::ForceTarget::Kind::Box) {
    name = "boxes[" + std::to_string(target.box) + "]";
  } else {
    return std::nullopt;
  }
  const auto& walls = solver.walls();
  for (std::size_t k = 0; k < walls.planes.size(); ++k)
    if (walls.planes[k].name == name) return k;
  for (std::size_t k = 0; k < walls.boxes.size(); ++k)
    if (walls.boxes[k].name == name) return walls.planes.size() + k;
  throw std::invalid_argument("the DEM has no wall '" + name + "' for the force on " +
                              probe.target);
}

}  // namespace

template <int D>
void track_probed_walls(DemSolver<D>& solver, const std::vector<probes::Probe>& probes) {
  for (const auto& probe : probes)
    if (probe.kind == probes::Kind::Force && wall_index(solver, probe)) solver.track_each_wall();
}

template <int D>
std::vector<double> measure_probe(const DemSolver<D>& solver, const probes::Probe& probe) {
  if (!probes::measured_by_solid(probe))
    throw std::invalid_argument("the DEM does not measure " + probes::kind_name(probe.kind) +
                                " probes");
  const auto wall = wall_index(solver, probe);
  const bool gate = probes::force_target(probe.target).kind == probes::ForceTarget::Kind::Gate;
  const Vec<D> force = wall ? solver.force_on_wall(*wall)
                            : (gate ? solver.moving_wall_force() : solver.wall_force());
  std::vector<double> out(D, std::numeric_limits<double>::quiet_NaN());
  if (solver.steps() > 0)
    for (int a = 0; a < D; ++a) out[static_cast<std::size_t>(a)] = force(a);
  return out;
}

template std::vector<double> measure_probe<2>(const DemSolver<2>&, const probes::Probe&);
template std::vector<double> measure_probe<3>(const DemSolver<3>&, const probes::Probe&);
template void track_probed_walls<2>(DemSolver<2>&, const std::vector<probes::Probe>&);
template void track_probed_walls<3>(DemSolver<3>&, const std::vector<probes::Probe>&);

}  // namespace cosim::dem
