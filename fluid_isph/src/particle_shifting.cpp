#include "cosim/isph/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::isph {

template <int D>
ParticleShifting<D>::ParticleShifting(ShiftingSettings settings, double spacing,
                                      const Kernel<D>& sph_kernel)
    : s_(settings),
      spacing_(spacing),
      smoothing_ratio_(sph_kernel.h() / spacing),
      sph_kernel_(sph_kernel) {}

template <int D>
double ParticleShifting<D>::diffusion(const FluidParticles<D>& p, std::size_t i, double h_s,
                                      double dt, double flow_step) const {
  const double most = max_diffusion * h_s * h_s;
  if (s_.travelled) {
    const double speed = p.velocity[i].norm() / p.porosity[i];  // interstitial
    return std::min(s_.coefficient * h_s * speed * dt, most);
  }
  const double fraction = flow_step > 0.0 ? std::min(1.0, dt / flow_step) : 1.0;
  return std::min(s_.coefficient * h_s * h_s * fraction, most);
}

template <int D>
void ParticleShifting<D>::compute(const FluidParticles<D>& p, const NeighbourList<D>& nbrs,
                                  const std::vector<double>& volume,
                                  const std::vector<double>& smoothing, double dt, double flow_step,
                                  std::vector<Vec<D>>& shift) const {
  const std::size_t nf = p.fluid_count;
  shift.assign(nf, Vec<D>::Zero());
  if (!(s_.coefficient > 0.0)) return;
  // The shifting kernel's shape at h_s = dx; a pair's h_s scales with its smoothing length.
  const Kernel<D> kernel(KernelType::WendlandC2, spacing_);
  const bool adaptive = !smoothing.empty();
  const auto pair_spacing = [&](std::size_t i, std::size_t j) {
    return adaptive ? 0.5 * (smoothing[i] + smoothing[j]) / smoothing_ratio_ : spacing_;
  };
  grad_c_.assign(nf, Vec<D>::Zero());
  in_band_.assign(nf, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < nf; ++i) {
    Vec<D> grad_c = Vec<D>::Zero();
    bool band = p.free_surface[i] != 0;
    for (std::size_t k = nbrs.begin(i); k < nbrs.end(i); ++k) {
      const std::size_t j = nbrs.neighbour(k);
      const double dist = nbrs.r[k].norm();
      if (dist > 0.0) {
        const double h_s = pair_spacing(i, j);
        const double dw_dr = adaptive ? kernel.dw_dr_at(dist, h_s) : kernel.dw_dr(dist);
        grad_c += volume[j] * (dw_dr / dist) * nbrs.r[k];
      }
      band = band || (p.is_fluid(j) && p.free_surface[j]);
    }
    grad_c_[i] = grad_c;
    in_band_[i] = band;
  }
  const double limit = 0.1 * spacing_;  // per step, whatever D and grad C
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < nf; ++i) {
    const double h_s = adaptive ? smoothing[i] / smoothing_ratio_ : spacing_;
    Vec<D> dr = -diffusion(p, i, h_s, dt, flow_step) * grad_c_[i];
    if (in_band_[i]) {
      // The band's normal: the kernel average of -grad C over the particle and its fluid
      // neighbours; the particle's own would leave no tangential part at all.
      const double self = adaptive ? sph_kernel_.w_at(0.0, smoothing[i]) : sph_kernel_.w(0.0);
      Vec<D> outward = -self * grad_c_[i];
      for (std::size_t k = nbrs.begin(i); k < nbrs.end(i); ++k) {
        const std::size_t j = nbrs.neighbour(k);
        if (p.is_fluid(j)) outward -= nbrs.w[k] * grad_c_[j];
      }
      if (outward.norm() > 0.0) {
        const Vec<D> n = outward.normalized();
        // Only the outward part: a band particle pushed inwards (the lower of two stacked at
        // the surface) goes back into the water instead of staying on top of the other.
        if (dr.dot(n) > 0.0) dr -= dr.dot(n) * n;
      } else {
        dr.setZero();
      }
    }
    if (dr.norm() > limit) dr *= limit / dr.norm();
    shift[i] = dr;
  }
}

template class ParticleShifting<2>;
template class ParticleShifting<3>;

}  // namespace cosim::isph
