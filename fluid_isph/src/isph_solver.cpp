#include "cosim/isph/isph_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "cosim/common/hdf5_io.hpp"

namespace cosim::isph {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Sorts one compressed row by column (insertion sort: a row holds a few dozen entries).
void sort_row(int* columns, double* values, std::size_t size) {
  for (std::size_t a = 1; a < size; ++a) {
    const int column = columns[a];
    const double value = values[a];
    std::size_t b = a;
    for (; b > 0 && columns[b - 1] > column; --b) {
      columns[b] = columns[b - 1];
      values[b] = values[b - 1];
    }
    columns[b] = column;
    values[b] = value;
  }
}

// Eq. 7: inertia coefficient.
double inertia_coefficient(double eps) {
  return 1.0 + 0.34 * (1.0 - eps) / eps;
}

}  // namespace

KernelType kernel_from_name(const std::string& name) {
  if (name == "wendland_c2") return KernelType::WendlandC2;
  if (name == "cubic_spline") return KernelType::CubicSpline;
  if (name == "quintic_spline") return KernelType::QuinticSpline;
  throw std::invalid_argument("unknown kernel '" + name + "'");
}

template <int D>
IsphSolver<D>::IsphSolver(IsphSettings<D> settings, FluidParticles<D> particles,
                          std::vector<BoxWall<D>> walls)
    : s_(std::move(settings)),
      p_(std::move(particles)),
      walls_(std::move(walls)),
      kernel_(s_.kernel, s_.smoothing_ratio * s_.spacing),
      shifting_(s_.shifting, s_.spacing, kernel_),
      ppe_(s_.solver, s_.solver_tolerance, s_.solver_max_iterations, s_.solver_reuses_hierarchy),
      zones_(s_.porous_zones, s_.tank_lo, s_.tank_hi, s_.porous_face_width) {
  if (s_.interaction)
    interaction_.emplace(*s_.interaction, kernel_, s_.density, s_.viscosity, s_.gravity, s_.tank_lo,
                         s_.tank_hi);
  eddy_viscosity_.assign(p_.size(), 0.0);
  // Each dummy mirrors the pressure of its nearest wall particle (the geometry is rigid, so the
  // pairing is fixed).
  CellGrid<D> grid;
  grid.build(p_.position, 2.0 * kernel_.support());
  for (std::size_t d = p_.fluid_count; d < p_.size(); ++d) {
    if (!p_.is_dummy(d)) continue;
    double best = std::numeric_limits<double>::infinity();
    grid.for_each_near(p_.position[d], [&](int j) {
      const std::size_t w = static_cast<std::size_t>(j);
      if (p_.is_fluid(w) || p_.is_dummy(w)) return;
      const double dist = (p_.position[w] - p_.position[d]).squaredNorm();
      if (dist < best) {
        best = dist;
        p_.anchor[d] = static_cast<long>(w);
      }
    });
  }
  if (s_.corrected_gradient) faces_ = wall_faces<D>(p_, s_.tank_lo, s_.tank_hi, s_.spacing);
  // The neighbours of a particle of the full lattice, within the kernel's support.
  const long reach = static_cast<long>(std::ceil(kernel_.support() / s_.spacing));
  for (long k = 0; k < std::lround(std::pow(2 * reach + 1, D)); ++k) {
    long rest = k;
    double r2 = 0.0;
    for (int a = 0; a < D; ++a) {
      const double offset = static_cast<double>(rest % (2 * reach + 1) - reach) * s_.spacing;
      r2 += offset * offset;
      rest /= 2 * reach + 1;
    }
    if (r2 > 0.0 && r2 < kernel_.support() * kernel_.support()) ++lattice_neighbours_;
  }
  update_porosity();
}

template <int D>
std::string IsphSolver<D>::unresolved_coupling_note() const {
  // The overlap model (Eqs. 21-25) is unresolved: a bead is a point smoothed over a kernel of
  // fluid. A bead wider than the fluid's spacing covers fluid particles of its own, and its
  // kernel is widened to keep it a few diameters wide (SolidInteraction::porosity_h).
  const auto& solids = interaction_->solids();
  std::size_t widest = 0;
  for (std::size_t k = 1; k < solids.size(); ++k)
    if (solids.diameter[k] > solids.diameter[widest]) widest = k;
  const double ratio = solids.size() > 0 ? solids.diameter[widest] / s_.spacing : 0.0;
  if (ratio <= 1.0 + 1e-9) return "";
  std::ostringstream text;
  text << (ratio > 2.0 ? "WARNING: " : "NOTE: ") << "solid id " << solids.id[widest] << " is "
       << std::setprecision(3) << ratio
       << " fluid particle spacings wide (fluid.particle_spacing: " << s_.spacing
       << "): its porosity kernel is widened to h = " << interaction_->porosity_h(widest) * 1e3
       << " mm";
  if (ratio > 2.0)
    text << "; the unresolved coupling assumes solids no wider than the fluid's spacing "
            "(docs/coupling.md): coarsen fluid.particle_spacing to at least "
         << solids.diameter[widest] / 2.0 << " m or expect a drag error";
  return text.str();
}

template <int D>
std::vector<std::string> IsphSolver<D>::active_terms() const {
  std::string projection = "pressure projection (PPE: " + ppe_solver_name(s_.solver) +
                           "; gradient: " + (s_.corrected_gradient ? "corrected" : "Eq. 14");
  if (s_.extrapolated_wall_pressure) projection += "; wall pressure from the Neumann condition";
  if (s_.half_layer_surface_pressure) projection += "; half-layer surface pressure";
  std::vector<std::string> terms{"gravity", projection + ")"};
  if (s_.relaxation > 0 || s_.relaxation_time > 0)
    terms.push_back(s_.relaxation_time > 0 ? "density relaxation (Eq. 20, alpha = dt / " +
                                                 std::to_string(s_.relaxation_time) + " s)"
                                           : "density relaxation (Eq. 20, alpha = " +
                                                 std::to_string(s_.relaxation) + ")");
  if (s_.viscous) terms.push_back("viscosity (Eq. 15)");
  if (s_.smagorinsky) terms.push_back("sub-particle-scale turbulence (Smagorinsky)");
  if (!s_.porous_zones.empty()) {
    using Form = PorousResistance::Form;
    terms.push_back(s_.resistance.form == Form::volume_averaged
                        ? "porosity and Akbari resistance (Eqs. 6-10; the resistance in the "
                          "volume-averaged form, over eps)"
                    : s_.resistance.form == Form::varans
                        ? "porosity and Akbari resistance (Eqs. 6-10 in the VARANS form: "
                          "pressure, gravity and drag reaction times eps)"
                        : "porosity and Akbari resistance (Eqs. 6-10)");
    std::ostringstream faces;
    if (s_.porous_face_width > 0.0)
      faces << "zone faces ramped over " << s_.porous_face_width << " m";
    else
      faces << "sharp zone faces";
    faces << ", " << s_.porosity_smoothing << " smoothing pass"
          << (s_.porosity_smoothing > 1 ? "es" : "");
    terms.back() += " (" + faces.str() + ")";
    bool all_clear = true;
    for (const auto& z : s_.porous_zones) all_clear = all_clear && z.porosity >= 1.0;
    if (all_clear)
      terms.push_back(
          "WARNING: every fluid.porous_zones entry has porosity 1: the resistance is zero there "
          "and the porosity is computed for nothing; remove the zones to skip it");
  }
  if (interaction_ && !solids_present()) {
    terms.push_back(
        "WARNING: fluid.interaction is set but the scene has no solids: no porosity, "
        "drag or buoyancy is computed");
  } else if (interaction_) {
    const auto& in = interaction_->settings();
    terms.push_back(
        "porosity from the solids (Eqs. 21-25, eps >= " + std::to_string(in.porosity_min) + ")");
    terms.push_back(in.momentum == MomentumExchange::Conservative
                        ? "momentum exchange: conservative (weight m g, C_r = 1, the reaction "
                          "of the solids' drag and buoyancy)"
                        : "momentum exchange: Eq. 6 (weight m g / eps, C_r)");
    if (in.drag) {
      std::string drag = "drag on the solids and its reaction: " + drag_law_name(*in.drag);
      if (in.coupling_width != 1.0) {
        std::ostringstream width;
        width << in.coupling_width;
        drag += " (coupling kernel " + width.str() + " times the fluid's)";
      }
      terms.push_back(drag);
    }
    if (in.buoyancy)
      terms.push_back(
          std::string("buoyancy on the solids: ") +
          (*in.buoyancy == BuoyancyModel::Archimedes ? "archimedes (Eq. 26)" : "-V_s grad p"));
    if (std::string note = unresolved_coupling_note(); !note.empty()) terms.push_back(note);
  }
  if (walls_move()) terms.push_back("moving walls");
  if (s_.shifting.coefficient > 0)
    terms.push_back("particle shifting (A = " + std::to_string(s_.shifting.coefficient) +
                    (s_.shifting.travelled ? ", by the distance travelled)"
                                           : ", per step of the flow's own time scale)"));
  if (s_.adaptive_smoothing) terms.push_back("smoothing length following the particle volume");
  terms.insert(terms.end(), s_.setup_notes.begin(), s_.setup_notes.end());
  return terms;
}

template <int D>
const PorousZone<D>& IsphSolver<D>::nearest_zone(const Vec<D>& x) const {
  // A particle just outside a zone's face still has eps < 1 (the porosity is ramped and
  // kernel-smoothed), and Eqs. 9-10 need that medium there (with D50 -> 0 its resistance was
  // infinite and froze the water at every face).
  std::size_t best = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t z = 0; z < s_.porous_zones.size(); ++z) {
    const auto& zone = s_.porous_zones[z];
    const double distance = (x - x.cwiseMax(zone.lo).cwiseMin(zone.hi)).norm();
    if (distance < nearest) {
      nearest = distance;
      best = z;
    }
  }
  return s_.porous_zones[best];
}

template <int D>
bool IsphSolver<D>::walls_move() const {
  return std::any_of(walls_.begin(), walls_.end(), [](const BoxWall<D>& w) { return w.moving(); });
}

template <int D>
Vec<D> IsphSolver<D>::wall_velocity(int wall) const {
  if (wall < 0) return Vec<D>::Zero();
  const auto& w = walls_[static_cast<std::size_t>(wall)];
  return time_ >= w.start_time ? w.velocity : Vec<D>::Zero();
}

template <int D>
void IsphSolver<D>::find_neighbours() {
  const auto t0 = Clock::now();
  const std::size_t n = p_.size();
  double support = kernel_.support();
  const bool adaptive = s_.adaptive_smoothing;
  if (adaptive) {
    // A fluid particle thinned by the solids (volume m / (eps rho) above the lattice's) widens
    // its kernel with its spacing, so that it keeps the neighbours of the clear water.
    smoothing_.assign(n, kernel_.h());
    for (std::size_t i = 0; i < p_.fluid_count; ++i) {
      const double ratio = p_.mass[i] / (p_.porosity[i] * s_.density * s_.lattice_volume);
      smoothing_[i] = kernel_.h() * std::clamp(std::pow(ratio, 1.0 / D), 1.0, 2.0);
    }
    support *= *std::max_element(smoothing_.begin(), smoothing_.end()) / kernel_.h();
  }
  grid_.build(p_.position, support);
  // Dummy particles need no neighbours of their own.
  search_.find(grid_, p_.position, p_.dummy, kernel_, adaptive ? smoothing_ : no_smoothing_, nbrs_);
  seconds_.neighbours += since(t0);
}

template <int D>
void IsphSolver<D>::update_porosity() {
  porosity_rate_.clear();
  if (!porous()) return;  // clear fluid: eps = 1 everywhere, nothing to compute
  const std::size_t n = p_.size();
  std::vector<double> value(n);
  // A boundary particle stands for the fluid beside it (its mass was set the same way, so its
  // kernel density and its reference agree).
  for (std::size_t i = 0; i < n; ++i) {
    value[i] = i < p_.fluid_count ? zones_.at(p_.position[i]) : zones_.at_boundary(p_.position[i]);
  }
  if (nbrs_.start.size() != n + 1) {  // before the first neighbour search
    p_.porosity = value;
    return;
  }
  const bool solids = solids_present();
  if (solids) {
    const auto fraction = interaction_->solid_fraction(p_);
    const double eps_min = interaction_->settings().porosity_min;
    porosity_rate_.assign(n, 0.0);
    for (std::size_t i = 0; i < p_.fluid_count; ++i) {
      const double eps = value[i] - fraction.value[i];
      value[i] = std::clamp(eps, eps_min, 1.0);  // Eq. 21
      if (eps > eps_min && eps < 1.0) porosity_rate_[i] = -fraction.rate[i];
    }
    // A wall particle stands for the fluid beside it: it takes the kernel average of its fluid
    // neighbours' porosity (its own kernel, mostly outside the tank, sees too few solids).
    for (std::size_t i = p_.fluid_count; i < n; ++i) {
      if (p_.is_dummy(i)) continue;
      const auto average = fluid_average(i, [&](std::size_t j, std::size_t) { return value[j]; });
      if (average) value[i] = std::min(value[i], *average);
    }
    for (std::size_t i = p_.fluid_count; i < n; ++i) {
      if (p_.is_dummy(i) && p_.anchor[i] >= 0)
        value[i] = value[static_cast<std::size_t>(p_.anchor[i])];
    }
  }
  // The porosity is kernel-smoothed (`porosity_smoothing` passes) with the weights of the
  // density sum, which is what the particles' kernel density can follow: unsmoothed, one bead
  // next to a fluid particle moves eps there by about 0.1 at dx = d, and a porous zone's face
  // is a jump; the relaxation term of Eq. 20 would read either as compression.
  for (int pass = 0; pass < s_.porosity_smoothing; ++pass) {
    smooth(value);
    if (!porosity_rate_.empty()) smooth(porosity_rate_);
  }
  if (conservative_exchange()) {
    // The state is the Darcy velocity eps v; the momentum is m v. Where moving solids change
    // eps at a particle, v is kept, not eps v, which would change its momentum by the ratio.
    for (std::size_t i = 0; i < p_.fluid_count; ++i) p_.velocity[i] *= value[i] / p_.porosity[i];
  }
  for (std::size_t i = 0; i < p_.fluid_count; ++i) p_.porosity[i] = value[i];
  if (!solids) return;
  // Boundary particles sit on a full lattice; next to a bed they stand for fluid of porosity
  // eps, so their mass is eps rho dx^D (their volume stays dx^D) and the density sum of a fluid
  // particle at the wall sees a bed on both sides. A dummy takes the porosity of its wall
  // particle.
  for (std::size_t i = p_.fluid_count; i < n; ++i) {
    const long anchor = p_.anchor[i];
    p_.porosity[i] =
        p_.is_dummy(i) && anchor >= 0 ? value[static_cast<std::size_t>(anchor)] : value[i];
    p_.mass[i] = s_.density * p_.porosity[i] * s_.lattice_volume;
  }
}

template <int D>
double IsphSolver<D>::self_weight(std::size_t i) const {
  return s_.adaptive_smoothing ? kernel_.w_at(0.0, smoothing_[i]) : kernel_.w(0.0);
}

template <int D>
void IsphSolver<D>::smooth(std::vector<double>& value) const {
  std::vector<double> next(value.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (p_.is_dummy(i)) {
      next[i] = value[i];
      continue;
    }
    const double w0 = self_weight(i);
    double num = w0 * value[i];
    double den = w0;
    for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
      num += nbrs_.w[k] * value[nbrs_.neighbour(k)];
      den += nbrs_.w[k];
    }
    next[i] = num / den;
  }
  value.swap(next);
}

template <int D>
void IsphSolver<D>::update_exchange() {
  if (!solids_present()) {
    reaction_.clear();
    return;
  }
  std::vector<double> volume(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) volume[i] = p_.mass[i] / kernel_density_[i];
  exchange_ = interaction_->exchange(p_, volume, grid_, reaction_);
}

template <int D>
void IsphSolver<D>::set_solids(SolidSample<D> solids) {
  if (!interaction_) {
    if (solids.size() == 0) return;
    throw IsphError(
        "the scene has solids but no fluid.interaction: name the drag and buoyancy "
        "(each may be 'none') so the fluid knows how they act on each other");
  }
  interaction_->set_solids(std::move(solids));
}

template <int D>
RelaxationResult IsphSolver<D>::relax_initial_state(int max_iterations, double tolerance) {
  // Projection steps with the velocities reset after each, without gravity and viscosity: the
  // density-relaxation term of Eq. 20 moves the particles of a thinned lattice until their
  // kernel density meets eps rho, while the solids stay where they are. Time does not advance.
  // (With gravity, or with a stronger relaxation than the scene's, the free surface rises.)
  const double dt = 0.05 * std::sqrt(kernel_.h() / std::max(s_.gravity.norm(), 1e-12));
  const double time = time_;
  const std::uint64_t steps = steps_;
  const IsphSettings<D> scene_settings = s_;
  s_.relaxation_per_flow_step = false;  // the relaxation's own step, without gravity
  s_.relaxation_time = 0.0;
  s_.gravity.setZero();
  s_.viscous = false;
  s_.relaxation = std::max(scene_settings.relaxation, 0.2);
  // The particles keep the velocities they started with (a region's initial velocity).
  const std::vector<Vec<D>> initial_velocity(
      p_.velocity.begin(), p_.velocity.begin() + static_cast<long>(p_.fluid_count));
  for (std::size_t i = 0; i < p_.fluid_count; ++i) p_.velocity[i].setZero();
  RelaxationResult result;
  for (; result.iterations < max_iterations; ++result.iterations) {
    find_neighbours();
    update_porosity();
    update_density_and_surface();
    result.density_error = stats_.density_error_max;
    result.mean_density_error = stats_.density_error_mean;
    if (std::abs(result.mean_density_error) < 0.1 * tolerance && result.density_error < tolerance)
      break;
    reaction_.clear();
    predict(dt);
    solve_pressure(dt);
    correct(dt);
    for (std::size_t i = 0; i < p_.fluid_count; ++i) p_.velocity[i].setZero();
    time_ = time;
  }
  for (std::size_t i = 0; i < p_.fluid_count; ++i) {
    p_.pressure[i] = 0.0;
    p_.velocity[i] = initial_velocity[i];
  }
  s_ = scene_settings;
  steps_ = steps;
  seconds_ = {};
  terms_ = {};
  return result;
}

template <int D>
RelaxationResult IsphSolver<D>::relax_initial_state() {
  const InteractionSettings in = s_.interaction.value_or(InteractionSettings{});
  return relax_initial_state(in.initial_relaxation_iterations, in.initial_relaxation_tolerance);
}

template <int D>
const SolidExchange<D>& IsphSolver<D>::refresh_exchange() {
  find_neighbours();
  update_porosity();
  update_density_and_surface();
  update_exchange();
  return exchange_;
}

template <int D>
double IsphSolver<D>::smallest_moment_eigenvalue(std::size_t i) const {
  // M = -sum_j V_j grad W_ij (x_i - x_j)^T, with each neighbour's reference volume m / (eps
  // rho0): the identity where the kernel is filled, whatever the particles' arrangement.
  Eigen::Matrix<double, D, D> moment = Eigen::Matrix<double, D, D>::Zero();
  for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
    const std::size_t j = nbrs_.neighbour(k);
    const double volume = p_.mass[j] / (p_.porosity[j] * s_.density);
    moment -= volume * nbrs_.f[k] * nbrs_.r[k] * nbrs_.r[k].transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> eigen;
  eigen.computeDirect(moment, Eigen::EigenvaluesOnly);
  return eigen.eigenvalues()(0);
}

template <int D>
void IsphSolver<D>::update_density_and_surface() {
  kernel_density_.resize(p_.size());
  for (std::size_t i = p_.fluid_count; i < p_.size(); ++i) {
    kernel_density_[i] = p_.porosity[i] * s_.density;  // boundary: reference
  }
  std::size_t surface = 0;
  double err_sum = 0.0, err_max = 0.0;
  std::size_t interior = 0;
  const bool bed_of_solids = solids_present();
#pragma omp parallel for schedule(static) reduction(+ : surface, err_sum, interior) reduction(max : err_max)
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.is_dummy(i)) continue;
    double rho = p_.mass[i] * self_weight(i);
    for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k)
      rho += p_.mass[nbrs_.neighbour(k)] * nbrs_.w[k];
    p_.density[i] = rho;  // <rho_bar_i>, Eq. 24 in particle form
    const double target = p_.porosity[i] * s_.density;
    bool at_surface = rho < s_.free_surface_threshold * target;
    if (bed_of_solids && at_surface) {
      // Where eps varies (a bed's top) the kernel sums neighbours of other porosity, and rho
      // falls short of eps_i rho0 inside the water: that must not make a free surface (it put
      // p = 0 across the water at the top of a dense bed). The surface is where the kernel is
      // not filled, each neighbour counted with its own volume m_j / (eps_j rho0). Not for the
      // fixed porous zones: at their sharp faces the seepage case then blows up at t = 0.09 s
      // (docs/fluid.md).
      double filled = p_.mass[i] / p_.porosity[i] * self_weight(i);
      for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k)
        filled += p_.mass[nbrs_.neighbour(k)] / p_.porosity[nbrs_.neighbour(k)] * nbrs_.w[k];
      at_surface = filled < s_.free_surface_threshold * s_.density;
    }
    // The density alone mistakes a disordered interior for surface (a lattice jittered by 0.1
    // dx puts 12 % of the interior below 0.97): a surface particle's kernel must also be
    // truncated, the smallest eigenvalue of its moment matrix below 0.75 (about 0.48 in a flat
    // surface's top row, 0.9 in the row below, 0.85-0.97 inside a jittered lattice; Marrone et
    // al. 2010 use the same bound).
    // And in clear water a particle with less than half a lattice's neighbours is surface by
    // the same bound however dense: a clump of a few particles squeezed together in a splash
    // reads as interior, and its pressure goes to 0.3-1 MPa and throws the clump apart at tens
    // of m/s. Fluid thinned by solids has fewer neighbours too; there only a nearly empty
    // kernel (below 0.2) makes surface, or the packed bed's flow through its beads slows by a
    // tenth.
    const std::size_t neighbours = nbrs_.end(i) - nbrs_.begin(i);
    if (at_surface) {
      at_surface = smallest_moment_eigenvalue(i) < 0.75;
    } else if (neighbours < lattice_neighbours_ / 2) {
      at_surface = smallest_moment_eigenvalue(i) < (p_.porosity[i] < 1.0 ? 0.2 : 0.75);
    }
    p_.free_surface[i] = at_surface;
    // The SPH sums weight each neighbour by its volume m / rho. Inside, the kernel density keeps
    // the volumes tiling space even where masses meet a different porosity (a clear-water
    // particle entering a porous zone has twice the volume its target density implies); at the
    // free surface, where the kernel is truncated, the reference density is used.
    kernel_density_[i] = at_surface ? target : rho;
    if (!p_.is_fluid(i)) continue;  // a dry wall particle: p = 0 like the free surface
    if (at_surface) {
      ++surface;
    } else {
      const double e = (rho - target) / target;
      err_sum += e;
      err_max = std::max(err_max, std::abs(e));
      ++interior;
    }
  }
  stats_.surface_particles = surface;
  stats_.density_error_mean = interior ? err_sum / static_cast<double>(interior) : 0.0;
  stats_.density_error_max = err_max;
}

template <int D>
void IsphSolver<D>::predict(double dt) {
  const double eta2 = 0.01 * kernel_.h() * kernel_.h();
  const std::size_t nf = p_.fluid_count;
  predicted_.resize(p_.size());
  for (std::size_t j = nf; j < p_.size(); ++j) predicted_[j] = wall_velocity(p_.moving_wall[j]);
  from_walls_.assign(nf, Vec<D>::Zero());
  from_moving_walls_.assign(nf, Vec<D>::Zero());
  if (tracker_.active()) tracker_.start_step(nf);
  if (s_.smagorinsky) {
    terms_.time("turbulence", [&] {
      // Sub-particle-scale eddy viscosity nu_t = (C_s dx)^2 sqrt(2 S:S).
      const double cs_dx = *s_.smagorinsky * s_.spacing;
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < nf; ++i) {
        Eigen::Matrix<double, D, D> grad = Eigen::Matrix<double, D, D>::Zero();
        for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
          const std::size_t j = nbrs_.neighbour(k);
          const Vec<D> vj =
              p_.is_fluid(j) ? Vec<D>(p_.velocity[j]) : wall_velocity(p_.moving_wall[j]);
          const double vol = p_.mass[j] / kernel_density_[j];
          grad += vol * (vj - p_.velocity[i]) * (nbrs_.f[k] * nbrs_.r[k]).transpose();
        }
        const Eigen::Matrix<double, D, D> strain = 0.5 * (grad + grad.transpose());
        eddy_viscosity_[i] =
            cs_dx * cs_dx * std::sqrt(2.0 * (strain.array() * strain.array()).sum());
      }
    });
  }
  const bool viscous = s_.viscous || s_.smagorinsky;
  if (viscous) {
    terms_.time("viscosity", [&] {
      viscous_rate_.resize(nf);
      const double nu = s_.viscous ? s_.viscosity : 0.0;
      std::vector<double> nu_e(nf);  // Eq. 8, once per particle rather than once per pair
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < nf; ++i) nu_e[i] = (nu + eddy_viscosity_[i]) / p_.porosity[i];
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < nf; ++i) {
        const double eps = p_.porosity[i];
        const double cr = coefficient_cr(i);
        const double rho_i = kernel_density_[i];
        const double nu_i = nu_e[i];
        Vec<D> lap = Vec<D>::Zero();  // Eq. 15 applied to v_bar, times nu_E
        Vec<D> lap_walls = Vec<D>::Zero(), lap_moving_walls = Vec<D>::Zero();
        for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
          const std::size_t j = nbrs_.neighbour(k);
          const double rho_j = kernel_density_[j];
          const bool wall = !p_.is_fluid(j);
          const Vec<D> vj = wall ? wall_velocity(p_.moving_wall[j]) : Vec<D>(p_.velocity[j]);
          // A pair of fluid particles uses the mean of their nu_E, so that with an eddy
          // viscosity that differs between them the pair still exchanges equal and opposite
          // momentum; at a wall the fluid particle's own.
          const double nu_pair = wall ? nu_i : 0.5 * (nu_i + nu_e[j]);
          const double coefficient = p_.mass[j] * (rho_i + rho_j) / (rho_i * rho_j) * nbrs_.f[k] *
                                     nbrs_.r[k].squaredNorm() / (nbrs_.r[k].squaredNorm() + eta2);
          const Vec<D> term = coefficient * nu_pair * (p_.velocity[i] - vj);
          lap += term;
          if (wall) {
            lap_walls += term;
            if (on_moving_wall(j)) lap_moving_walls += term;
            if (const int slot = tracker_.slot_of_particle(j); slot >= 0)
              tracker_.given(i, slot) += p_.mass[i] / cr * term;
          }
        }
        viscous_rate_[i] = (eps / cr) * lap;
        // m_i times the interstitial rate (v_bar / eps) that the wall terms gave
        from_walls_[i] = p_.mass[i] / cr * lap_walls;
        from_moving_walls_[i] = p_.mass[i] / cr * lap_moving_walls;
      }
    });
  }
  const bool reaction = !reaction_.empty();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < nf; ++i) {
    const double cr = coefficient_cr(i);
    const double weight = body_weight(i);
    // (eps / C_r) w g / eps; w = eps for VARANS and the conservative form (weight m g)
    Vec<D> rate = weight * s_.gravity / cr;
    // Eq. 11 through the solids: the reaction of their drag per unit fluid mass, divided by eps
    // like the pressure and gravity terms of Eq. 6, and like them times w (docs/coupling.md;
    // one factor on all three keeps their balance with each other): then a steady flow
    // through a bed has the pressure gradient of the two-fluid balance eps grad p = beta v_r,
    // i.e. Ergun's with the ergun law; taken as printed, Eq. 6 would give eps times that. In the
    // conservative form (w = eps, C_r = 1) the reaction, of the buoyancy too, changes m v by
    // itself.
    if (reaction) rate += weight * reaction_[i] / (cr * p_.mass[i]);
    if (viscous) rate += viscous_rate_[i];
    predicted_[i] = p_.velocity[i] + dt * rate;
  }
  if (!s_.porous_zones.empty()) {
    terms_.time("porous_resistance", [&] {
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < nf; ++i) {
        const double eps = p_.porosity[i];
        if (!(eps < 1.0)) continue;
        const double cr = inertia_coefficient(eps);
        // Eqs. 9-10, implicit: the drag of a dense medium is far stiffer than the flow. Across
        // a zone's face, where the porosity ramps from the zone's to 1, the zone's resistance
        // in proportion to the solid fraction, (1 - eps) / (1 - eps_zone): a and b are convex
        // in eps, and evaluated at the ramped eps a face would resist half as much as the
        // sharp face of the model (the seepage case drained 10-20 % too fast at dx = 5 mm).
        const PorousZone<D>& zone = nearest_zone(p_.position[i]);
        const double d50 = std::max(zone.d50, 1e-12);
        const double eps_law = eps <= zone.porosity ? eps : std::min(zone.porosity, 1.0 - 1e-12);
        const double share = (1.0 - eps) / (1.0 - eps_law);
        const double one_minus = 1.0 - eps_law, eps3 = eps_law * eps_law * eps_law;
        const double a = share * s_.resistance.alpha_c * s_.viscosity * one_minus * one_minus /
                         (eps3 * d50 * d50);
        const double b = share * s_.resistance.beta_c * one_minus / (eps3 * d50);
        const double weight = s_.resistance.resistance_over_eps() ? 1.0 / cr : eps / cr;
        predicted_[i] /= 1.0 + dt * weight * (a + b * p_.velocity[i].norm());
      }
    });
  }
}

template <int D>
void IsphSolver<D>::solve_pressure(double dt) {
  auto t0 = Clock::now();
  const double eta2 = 0.01 * kernel_.h() * kernel_.h();
  const double rho0 = s_.density;
  const bool volume_form = solids_present();
  // alpha per step of the flow's own time scale: with alpha per step, a CFL-cut step and a
  // density error feed each other (the relaxation's kick alpha delta h / dt raises the speed,
  // the CFL limit cuts the step again: the dam break at CFL 0.1 collapsed to a 2e-10 s step),
  // and a scene whose coupling step is small (1e-4 s) relaxes twenty times harder.
  double alpha = s_.relaxation;
  if (s_.relaxation_per_flow_step) {
    double v_max = 0.0;
    for (std::size_t i = 0; i < p_.fluid_count; ++i)
      v_max = std::max(v_max, p_.velocity[i].norm() / p_.porosity[i]);
    if (const double step = flow_step(v_max); step > 0.0) alpha *= std::min(1.0, dt / step);
  }
  if (s_.relaxation_time > 0.0) alpha = std::min(1.0, dt / s_.relaxation_time);
  const std::size_t n = p_.size();
  const bool wall_neumann = s_.extrapolated_wall_pressure;
  const double surface_pressure = surface_dirichlet_pressure();
  // The corrector moves particle i by dt k_i grad p / rho0, k = (driving weight) / C_r. Where k
  // varies as much as the VARANS form's eps / C_r does across a zone's face (1 to 0.36 at eps
  // 0.49), the PPE is div(k grad p) with each pair's mean k and the rows multiplied by k_i
  // (symmetric still); without it the face's hydrostatic pressure is no solution of the PPE and
  // the seepage case blows up at t = 0.095 s.
  const bool pair_mobility = porous() && s_.resistance.form == PorousResistance::Form::varans;
  std::vector<double> mobility(pair_mobility ? n : 0);
  for (std::size_t j = 0; j < mobility.size(); ++j)
    mobility[j] = pressure_weight(j) / coefficient_cr(j);
  release_enclosed_groups();
  std::vector<long> unknown(n, -1);
  long count = 0;
  // Every particle of the system keeps its row whether or not it is on the free surface this
  // step (a Dirichlet particle's row is its diagonal alone, with the value 0, and its pressure
  // enters its neighbours' rows as known): the matrix keeps its size and each row its particle
  // from step to step, so that cg_amg can reuse its multigrid hierarchy (docs/performance.md).
  long dirichlet = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!in_pressure_system(i)) continue;
    unknown[i] = count++;
    if (p_.free_surface[i]) ++dirichlet;
  }
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(count);
  Eigen::VectorXd x(count);
  // The rows are written straight into compressed storage: particle i's row has room for its
  // neighbours and the diagonal at nbrs_.begin(i) + i, and is compacted below (triplets and
  // setFromTriplets cost more than the coefficients: bench/fluid_scaling, docs/performance.md).
  ppe_columns_.resize(nbrs_.pairs() + n);
  ppe_values_.resize(nbrs_.pairs() + n);
  std::vector<int> row_size(static_cast<std::size_t>(count) + 1, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const long row = unknown[i];
    if (row < 0) continue;
    const std::size_t slot0 = nbrs_.begin(i) + i;
    std::size_t slot = slot0;
    const auto add_entry = [&](long column, double value) {
      ppe_columns_[slot] = static_cast<int>(column);
      ppe_values_[slot++] = value;
    };
    const double eps = p_.porosity[i];
    const double target = eps * rho0;  // rho0_bar of particle i
    const double rho_i = kernel_density_[i];
    const double mobility_i = pair_mobility ? mobility[i] : 1.0;
    double divergence = 0.0;  // Eq. 13
    double diagonal = 0.0;
    double known = 0.0;  // the row's terms in pressures that are not unknowns
    const double volume_i = p_.mass[i] / rho_i;
    for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
      const std::size_t j = nbrs_.neighbour(k);
      const Vec<D> grad = nbrs_.f[k] * nbrs_.r[k];
      const double rho_j = kernel_density_[j];
      // With extrapolated wall pressure a boundary particle stands for fluid that moves with the
      // wall and feels gravity like the fluid does, so still water has no divergence at a wall
      // and the wall's pressure comes from the Neumann condition below.
      const bool neumann_neighbour = wall_neumann && !p_.is_fluid(j);
      const Vec<D> vj = neumann_neighbour
                            ? Vec<D>(wall_velocity(p_.moving_wall[j]) +
                                     dt * body_weight(j) * s_.gravity / coefficient_cr(j))
                            : Vec<D>(predicted_[j]);
      double c;
      if (volume_form) {
        // Where the porosity, and with it the particle volume V = m / rho_bar, varies (a bed
        // of solids), the sums are weighted by the neighbour's volume V_j, which makes them
        // exact for a linear field however the particles thin out; otherwise a hydrostatic
        // pressure is no solution at a bed's edge and the fluid streams through it. The
        // Laplacian row is multiplied by V_i, so the matrix stays symmetric.
        const double volume_j = p_.mass[j] / rho_j;
        divergence += volume_j * (vj - predicted_[i]).dot(grad);
        const double shape =
            nbrs_.f[k] * nbrs_.r[k].squaredNorm() / (nbrs_.r[k].squaredNorm() + eta2);
        c = 2.0 * volume_i * volume_j * shape;
      } else {
        divergence += p_.mass[j] * (vj - predicted_[i]).dot(grad);
        // Eq. 15 with the masses averaged, so the matrix is symmetric (exact for equal masses).
        c = 0.5 * (p_.mass[i] + p_.mass[j]) * (rho_i + rho_j) / (rho_i * rho_j) * nbrs_.f[k] *
            nbrs_.r[k].squaredNorm() / (nbrs_.r[k].squaredNorm() + eta2);
      }
      if (pair_mobility) c *= 0.5 * (mobility_i + mobility[j]);
      if (neumann_neighbour) {
        // dp/dn = rho0 g.n: p_j - p_i = rho0 g.(x_j - x_i), a known difference.
        known -= c * rho0 * s_.gravity.dot(nbrs_.r[k]);
        continue;
      }
      // Dummies stay out of the Laplacian: the matrix is symmetric positive definite for every
      // solver, and all solvers see the same system.
      if (p_.is_dummy(j)) continue;
      diagonal -= c;
      if (unknown[j] >= 0 && !p_.free_surface[j]) {
        add_entry(unknown[j], c);
      } else if (p_.is_fluid(j)) {
        known += c * surface_pressure;  // a free-surface particle (a dry wall particle has 0)
      }
    }
    if (p_.free_surface[i]) {
      slot = slot0;
      add_entry(row, diagonal != 0.0 ? diagonal : 1.0);
      row_size[static_cast<std::size_t>(row) + 1] = 1;
      rhs(row) = 0.0;
      x(row) = 0.0;
      continue;
    }
    if (!volume_form) divergence /= rho_i;
    // Continuity of the unified equation, d eps/dt + div v_bar = 0: where solids move, the
    // projection makes room for them instead of leaving it to the relaxation term.
    if (!porosity_rate_.empty() && i < p_.fluid_count) divergence += porosity_rate_[i];
    add_entry(row, diagonal);
    sort_row(ppe_columns_.data() + slot0, ppe_values_.data() + slot0, slot - slot0);
    row_size[static_cast<std::size_t>(row) + 1] = static_cast<int>(slot - slot0);
    const double cr = coefficient_cr(i);
    // Eq. 20 (over the weight of the pressure term in the corrector)
    const double source =
        mobility_i * cr / (eps * pressure_weight(i)) *
        (target / dt * divergence + alpha * eps * (target - p_.density[i]) / (dt * dt));
    rhs(row) = (volume_form ? -volume_i * source : -source) - known;
    x(row) = p_.pressure[i];  // warm start
  }
  SparseMatrix a(count, count);
  for (long r = 0; r < count; ++r)
    row_size[static_cast<std::size_t>(r) + 1] += row_size[static_cast<std::size_t>(r)];
  a.resizeNonZeros(row_size.back());
  std::copy(row_size.begin(), row_size.end(), a.outerIndexPtr());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const long row = unknown[i];
    if (row < 0) continue;
    const std::size_t from = nbrs_.begin(i) + i;
    const int begin = row_size[static_cast<std::size_t>(row)];
    const int size = row_size[static_cast<std::size_t>(row) + 1] - begin;
    std::copy_n(ppe_columns_.data() + from, size, a.innerIndexPtr() + begin);
    std::copy_n(ppe_values_.data() + from, size, a.valuePtr() + begin);
  }
  seconds_.assembly += since(t0);
  t0 = Clock::now();
  PpeResult result;
  try {
    result = ppe_.solve(a, rhs, x);
  } catch (const PpeError& e) {
    seconds_.solve += since(t0);
    throw IsphError(std::string(e.what()) + " at step " + std::to_string(steps_) +
                    " (t = " + std::to_string(time_) + " s)");
  }
  seconds_.solve += since(t0);
  stats_.ppe_iterations = result.iterations;
  stats_.ppe_residual = result.residual;
  stats_.unknowns = static_cast<std::size_t>(count - dirichlet);
  for (std::size_t i = 0; i < n; ++i) {
    p_.pressure[i] = unknown[i] >= 0 && !p_.free_surface[i]
                         ? x(unknown[i])
                         : (p_.is_fluid(i) ? surface_pressure : 0.0);
  }
  if (wall_neumann) {
    extrapolate_boundary_pressure();
    return;
  }
  // Dummies: the pressure of their wall particle plus the hydrostatic difference, so that the
  // pressure gradient near a wall sees a complete kernel.
  for (std::size_t d = p_.fluid_count; d < n; ++d) {
    if (!p_.is_dummy(d) || p_.anchor[d] < 0) continue;
    const std::size_t w = static_cast<std::size_t>(p_.anchor[d]);
    const double hydrostatic = rho0 * s_.gravity.dot(p_.position[d] - p_.position[w]);
    p_.pressure[d] = p_.pressure[w] > 0.0 ? p_.pressure[w] + hydrostatic : 0.0;
  }
}

template <int D>
void IsphSolver<D>::extrapolate_boundary_pressure() {
  // Every boundary particle, wall or dummy, takes the kernel-weighted pressure of the fluid
  // particles that see it, carried to it with the hydrostatic difference (Adami et al. 2012
  // without the wall's acceleration): the value the Neumann condition assumed. Unclamped, so
  // that a linear field stays linear across the wall. Summed from the fluid's side, so a dummy
  // needs no neighbour list of its own, and each boundary particle hears only the water that
  // reaches it: a dummy in the middle of a gate three layers thick is as near the dry face as
  // the wet one, and a dummy that mirrored its nearest wall particle could take the dry face's
  // 0 (the still water behind the gate then moved at 0.07 m/s after 0.5 s). A boundary particle
  // no fluid reaches keeps 0. In order over the fluid: the same sums on any thread count.
  const std::size_t n = p_.size();
  std::vector<double> sum(n, 0.0);
  std::vector<double>& weight = boundary_weight_;
  weight.assign(n, 0.0);
  for (std::size_t i = 0; i < p_.fluid_count; ++i) {
    for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
      const std::size_t b = nbrs_.neighbour(k);
      if (p_.is_fluid(b)) continue;
      // r_ib = x_i - x_b: the boundary particle lies at -r_ib from the fluid particle
      sum[b] += nbrs_.w[k] * (p_.pressure[i] - s_.density * s_.gravity.dot(nbrs_.r[k]));
      weight[b] += nbrs_.w[k];
    }
  }
  for (std::size_t b = p_.fluid_count; b < n; ++b)
    p_.pressure[b] = weight[b] > 0.0 ? sum[b] / weight[b] : 0.0;
}

template <int D>
template <typename Value>
std::optional<double> IsphSolver<D>::fluid_average(std::size_t i, Value&& value) const {
  double sum = 0.0, weight = 0.0;
  for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
    const std::size_t j = nbrs_.neighbour(k);
    if (!p_.is_fluid(j)) continue;
    sum += nbrs_.w[k] * value(j, k);
    weight += nbrs_.w[k];
  }
  if (!(weight > 0.0)) return std::nullopt;
  return sum / weight;
}

template <int D>
bool IsphSolver<D>::in_pressure_system(std::size_t i) const {
  return s_.extrapolated_wall_pressure ? p_.is_fluid(i) : !p_.is_dummy(i);
}

template <int D>
double IsphSolver<D>::surface_dirichlet_pressure() const {
  return s_.half_layer_surface_pressure ? 0.5 * s_.density * s_.gravity.norm() * s_.spacing : 0.0;
}

template <int D>
double IsphSolver<D>::coefficient_cr(std::size_t i) const {
  // The conservative form has no added mass: C_r's inertia would need its reaction on the solids.
  return porous() && !conservative_exchange() ? inertia_coefficient(p_.porosity[i]) : 1.0;
}

template <int D>
double IsphSolver<D>::pressure_weight(std::size_t i) const {
  return porous() && !conservative_exchange() ? s_.resistance.driving_weight(p_.porosity[i]) : 1.0;
}

template <int D>
double IsphSolver<D>::body_weight(std::size_t i) const {
  if (!porous()) return 1.0;
  // The conservative form: the fluid's own weight eps rho V g = m g (Eq. 6's m g / eps carries
  // the solids' buoyancy, which that form gives the fluid as the reaction of the solids' force).
  return conservative_exchange() ? p_.porosity[i] : s_.resistance.driving_weight(p_.porosity[i]);
}

template <int D>
void IsphSolver<D>::release_enclosed_groups() {
  // A group of interior particles that touches no p = 0 particle (a drop, a pocket cut off by
  // the solids) makes the PPE singular: nothing sets its pressure level. Such a group is free
  // surface as a whole.
  const std::size_t n = p_.size();
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::size_t> members, stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (seen[start] || !in_pressure_system(start) || p_.free_surface[start]) continue;
    members.clear();
    stack.assign(1, start);
    seen[start] = 1;
    bool anchored = false;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      members.push_back(i);
      for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
        const std::size_t j = nbrs_.neighbour(k);
        if (!in_pressure_system(j)) continue;
        if (p_.free_surface[j]) {
          anchored = true;
        } else if (!seen[j]) {
          seen[j] = 1;
          stack.push_back(j);
        }
      }
    }
    if (!anchored) {
      for (std::size_t i : members) p_.free_surface[i] = 1;
    }
  }
}

template <int D>
void IsphSolver<D>::correct(double dt) {
  const double rho0 = s_.density;
  double max_speed = 0.0;
#pragma omp parallel for schedule(static) reduction(max : max_speed)
  for (std::size_t i = 0; i < p_.fluid_count; ++i) {
    const double eps = p_.porosity[i];
    const double rho_i = kernel_density_[i];
    Vec<D> grad = Vec<D>::Zero();
    // With Eq. 14 the walls' share of the pressure term: each pair's term is antisymmetric, so
    // this is exactly the force between the fluid and the walls that moved the fluid (the
    // corrected gradient's wall force is the pressure over the wall faces, sum_wall_forces).
    Vec<D> walls = Vec<D>::Zero(), moving_walls = Vec<D>::Zero();
    const auto symmetric_term = [&](std::size_t j, std::size_t k) -> Vec<D> {
      const double rho_j = kernel_density_[j];
      return p_.mass[j] * (p_.pressure[j] / (rho_j * rho_j) + p_.pressure[i] / (rho_i * rho_i)) *
             (nbrs_.f[k] * nbrs_.r[k]);
    };
    const auto add_wall_share = [&](std::size_t j, const Vec<D>& term) {
      walls += term;
      if (on_moving_wall(j)) moving_walls += term;
    };
    const double cr = coefficient_cr(i);
    // What multiplies Eq. 14's sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad W_ij (rho: the
    // kernel density) in the update of v_bar. In clear water 1, i.e. Eq. 14 divided by rho_i:
    // each pair then gives its two particles equal and opposite momentum, and the fluid's
    // momentum changes only by gravity and the walls. Where eps < 1, rho_i / rho0 times Eq. 6's
    // eps / C_r / eps: the eps and C_r of Eq. 6 break that symmetry anyway, and there the kernel
    // density of particles among other masses (a zone's face) is far from eps rho0, which the
    // PPE assumed (the porous dam break blows up at t = 0.68 s with 1 / rho_i there).
    // The conservative form: eps, Eq. 14 divided by rho_i / eps_i, so that m_i times the
    // interstitial rate is the pair sum m_i sum_j m_j (...) grad W_ij whatever the porosity: the
    // whole pressure force of the particle's bulk volume (docs/coupling.md).
    const double symmetric_factor =
        conservative_exchange()
            ? eps
            : pressure_weight(i) * (eps < 1.0 ? (eps / cr) * rho_i / (eps * rho0) : 1.0 / cr);
    double factor;  // what multiplies grad in the update of v_bar
    if (s_.corrected_gradient) {
      // First-order consistent gradient: differences of p, renormalized by the kernel's moment
      // matrix B. Exact for a linear pressure field even where the kernel is truncated (the free
      // surface), where Eq. 14 pushes surface particles out of the water.
      Eigen::Matrix<double, D, D> moment = Eigen::Matrix<double, D, D>::Zero();
      for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
        const std::size_t j = nbrs_.neighbour(k);
        const double volume = p_.mass[j] / kernel_density_[j];
        const Vec<D> gw = nbrs_.f[k] * nbrs_.r[k];
        grad += volume * (p_.pressure[j] - p_.pressure[i]) * gw;
        moment -= volume * gw * nbrs_.r[k].transpose();
      }
      const double det = moment.determinant();
      if (std::abs(det) > 1e-3)
        grad = moment.transpose().inverse() * grad;             // else: too few neighbours
      factor = pressure_weight(i) * (eps / cr) / (eps * rho0);  // Eq. 6, rho_bar = eps rho0
    } else {
      for (std::size_t k = nbrs_.begin(i); k < nbrs_.end(i); ++k) {
        const std::size_t j = nbrs_.neighbour(k);
        const Vec<D> term = symmetric_term(j, k);
        grad += term;
        if (p_.is_fluid(j)) continue;
        add_wall_share(j, term);
        if (const int slot = tracker_.slot_of_particle(j); slot >= 0)
          tracker_.given(i, slot) -= p_.mass[i] / eps * symmetric_factor * term;
      }
      factor = symmetric_factor;  // Eq. 14 in Eq. 6
    }
    p_.velocity[i] = predicted_[i] - dt * factor * grad;
    // m_i times the interstitial rate (v_bar / eps) that the walls' terms give
    from_walls_[i] -= p_.mass[i] / eps * symmetric_factor * walls;
    from_moving_walls_[i] -= p_.mass[i] / eps * symmetric_factor * moving_walls;
    max_speed = std::max(max_speed, p_.velocity[i].norm() / eps);
  }
  stats_.max_speed = max_speed;
  if (s_.shifting.coefficient > 0.0) {
    terms_.time("particle_shifting", [&] {
      std::vector<double> volume(p_.size());
      for (std::size_t j = 0; j < p_.size(); ++j) volume[j] = p_.mass[j] / kernel_density_[j];
      shifting_.compute(p_, nbrs_, volume, s_.adaptive_smoothing ? smoothing_ : no_smoothing_, dt,
                        flow_step(max_speed), shift_);
    });
  }
  // Where each particle was, for the boxes: a particle that enters one is put back through the
  // face it crossed.
  if (!walls_.empty())
    start_position_.assign(p_.position.begin(),
                           p_.position.begin() + static_cast<long>(p_.fluid_count));
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p_.fluid_count; ++i) {
    p_.position[i] += dt * p_.velocity[i] / p_.porosity[i];  // interstitial velocity
    if (s_.shifting.coefficient > 0.0) p_.position[i] += shift_[i];
  }
  if (walls_move()) {
    terms_.time("moving_walls", [&] {
      for (std::size_t b = p_.fluid_count; b < p_.size(); ++b) {
        const Vec<D> v = wall_velocity(p_.moving_wall[b]);
        p_.velocity[b] = v;
        p_.position[b] += dt * v;
      }
    });
  }
  time_ += dt;
  keep_out_of_walls(dt);
}

template <int D>
void IsphSolver<D>::keep_out_of_walls(double dt) {
  // Free-surface particles carry p = 0 and so feel no wall pressure: a jet along the floor or a
  // splash onto a wall could pass through the boundary layers. The walls are known exactly,
  // so a fluid particle that comes closer than dx/2 is put back at dx/2 with its velocity into
  // the wall removed.
  const double gap = 0.5 * s_.spacing;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p_.fluid_count; ++i) {
    Vec<D>& x = p_.position[i];
    Vec<D>& v = p_.velocity[i];
    const Vec<D> v_before = v;
    // Each wall's push is the change of velocity it made, credited to that wall (the moving
    // ones' to the force on the moving walls, a tracked one's to its own).
    Vec<D> moving_push = Vec<D>::Zero();
    auto pushed = [&](const WallTarget& wall, const Vec<D>& v_was, bool moving) {
      if (v == v_was) return;
      const Vec<D> push = p_.mass[i] / p_.porosity[i] * (v - v_was) / dt;
      if (moving) moving_push += push;
      if (!tracker_.active()) return;
      if (const int slot = tracker_.slot_of(wall); slot >= 0) tracker_.given(i, slot) += push;
    };
    for (int a = 0; a < D; ++a) {
      const Vec<D> v_was = v;
      if (x(a) < s_.tank_lo(a) + gap) {
        x(a) = s_.tank_lo(a) + gap;
        v(a) = std::max(v(a), 0.0);
        pushed({WallTarget::Kind::TankFace, 2 * a}, v_was, false);
      } else if (x(a) > s_.tank_hi(a) - gap) {
        x(a) = s_.tank_hi(a) - gap;
        v(a) = std::min(v(a), 0.0);
        pushed({WallTarget::Kind::TankFace, 2 * a + 1}, v_was, false);
      }
    }
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const auto& wall = walls_[w];
      const Vec<D> shift = wall.velocity * std::max(0.0, time_ - wall.start_time);
      const Vec<D> lo = wall.lo + shift - Vec<D>::Constant(gap),
                   hi = wall.hi + shift + Vec<D>::Constant(gap);
      if (!((x.array() > lo.array()).all() && (x.array() < hi.array()).all())) continue;
      const Vec<D> v_was = v;
      // Out through the face the particle crossed during the step (the box's own motion
      // included), else the nearest. Sent to the nearest face regardless, the particles that
      // enter a rising gate's side near its lower edge land on its bottom face, on the x of the
      // particles coming from below: two particles at one place, which the next pressure solve
      // shoots apart (the gate from rest, water only, dx = 0.3 mm: peak speed in the first 3 ms
      // 7.2 m/s that way, 4.5 m/s this way; docs/performance.md).
      const Vec<D> before = wall.velocity * std::max(0.0, time_ - dt - wall.start_time);
      const Vec<D> lo0 = wall.lo + before - Vec<D>::Constant(gap),
                   hi0 = wall.hi + before + Vec<D>::Constant(gap);
      const Vec<D>& x0 = start_position_[i];
      int axis = -1;
      double depth = std::numeric_limits<double>::infinity();
      bool to_high = false;
      auto consider = [&](int a, double d, bool high) {
        if (d < depth) {
          depth = d;
          axis = a;
          to_high = high;
        }
      };
      for (int a = 0; a < D; ++a) {
        if (x0(a) <= lo0(a)) consider(a, x(a) - lo(a), false);
        if (x0(a) >= hi0(a)) consider(a, hi(a) - x(a), true);
      }
      if (axis < 0) {
        for (int a = 0; a < D; ++a) {
          consider(a, x(a) - lo(a), false);
          consider(a, hi(a) - x(a), true);
        }
      }
      const double wall_v = wall_velocity(static_cast<int>(w))(axis);
      x(axis) = to_high ? hi(axis) : lo(axis);
      v(axis) = to_high ? std::max(v(axis), wall_v) : std::min(v(axis), wall_v);
      pushed({WallTarget::Kind::Box, static_cast<int>(w)}, v_was, wall.moving());
    }
    if (v == v_before) continue;
    from_walls_[i] += p_.mass[i] / p_.porosity[i] * (v - v_before) / dt;
    from_moving_walls_[i] += moving_push;
  }
}

template <int D>
void IsphSolver<D>::track_forces_on(std::vector<WallTarget> walls) {
  for (const auto& wall : walls) {
    const bool known = wall.kind == WallTarget::Kind::Box
                           ? wall.index >= 0 && wall.index < static_cast<int>(walls_.size())
                           : wall.index >= 0 && wall.index < 2 * D;
    if (!known)
      throw IsphError("no wall " +
                      std::string(wall.kind == WallTarget::Kind::Box ? "box " : "tank face ") +
                      std::to_string(wall.index) + " to report the force on");
  }
  tracker_ = WallForceTracker<D>(std::move(walls), p_, s_.tank_lo, s_.tank_hi);
}

template <int D>
void IsphSolver<D>::sum_wall_forces() {
  Vec<D> all = Vec<D>::Zero(), moving = Vec<D>::Zero();
  for (std::size_t i = 0; i < p_.fluid_count; ++i) {  // in order: the same sum on any thread count
    all -= from_walls_[i];
    moving -= from_moving_walls_[i];
  }
  std::vector<Vec<D>> on_tracked(tracker_.count(), Vec<D>::Zero());
  if (s_.corrected_gradient) {
    // The pressure's share: its integral over the wetted faces (wall_faces.hpp). The corrected
    // gradient has no pairs whose wall share would be the force; the pair terms of Eq. 14
    // read the gate's hydrostatic load 6.8 % low, the faces 0.1 % (dx = 5 mm).
    const double area = std::pow(s_.spacing, D - 1);
    for (const auto& face : faces_) {
      const bool wet = s_.extrapolated_wall_pressure ? boundary_weight_[face.particle] > 0.0
                                                     : p_.pressure[face.particle] > 0.0;
      if (!wet) continue;
      const double p_face = p_.pressure[face.particle] + s_.density * s_.gravity.dot(face.to_face);
      if (!(p_face > 0.0)) continue;
      const Vec<D> force = p_face * area * face.normal;
      all += force;
      if (face.wall >= 0 && walls_[static_cast<std::size_t>(face.wall)].moving()) moving += force;
      if (const int slot = tracker_.slot_of_particle(face.particle); slot >= 0)
        on_tracked[static_cast<std::size_t>(slot)] += force;
    }
  }
  if (tracker_.active()) tracker_.finish(on_tracked);
  stats_.wall_force = {};
  stats_.moving_wall_force = {};
  for (int a = 0; a < D; ++a) {
    stats_.wall_force[static_cast<std::size_t>(a)] = all(a);
    stats_.moving_wall_force[static_cast<std::size_t>(a)] = moving(a);
  }
}

template <int D>
void IsphSolver<D>::check_state() const {
  // A cheap scan first: the message is only built for the particle that fails.
  const auto bad = [&](std::size_t i) {
    const Vec<D>& x = p_.position[i];
    return !x.allFinite() || !p_.velocity[i].allFinite() || !std::isfinite(p_.pressure[i]) ||
           p_.velocity[i].norm() / p_.porosity[i] > s_.max_speed ||
           (x.array() < s_.domain_lo.array()).any() || (x.array() > s_.domain_hi.array()).any();
  };
  std::size_t first_bad = p_.fluid_count;
#pragma omp parallel for schedule(static) reduction(min : first_bad)
  for (std::size_t i = 0; i < p_.fluid_count; ++i) {
    if (bad(i)) first_bad = std::min(first_bad, i);
  }
  if (first_bad < p_.fluid_count) throw IsphError(state_failure(first_bad));
}

template <int D>
std::string IsphSolver<D>::state_failure(std::size_t i) const {
  std::ostringstream text;
  const char* what = !p_.position[i].allFinite()      ? "position"
                     : !p_.velocity[i].allFinite()    ? "velocity"
                     : !std::isfinite(p_.pressure[i]) ? "pressure"
                                                      : nullptr;
  if (what) {
    text << "fluid particle id " << p_.id[i] << ": " << what << " is not finite at step " << steps_
         << " (t = " << time_ << " s); likely cause: a time step above the CFL limit";
    return text.str();
  }
  const double speed = p_.velocity[i].norm() / p_.porosity[i];
  if (speed > s_.max_speed) {
    text << "fluid particle id " << p_.id[i] << ": speed " << speed << " m/s at step " << steps_
         << " (t = " << time_ << " s), position " << to_string<D>(p_.position[i])
         << ", exceeds the bound " << s_.max_speed << " m/s (fluid.max_speed)"
         << "; likely cause: a particle squeezed against a wall or shot out of a splash by "
         << "the density relaxation (fluid.relaxation: " << s_.relaxation << ")";
    return text.str();
  }
  text << "fluid particle id " << p_.id[i] << " left the tank at step " << steps_
       << " (t = " << time_ << " s), position " << to_string<D>(p_.position[i]) << ", velocity "
       << to_string<D>(p_.velocity[i])
       << "; likely cause: a step too large for the wall layers to stop it";
  return text.str();
}

template <int D>
double IsphSolver<D>::flow_step(double max_speed) const {
  const double h = kernel_.h();
  double step = std::numeric_limits<double>::infinity();
  if (max_speed > 0.0) step = s_.cfl * h / max_speed;
  if (const double g = s_.gravity.norm(); g > 0.0) step = std::min(step, 0.25 * std::sqrt(h / g));
  return std::isfinite(step) ? step : 0.0;
}

template <int D>
double IsphSolver<D>::stable_dt() const {
  const double h = kernel_.h();
  double v_max = 0.0;
  for (std::size_t i = 0; i < p_.fluid_count; ++i)
    v_max = std::max(v_max, p_.velocity[i].norm() / p_.porosity[i]);
  for (const auto& w : walls_) v_max = std::max(v_max, w.velocity.norm());
  double dt = std::numeric_limits<double>::infinity();
  if (v_max > 0) dt = std::min(dt, s_.cfl * h / v_max);
  double nu_max = s_.viscous ? s_.viscosity : 0.0;
  for (double nu_t : eddy_viscosity_)
    nu_max = std::max(nu_max, (s_.viscous ? s_.viscosity : 0.0) + nu_t);
  double eps_min = 1.0;
  for (std::size_t i = 0; i < p_.fluid_count; ++i) eps_min = std::min(eps_min, p_.porosity[i]);
  if (nu_max > 0) dt = std::min(dt, 0.125 * h * h * eps_min / nu_max);
  const double g = s_.gravity.norm();
  if (g > 0) dt = std::min(dt, 0.25 * std::sqrt(h / g));
  if (interaction_) dt = std::min(dt, interaction_->stable_dt());
  if (!s_.corrected_gradient && g > 0) {
    // Eq. 14 sums p_i + p_j: on particle disorder its zero-order error 2 p grad C acts like a
    // spring of stiffness 2 p / (rho h^2), whose explicit step is stable below about h / sqrt(2
    // p / rho): a limit of deep water at fine resolution. With the hydrostatic p = rho g H of
    // the water's depth H (the largest pressure of a step swings with the step itself): the
    // momentum balance at dx = 0.75 mm blew up at CFL steps of 0.39 ms and runs at 0.36 ms.
    double top = -std::numeric_limits<double>::infinity(), bottom = -top;
    for (std::size_t i = 0; i < p_.fluid_count; ++i) {
      const double height = -s_.gravity.dot(p_.position[i]) / g;
      top = std::max(top, height);
      bottom = std::min(bottom, height);
    }
    if (top > bottom) dt = std::min(dt, 0.4 * h / std::sqrt(2.0 * g * (top - bottom)));
  }
  return dt;
}

template <int D>
void IsphSolver<D>::sort_fluid_by_cell() {
  // Particles near in space, near in memory: the pair loops and the PPE's matrix then read a
  // particle's neighbours from cache, where a flow that has mixed the lattice's order makes
  // every one of them wait on memory.
  const std::vector<Vec<D>> fluid(p_.position.begin(),
                                  p_.position.begin() + static_cast<long>(p_.fluid_count));
  grid_.build(fluid, kernel_.support());
  const std::vector<int>& order = grid_.cell_order();
  if (std::is_sorted(order.begin(), order.end())) return;
  reorder_fluid(order);
  ppe_.forget_preconditioner();  // its hierarchy numbers the rows of the old order
}

template <int D>
void IsphSolver<D>::reorder_fluid(const std::vector<int>& order) {
  p_.permute_fluid(order);
  p_.permute(eddy_viscosity_, order);  // the only per-particle state the solver keeps itself
}

template <int D>
void IsphSolver<D>::step(double dt) {
  if (steps_ % kSortInterval == 0) sort_fluid_by_cell();
  find_neighbours();
  auto t0 = Clock::now();
  if (porous()) terms_.time("porosity", [&] { update_porosity(); });
  update_density_and_surface();
  if (solids_present())
    terms_.time("solid_forces", [&] { update_exchange(); });
  else
    reaction_.clear();  // solids gone: no reaction left over from their last step
  predict(dt);
  seconds_.other += since(t0);
  solve_pressure(dt);
  t0 = Clock::now();
  correct(dt);
  sum_wall_forces();
  ++steps_;
  check_state();
  seconds_.other += since(t0);
}

namespace {

template <int D>
std::vector<double> flatten(const std::vector<Vec<D>>& values) {
  std::vector<double> out;
  out.reserve(values.size() * D);
  for (const auto& v : values) {
    for (int a = 0; a < D; ++a) out.push_back(v(a));
  }
  return out;
}

template <int D>
void unflatten(const std::vector<double>& flat, std::vector<Vec<D>>& values,
               const std::string& what, const std::string& path) {
  if (flat.size() != values.size() * D) {
    throw IsphError("checkpoint '" + path + "': dataset '" + what + "' has the wrong size");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (int a = 0; a < D; ++a) values[i](a) = flat[i * D + a];
  }
}

}  // namespace

template <int D>
void IsphSolver<D>::write_state(io::StateWriter& file) const {
  file.attribute("dimension", static_cast<std::int64_t>(D));
  file.attribute("time", time_);
  file.attribute("steps", static_cast<std::int64_t>(steps_));
  file.attribute("fluid_count", static_cast<std::int64_t>(p_.fluid_count));
  file.put("ids", p_.id);
  file.put("position", flatten<D>(p_.position), D);
  file.put("velocity", flatten<D>(p_.velocity), D);
  file.put("pressure", p_.pressure);
  file.put("mass", p_.mass);
  file.put("eddy_viscosity", eddy_viscosity_);
  // The next step's neighbour search sizes each kernel from the porosity of this one
  // (adaptive smoothing), so the porosity is state too.
  file.put("porosity", p_.porosity);
}

template <int D>
void IsphSolver<D>::read_state(const io::StateReader& file) {
  const std::vector<std::uint64_t> ids = file.u64s("ids");
  if (file.integer("dimension") != D ||
      static_cast<std::size_t>(file.integer("fluid_count")) != p_.fluid_count ||
      ids.size() != p_.size()) {
    throw IsphError("checkpoint '" + file.path() + "' holds other particles than the scene");
  }
  if (ids != p_.id) take_order_of(ids, file.path());
  time_ = file.number("time");
  steps_ = static_cast<std::uint64_t>(file.integer("steps"));
  unflatten<D>(file.doubles("position"), p_.position, "position", file.path());
  unflatten<D>(file.doubles("velocity"), p_.velocity, "velocity", file.path());
  p_.pressure = file.doubles("pressure");
  p_.mass = file.doubles("mass");
  eddy_viscosity_ = file.doubles("eddy_viscosity");
  if (p_.pressure.size() != p_.size() || p_.mass.size() != p_.size() ||
      eddy_viscosity_.size() != p_.size()) {
    throw IsphError("checkpoint '" + file.path() + "': pressure has the wrong size");
  }
  // Porosity and density follow from the positions; recompute them as a step would.
  std::vector<double> porosity;
  if (file.has("porosity")) {  // older checkpoints lack it
    porosity = file.doubles("porosity");
    if (porosity.size() != p_.size())
      throw IsphError("checkpoint '" + file.path() + "': porosity has the wrong size");
    p_.porosity = porosity;
  }
  const std::vector<double> mass = p_.mass;
  const std::vector<Vec<D>> velocity = p_.velocity;  // the conservative form rescales it
  find_neighbours();
  update_porosity();
  update_density_and_surface();
  // The state the interrupted run held after its step: its next neighbour search sizes the
  // kernels from these (adaptive smoothing), and boundary masses follow the porosity.
  if (!porosity.empty()) p_.porosity = std::move(porosity);
  p_.mass = mass;
  p_.velocity = velocity;
}

template <int D>
void IsphSolver<D>::take_order_of(const std::vector<std::uint64_t>& ids, const std::string& path) {
  // The run sorts its fluid by cell (sort_fluid_by_cell): a checkpoint holds the scene's fluid
  // in another order, and its boundary in the scene's.
  const auto refuse = [&] {
    throw IsphError("checkpoint '" + path + "' holds other particles than the scene");
  };
  std::unordered_map<std::uint64_t, int> index;
  for (std::size_t i = 0; i < p_.fluid_count; ++i) index.emplace(p_.id[i], static_cast<int>(i));
  std::vector<int> order(p_.fluid_count);
  std::vector<std::uint8_t> taken(p_.fluid_count, 0);
  for (std::size_t i = 0; i < p_.fluid_count; ++i) {
    const auto it = index.find(ids[i]);
    if (it == index.end() || taken[static_cast<std::size_t>(it->second)]) refuse();
    taken[static_cast<std::size_t>(it->second)] = 1;
    order[i] = it->second;
  }
  if (!std::equal(ids.begin() + static_cast<long>(p_.fluid_count), ids.end(),
                  p_.id.begin() + static_cast<long>(p_.fluid_count)))
    refuse();
  reorder_fluid(order);
}

template class IsphSolver<2>;
template class IsphSolver<3>;

}  // namespace cosim::isph
