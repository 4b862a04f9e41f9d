// The fluid's probes (docs/probes.md): what a gauge, a sensor or a front reads in the particles
// at the end of a step. Kernel sums at a point use the scene's smoothing length; each
// particle counts with its volume m / <rho_bar>, which in a bed of solids includes its share of
// the solids, so that a bed reads as filled.
#pragma once

#include <vector>

#include "cosim/common/probes.hpp"
#include "cosim/isph/isph_solver.hpp"

namespace cosim::isph {

// The probe's values (probes::value_count of them). Pressure and velocity read NaN at a point
// that the fluid fills less than a quarter of (outside the water); a force reads the last
// step's, NaN before the first step.
template <int D>
std::vector<double> measure_probe(const IsphSolver<D>& solver, const probes::Probe& probe);

// Has the solver report the force on each wall that a force probe names one by one (a tank
// face, a box), before the first step.
template <int D>
void track_probed_walls(IsphSolver<D>& solver, const std::vector<probes::Probe>& probes);

}  // namespace cosim::isph
