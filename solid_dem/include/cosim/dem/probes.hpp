// The solid's probes (docs/probes.md): the beads' share of a force probe, the force of the
// beads on the gate or on every wall averaged over the last advance's substeps. The beads'
// front and the bed height are measured by cosim from the solid state it is sent.
#pragma once

#include <vector>

#include "cosim/common/probes.hpp"
#include "cosim/dem/dem_solver.hpp"

namespace cosim::dem {

// Throws std::invalid_argument for a kind the DEM does not measure. NaN before the first step.
template <int D>
std::vector<double> measure_probe(const DemSolver<D>& solver, const probes::Probe& probe);

}  // namespace cosim::dem
