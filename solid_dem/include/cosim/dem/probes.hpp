// The solid's probes (docs/probes.md): the beads' share of a force probe, the force of the
// beads on the gate, on every wall or on one, averaged over the last advance's substeps. The beads'
// front and the bed height are measured by cosim from the solid state it is sent.
#pragma once

#include <vector>

#include "cosim/common/probes.hpp"
#include "cosim/dem/dem_solver.hpp"

namespace cosim::dem {

// Throws std::invalid_argument for a kind the DEM does not measure. NaN before the first step.
template <int D>
std::vector<double> measure_probe(const DemSolver<D>& solver, const probes::Probe& probe);

// Has the solver report the force on each wall on its own when a force probe names one (a tank
// face, a box).
template <int D>
void track_probed_walls(DemSolver<D>& solver, const std::vector<probes::Probe>& probes);

}  // namespace cosim::dem
