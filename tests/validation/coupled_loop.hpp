// The fluid and DEM libraries coupled in-process with cosim's serial scheme (fluid with the
// solids at t_n, then the solids with those forces, DEM subcycled): for validation and
// stability tests that check physics without the processes around it.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "cosim/dem/scene_setup.hpp"
#include "cosim/isph/scene_setup.hpp"

namespace cosim::validation {

template <int D>
isph::SolidSample<D> sample_of(const dem::ParticleStore<D>& p) {
  isph::SolidSample<D> s;
  s.id = p.id;
  s.position = p.position;
  s.velocity = p.velocity;
  s.density = p.density;
  for (double r : p.radius) s.diameter.push_back(2.0 * r);
  return s;
}

template <int D>
struct CoupledRun {
  explicit CoupledRun(const scene::Scene& scene) : CoupledRun(scene, dem::build_solver<D>(scene)) {}

  // With the solids given (e.g. a bed settled beforehand by the DEM alone).
  CoupledRun(const scene::Scene& scene, dem::DemSolver<D> solids)
      : solid(std::move(solids)),
        fluid(isph::build_solver<D>(scene, sample_of<D>(solid.particles()))) {
    fluid.set_solids(sample_of<D>(solid.particles()));
    fluid.relax_initial_state();
  }

  // One coupling step of at most dt_max (s); returns the step taken.
  double step(double dt_max) {
    fluid.set_solids(sample_of<D>(solid.particles()));
    const double dt = std::min(dt_max, fluid.stable_dt());
    fluid.step(dt);
    auto& p = solid.particles();
    for (std::size_t k = 0; k < p.size(); ++k) p.external_force[k] = fluid.exchange().force[k];
    solid.advance(dt, static_cast<unsigned>(std::ceil(dt / solid.stable_dt())));
    return dt;
  }

  double time() const { return fluid.time(); }

  dem::DemSolver<D> solid;
  isph::IsphSolver<D> fluid;
};

}  // namespace cosim::validation
