#include "cosim/isph/solid_interaction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace cosim::isph {

DragLaw drag_law_from_name(const std::string& name) {
  if (name == "akbari") return DragLaw::Akbari;
  if (name == "ergun_wen_yu") return DragLaw::ErgunWenYu;
  if (name == "blended") return DragLaw::Blended;
  throw std::invalid_argument("unknown drag law '" + name + "'");
}

BuoyancyModel buoyancy_from_name(const std::string& name) {
  if (name == "archimedes") return BuoyancyModel::Archimedes;
  if (name == "pressure_gradient") return BuoyancyModel::PressureGradient;
  throw std::invalid_argument("unknown buoyancy model '" + name + "'");
}

MomentumExchange momentum_exchange_from_name(const std::string& name) {
  if (name == "eq6") return MomentumExchange::Eq6;
  if (name == "conservative") return MomentumExchange::Conservative;
  throw std::invalid_argument("unknown momentum exchange '" + name + "'");
}

std::string drag_law_name(DragLaw law) {
  switch (law) {
    case DragLaw::Akbari:
      return "akbari";
    case DragLaw::ErgunWenYu:
      return "ergun_wen_yu";
    case DragLaw::Blended:
      return "blended";
  }
  return "?";
}

double schiller_naumann(double re) {
  if (re >= 1000.0) return 0.44;
  return 24.0 / std::max(re, 1e-12) * (1.0 + 0.15 * std::pow(re, 0.687));
}

namespace {

// F = K v_r with K = beta V_s / (1 - eps); the (1 - eps) of beta cancels, so K stays finite at
// eps -> 1.
double ergun_factor(const DragInputs& in) {  // Eq. 35
  const double eps = in.porosity;
  return (150.0 * in.dynamic_viscosity * (1.0 - eps) / (eps * in.diameter * in.diameter) +
          1.75 * in.density * in.relative_speed / in.diameter) *
         in.volume;
}

double wen_yu_factor(const DragInputs& in) {  // Eq. 36, the paper's exponent -2.7
  const double eps = in.porosity;
  const double re = eps * in.density * in.diameter * in.relative_speed / in.dynamic_viscosity;
  // C_d |v_r| written as 24 mu / (eps rho d) (1 + 0.15 Re^0.687) below Re = 1000, which stays
  // finite at v_r = 0.
  const double cd_speed = re < 1000.0
                              ? 24.0 * in.dynamic_viscosity / (eps * in.density * in.diameter) *
                                    (1.0 + 0.15 * std::pow(re, 0.687))
                              : 0.44 * in.relative_speed;
  return 0.75 * cd_speed * in.density * std::pow(eps, -2.7) * in.volume / in.diameter;
}

}  // namespace

double drag_factor(DragLaw law, const DragInputs& in) {
  const double eps = in.porosity;
  switch (law) {
    case DragLaw::Akbari:  // Eq. 38
      return (in.alpha_c * in.dynamic_viscosity * (1.0 - eps) / (eps * in.diameter * in.diameter) +
              in.beta_c * in.density * in.relative_speed / in.diameter) *
             in.volume;
    case DragLaw::ErgunWenYu:
      return eps <= 0.8 ? ergun_factor(in) : wen_yu_factor(in);
    case DragLaw::Blended: {
      const double phi = std::atan(150.0 * 1.75 * (eps - 0.8)) / std::numbers::pi + 0.5;
      return (1.0 - phi) * ergun_factor(in) + phi * wen_yu_factor(in);
    }
  }
  return 0.0;
}

double terminal_speed(DragLaw law, double porosity, double diameter, double solid_density,
                      double fluid_density, double kinematic_viscosity, double gravity,
                      double alpha_c, double beta_c) {
  const double volume = std::numbers::pi * diameter * diameter * diameter / 6.0;
  const double weight = (solid_density - fluid_density) * volume * gravity;
  auto excess = [&](double speed) {
    const DragInputs in{porosity, diameter,      volume,
                        speed,    fluid_density, fluid_density * kinematic_viscosity,
                        alpha_c,  beta_c};
    return drag_factor(law, in) * speed - weight;
  };
  double lo = 0.0, hi = 1.0;
  while (excess(hi) < 0.0 && hi < 1e6) hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

template <int D>
SolidInteraction<D>::SolidInteraction(InteractionSettings settings, const Kernel<D>& kernel,
                                      double fluid_density, double kinematic_viscosity,
                                      Vec<D> gravity, Vec<D> tank_lo, Vec<D> tank_hi)
    : s_(settings),
      kernel_(kernel),
      rho_(fluid_density),
      nu_(kinematic_viscosity),
      gravity_(std::move(gravity)),
      tank_lo_(std::move(tank_lo)),
      tank_hi_(std::move(tank_hi)),
      stable_dt_(std::numeric_limits<double>::infinity()) {
  // The kernel's marginal along one axis, integrated from the far edge of its support: the
  // share of W beyond a plane, by the midpoint rule on a grid of h / 40 over the support.
  const Kernel<D> unit(kernel.type(), 1.0);
  const double reach = unit.support();
  const int cells = static_cast<int>(std::lround(40 * reach));
  const double step = reach / cells;
  std::vector<double> marginal(static_cast<std::size_t>(cells), 0.0);
  for (int a = 0; a < cells; ++a) {
    const double x = (a + 0.5) * step;
    double sum = 0.0;
    if constexpr (D == 2) {
      for (int b = -cells; b < cells; ++b) sum += unit.w(std::hypot(x, (b + 0.5) * step)) * step;
    } else {
      for (int b = -cells; b < cells; ++b)
        for (int c = -cells; c < cells; ++c)
          sum += unit.w(std::sqrt(x * x + std::pow((b + 0.5) * step, 2) +
                                  std::pow((c + 0.5) * step, 2))) *
                 step * step;
    }
    marginal[static_cast<std::size_t>(a)] = sum * step;
  }
  beyond_step_ = step;
  beyond_.assign(static_cast<std::size_t>(cells) + 1, 0.0);
  for (int a = cells - 1; a >= 0; --a)
    beyond_[static_cast<std::size_t>(a)] =
        beyond_[static_cast<std::size_t>(a) + 1] + marginal[static_cast<std::size_t>(a)];
}

template <int D>
double SolidInteraction<D>::beyond(double s) const {
  if (s <= 0.0) return beyond_.front();
  const double at = s / beyond_step_;
  const auto a = static_cast<std::size_t>(at);
  if (a + 1 >= beyond_.size()) return 0.0;
  const double f = at - static_cast<double>(a);
  return (1.0 - f) * beyond_[a] + f * beyond_[a + 1];
}

template <int D>
double SolidInteraction<D>::inside_fraction(const Vec<D>& x, double h) const {
  // Beyond each tank wall, and beyond two at once near an edge as the product of the two (exact
  // for a kernel that factorizes, within a few per cent of a corner's share for the radial
  // ones).
  double inside = 1.0;
  for (int a = 0; a < D; ++a)
    inside *= 1.0 - beyond((x(a) - tank_lo_(a)) / h) - beyond((tank_hi_(a) - x(a)) / h);
  return std::max(inside, 0.25);
}

template <int D>
void SolidInteraction<D>::set_solids(SolidSample<D> solids) {
  solids_ = std::move(solids);
  porosity_h_.resize(solids_.size());
  double widest = kernel_.h();
  for (std::size_t k = 0; k < solids_.size(); ++k) {
    porosity_h_[k] = std::max(kernel_.h(), s_.smoothing_ratio * solids_.diameter[k]);
    widest = std::max(widest, porosity_h_[k]);
  }
  const double support_per_h = kernel_.support() / kernel_.h();
  porosity_support_ = support_per_h * widest;
  coupling_support_ = support_per_h * widest * s_.coupling_width;
  if (solids_.size() > 0)
    solid_grid_.build(solids_.position, std::max(porosity_support_, coupling_support_));
}

template <int D>
double SolidInteraction<D>::force_depth(std::size_t k) const {
  if constexpr (D == 3) return 1.0;
  return s_.slab_depth > 0 ? s_.slab_depth : solids_.diameter[k];
}

template <int D>
double SolidInteraction<D>::porosity_volume(std::size_t k) const {
  const double d = solids_.diameter[k];
  return std::numbers::pi * d * d * d / 6.0 / force_depth(k);
}

template <int D>
typename SolidInteraction<D>::Fraction SolidInteraction<D>::solid_fraction(
    const FluidParticles<D>& particles) const {
  Fraction out{std::vector<double>(particles.size(), 0.0),
               std::vector<double>(particles.size(), 0.0)};
  if (solids_.size() == 0) return out;
  const double support_per_h = kernel_.support() / kernel_.h();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < particles.fluid_count; ++i) {
    const Vec<D> xi = particles.position[i];
    double sum = 0.0, rate = 0.0;
    solid_grid_.for_each_near(xi, [&](int kk) {
      const std::size_t k = static_cast<std::size_t>(kk);
      const Vec<D> r = xi - solids_.position[k];
      const double r2 = r.squaredNorm();
      const double h = porosity_h_[k];
      if (r2 >= support_per_h * support_per_h * h * h) return;
      const double dist = std::sqrt(r2);
      // Eq. 22: the kernel over its part inside the tank at the particle
      const double v = porosity_volume(k) / inside_fraction(xi, h);
      sum += v * kernel_.w_at(dist, h);
      // d/dt W(x_i - x_k(t)) = -grad W . v_k
      if (dist > 0) rate -= v * kernel_.dw_dr_at(dist, h) / dist * r.dot(solids_.velocity[k]);
    });
    out.value[i] = sum;  // Eq. 21: 1 - eps
    out.rate[i] = rate;
  }
  return out;
}

template <int D>
SolidExchange<D> SolidInteraction<D>::exchange(const FluidParticles<D>& particles,
                                               const std::vector<double>& volume,
                                               const CellGrid<D>& fluid_grid,
                                               std::vector<Vec<D>>& fluid_force) const {
  const bool widened = coupling_support_ > kernel_.support() * (1.0 + 1e-12);
  if (widened) coupling_grid_.build(particles.position, coupling_support_);
  const CellGrid<D>& grid = widened ? coupling_grid_ : fluid_grid;
  const double support_per_h = kernel_.support() / kernel_.h();
  const std::size_t ns = solids_.size();
  SolidExchange<D> out;
  out.force.assign(ns, Vec<D>::Zero());
  out.drag.assign(ns, Vec<D>::Zero());
  out.porosity.assign(ns, 1.0);
  out.wetted_fraction.assign(ns, 0.0);
  out.fluid_velocity.assign(ns, Vec<D>::Zero());
  std::vector<double> shepard(ns, 0.0), drag_factors(ns, 0.0);
  const double mu = rho_ * nu_;
  double solid_rate = 0.0;
#pragma omp parallel for schedule(static) reduction(max : solid_rate)
  for (std::size_t k = 0; k < ns; ++k) {
    const Vec<D> xk = solids_.position[k];
    const double h = coupling_h(k);
    const double support2 = support_per_h * support_per_h * h * h;
    double fluid_sum = 0.0, boundary_sum = 0.0, eps_sum = 0.0, p_sum = 0.0;
    Vec<D> v_sum = Vec<D>::Zero();
    Vec<D> grad_sum = Vec<D>::Zero();
    Eigen::Matrix<double, D, D> moment = Eigen::Matrix<double, D, D>::Zero();
    // First pass: kernel sums over fluid and boundary particles.
    grid.for_each_near(xk, [&](int jj) {
      const std::size_t j = static_cast<std::size_t>(jj);
      const Vec<D> r = xk - particles.position[j];
      const double r2 = r.squaredNorm();
      if (r2 >= support2) return;
      const double w = volume[j] * kernel_.w_at(std::sqrt(r2), h);
      if (particles.is_fluid(j)) {
        fluid_sum += w;
        p_sum += w * particles.pressure[j];
        eps_sum += w * particles.porosity[j];
        v_sum += w * particles.velocity[j] / particles.porosity[j];  // interstitial
      } else {
        boundary_sum += w;
      }
    });
    if (fluid_sum <= 0.0) continue;  // a dry solid: no fluid force
    shepard[k] = fluid_sum;
    const double eps = std::clamp(eps_sum / fluid_sum, s_.porosity_min, 1.0);  // Eq. 23
    const double wet = std::clamp(fluid_sum / std::max(1.0 - boundary_sum, 0.25), 0.0, 1.0);
    const Vec<D> vf = v_sum / fluid_sum;
    out.porosity[k] = eps;
    out.wetted_fraction[k] = wet;
    out.fluid_velocity[k] = vf;
    const double d = solids_.diameter[k];
    const double vs = std::numbers::pi * d * d * d / 6.0;  // sphere volume V_s
    Vec<D> force = Vec<D>::Zero();
    if (s_.drag) {
      const Vec<D> vr = vf - solids_.velocity[k];  // Eq. 11: relative interstitial velocity
      const DragInputs in{eps, d, vs, vr.norm(), rho_, mu, s_.alpha_c, s_.beta_c};
      drag_factors[k] = wet * drag_factor(*s_.drag, in);
      out.drag[k] = drag_factors[k] * vr;
      force += out.drag[k];
      if (solids_.density[k] > 0)
        solid_rate = std::max(solid_rate, drag_factors[k] / (solids_.density[k] * vs));
    }
    if (s_.buoyancy == BuoyancyModel::Archimedes) {
      force -= wet * rho_ * vs * gravity_;  // Eq. 26: the rho_f V_s g part
    } else if (s_.buoyancy == BuoyancyModel::PressureGradient) {
      // First-order consistent gradient of the pressure around the solid (exact for a linear
      // field in a truncated support, e.g. near the free surface).
      // From the fluid particles alone: the walls' and dummies' pressures are a boundary
      // condition of the PPE, not the pressure at their place, and with them a bead beside a
      // wall was pushed off it by up to half its weight in still water (dense bed, 2D).
      const double p_k = p_sum / fluid_sum;
      grid.for_each_near(xk, [&](int jj) {
        const std::size_t j = static_cast<std::size_t>(jj);
        if (!particles.is_fluid(j)) return;
        const Vec<D> r = xk - particles.position[j];
        const double dist = r.norm();
        if (dist * dist >= support2 || dist == 0.0) return;
        const Vec<D> gw = kernel_.dw_dr_at(dist, h) / dist * r;  // grad_k W_kj
        grad_sum += volume[j] * (particles.pressure[j] - p_k) * gw;
        moment -= volume[j] * gw * r.transpose();
      });
      if (std::abs(moment.determinant()) > 1e-3)
        force -= vs * (moment.transpose().inverse() * grad_sum);
    }
    out.force[k] = force;
  }
  // Reaction on the fluid, gathered per fluid particle so that each thread writes only its own.
  const bool whole_force = s_.momentum == MomentumExchange::Conservative;
  const std::vector<Vec<D>>& reacted = whole_force ? out.force : out.drag;
  fluid_force.assign(particles.fluid_count, Vec<D>::Zero());
  double fluid_rate = 0.0;
#pragma omp parallel for schedule(static) reduction(max : fluid_rate)
  for (std::size_t j = 0; j < particles.fluid_count; ++j) {
    const Vec<D> xj = particles.position[j];
    Vec<D> f = Vec<D>::Zero();
    double rate = 0.0;
    solid_grid_.for_each_near(xj, [&](int kk) {
      const std::size_t k = static_cast<std::size_t>(kk);
      if (shepard[k] <= 0.0) return;
      const double h = coupling_h(k);
      const double r2 = (xj - solids_.position[k]).squaredNorm();
      if (r2 >= support_per_h * support_per_h * h * h) return;
      const double weight = volume[j] * kernel_.w_at(std::sqrt(r2), h) / shepard[k];
      f -= weight * reacted[k] / force_depth(k);
      // The fluid around a bead relaxes towards it together: a uniform change dv of the fluid
      // velocity changes the force on j by K_k w_kj dv, so the rate is sum_k K_k w_kj / m_j.
      rate += drag_factors[k] * weight / force_depth(k);
    });
    fluid_force[j] = f;
    fluid_rate = std::max(fluid_rate, rate / (particles.porosity[j] * particles.mass[j]));
  }
  const double rate = solid_rate + fluid_rate;
  stable_dt_ = rate > 0 ? 0.5 / rate : std::numeric_limits<double>::infinity();
  return out;
}

template class SolidInteraction<2>;
template class SolidInteraction<3>;

}  // namespace cosim::isph
