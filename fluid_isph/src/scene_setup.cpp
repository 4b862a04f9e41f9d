#include "cosim/isph/scene_setup.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <random>
#include <sstream>

#include <unistd.h>

namespace cosim::isph {
namespace {

// Whole spacings dx along a length: a length within 1e-6 (relative) of a whole number of
// spacings is that number (0.1 / 0.01428571429 is 7, not 6.99999999).
long whole_spacings(double length, double dx) {
  const double cells = length / dx;
  const double nearest = std::round(cells);
  if (std::abs(cells - nearest) <= 1e-6 * std::max(1.0, nearest)) return static_cast<long>(nearest);
  return std::max(0L, static_cast<long>(std::floor(cells)));
}

// The coordinates along one axis: `layers` outside each end of [lo, hi], each end's aligned
// with that end, and lo + (k + 1/2) dx over the whole spacings inside.
std::vector<double> axis_points(double lo, double hi, double dx, int layers) {
  std::vector<double> points;
  for (int k = layers - 1; k >= 0; --k) points.push_back(lo - (k + 0.5) * dx);
  for (long k = 0; k < whole_spacings(hi - lo, dx); ++k) points.push_back(lo + (k + 0.5) * dx);
  for (int k = 0; k < layers; ++k) points.push_back(hi + (k + 0.5) * dx);
  return points;
}

// The points of the product of one coordinate list per axis.
template <int D>
std::vector<Vec<D>> product(const std::array<std::vector<double>, D>& axes) {
  std::size_t total = 1;
  for (const auto& a : axes) total *= a.size();
  std::vector<Vec<D>> points;
  points.reserve(total);
  for (std::size_t k = 0; k < total; ++k) {
    std::size_t rest = k;
    Vec<D> x;
    for (int a = 0; a < D; ++a) {
      const auto& axis = axes[static_cast<std::size_t>(a)];
      x(a) = axis[rest % axis.size()];
      rest /= axis.size();
    }
    points.push_back(x);
  }
  return points;
}

// Lattice points (lo + (k + 1/2) dx) over the whole spacings inside [lo, hi].
template <int D>
std::vector<Vec<D>> lattice(const Vec<D>& lo, const Vec<D>& hi, double dx) {
  std::array<std::vector<double>, D> axes;
  for (int a = 0; a < D; ++a) axes[static_cast<std::size_t>(a)] = axis_points(lo(a), hi(a), dx, 0);
  return product<D>(axes);
}

// The lattice points to keep so that the local fraction kept follows `keep`: Floyd-Steinberg
// error diffusion over the lattice (forward neighbours along each axis in 3D), which spreads
// the kept points evenly instead of in the clumps of a random choice.
template <int D>
std::vector<std::size_t> dithered(const std::vector<Vec<D>>& points,
                                  const std::vector<double>& keep, double dx) {
  std::map<std::array<long, D>, std::size_t> at;
  std::vector<std::array<long, D>> index(points.size());
  for (std::size_t c = 0; c < points.size(); ++c) {
    for (int a = 0; a < D; ++a) index[c][a] = std::lround(points[c](a) / dx - 0.5);
    at[index[c]] = c;
  }
  std::vector<double> want(keep);
  std::vector<std::size_t> kept;
  for (const auto& [cell, c] : at) {  // lexicographic: the last axis is the slowest
    const double value = want[c] >= 0.5 ? 1.0 : 0.0;
    if (value > 0) kept.push_back(c);
    const double error = want[c] - value;
    auto push = [&](std::array<long, D> to, double share) {
      const auto it = at.find(to);
      if (it != at.end()) want[it->second] += share * error;
    };
    if constexpr (D == 2) {  // key (x, y): x slowest
      push({cell[0], cell[1] + 1}, 7.0 / 16.0);
      push({cell[0] + 1, cell[1] - 1}, 3.0 / 16.0);
      push({cell[0] + 1, cell[1]}, 5.0 / 16.0);
      push({cell[0] + 1, cell[1] + 1}, 1.0 / 16.0);
    } else {
      push({cell[0], cell[1], cell[2] + 1}, 1.0 / 3.0);
      push({cell[0], cell[1] + 1, cell[2]}, 1.0 / 3.0);
      push({cell[0] + 1, cell[1], cell[2]}, 1.0 / 3.0);
    }
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

// The fraction of each candidate fluid point to keep: eps from the solids at t0 (Eqs. 21-22,
// the kernel normalized over its part inside the tank); 1 without solids.
template <int D>
std::vector<double> fraction_kept(const IsphSettings<D>& s, const Kernel<D>& kernel,
                                  const std::vector<Vec<D>>& candidates,
                                  const SolidSample<D>& solids) {
  std::vector<double> keep(candidates.size(), 1.0);
  if (!s.interaction || solids.size() == 0 || candidates.empty()) return keep;
  SolidInteraction<D> interaction(*s.interaction, kernel, s.density, s.viscosity, s.gravity,
                                  s.tank_lo, s.tank_hi);
  interaction.set_solids(solids);
  FluidParticles<D> points;
  for (std::size_t c = 0; c < candidates.size(); ++c)
    points.add(c, candidates[c], Vec<D>::Zero(), 0.0);
  points.fluid_count = points.size();
  const auto fraction = interaction.solid_fraction(points);
  for (std::size_t c = 0; c < candidates.size(); ++c)
    keep[c] = std::clamp(1.0 - fraction.value[c], s.interaction->porosity_min, 1.0);
  return keep;
}

}  // namespace

namespace {

// Refuses, before anything is allocated, a resolution whose particles would not fit in this
// machine's memory (a mistyped spacing would otherwise end in std::bad_alloc). The estimate counts
// the regions' lattices and a box of wall layers around the tank, at the bytes per particle of a
// step (neighbour lists and the pressure matrix dominate: about 30 neighbours in 2D, 100 in
// 3D).
template <int D>
void check_particle_budget(const scene::Scene& scene, const YAML::Node& fluid, const Vec<D>& lo,
                           const Vec<D>& hi, double dx, int layers) {
  double fluid_count = 0.0;
  for (const auto& region : fluid["regions"]) {
    const Vec<D> a = scene::as_vec<D>(region["min"]), b = scene::as_vec<D>(region["max"]);
    double n = 1.0;
    for (int k = 0; k < D; ++k) n *= std::max(0.0, (b(k) - a(k)) / dx) + 1.0;
    fluid_count += n;
  }
  double box = 1.0, inside = 1.0;
  for (int k = 0; k < D; ++k) {
    box *= (hi(k) - lo(k)) / dx + 1.0 + 2.0 * layers;
    inside *= (hi(k) - lo(k)) / dx + 1.0;
  }
  const double particles = fluid_count + (box - inside);
  const double bytes = particles * (D == 2 ? 2.5e3 : 1.0e4);
  const double memory =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  if (memory > 0.0 && bytes > 0.8 * memory) {
    std::ostringstream text;
    text << std::setprecision(3) << "at a spacing of " << dx << " m the scene needs about "
         << particles << " particles (" << fluid_count << " of water, " << box - inside
         << " in the walls), about " << bytes / 1073741824.0 << " GiB, more than 80 % of this "
         << "machine's " << memory / 1073741824.0 << " GiB; choose a coarser spacing";
    throw IsphError(scene.location(fluid["particle_spacing"], "fluid.particle_spacing") +
                    text.str());
  }
}

}  // namespace

template <int D>
IsphSolver<D> build_solver(const scene::Scene& scene, const SolidSample<D>& solids) {
  const YAML::Node fluid = scene.root()["fluid"];
  const YAML::Node tank = scene.root()["geometry"]["tank"];
  if (!tank) {
    throw IsphError(scene.path() +
                    ": key 'geometry.tank': the fluid needs a tank (its walls hold the fluid)");
  }
  IsphSettings<D> s;
  s.gravity = scene::as_vec<D>(scene.root()["gravity"]);
  s.density = fluid["density"].as<double>();
  s.viscosity = fluid["kinematic_viscosity"].as<double>();
  s.viscous = fluid["viscosity"].as<bool>() && s.viscosity > 0;
  if (const double cs = fluid["smagorinsky"].as<double>(); cs > 0) s.smagorinsky = cs;
  s.kernel = kernel_from_name(fluid["kernel"].as<std::string>());
  s.spacing = fluid["particle_spacing"].as<double>();
  if (!(s.spacing > 0)) {
    throw IsphError(scene.location(fluid["particle_spacing"], "fluid.particle_spacing") +
                    "must be greater than 0 m for the isph solver");
  }
  s.smoothing_ratio = fluid["smoothing_ratio"].as<double>();
  // Only porous media (zones or solids) thin the fluid: clear water keeps one h and its code.
  s.adaptive_smoothing = fluid["adaptive_smoothing"].as<bool>() &&
                         (fluid["porous_zones"].size() > 0 || fluid["interaction"]);
  s.relaxation = fluid["relaxation"].as<double>();
  s.relaxation_time = fluid["relaxation_time"].as<double>();
  s.free_surface_threshold = fluid["free_surface_threshold"].as<double>();
  s.cfl = fluid["cfl"].as<double>();
  s.shifting.coefficient = fluid["shifting"].as<double>();
  s.shifting.travelled = fluid["shifting_distance"].as<std::string>() == "travelled";
  s.porosity_smoothing = fluid["porosity_smoothing"].as<int>();
  s.corrected_gradient = fluid["pressure_gradient"].as<std::string>() == "corrected";
  s.extrapolated_wall_pressure = fluid["wall_pressure"].as<std::string>() == "extrapolated";
  s.half_layer_surface_pressure = fluid["surface_pressure"].as<std::string>() == "half_layer";
  const std::string solver = fluid["ppe"]["solver"].as<std::string>();
  if (solver != "auto") s.solver = ppe_solver_from_name(solver);
  s.solver_tolerance = fluid["ppe"]["tolerance"].as<double>();
  s.solver_max_iterations = fluid["ppe"]["max_iterations"].as<int>();
  s.solver_reuses_hierarchy = fluid["ppe"]["reuse_hierarchy"].as<bool>();
  s.resistance.alpha_c = fluid["resistance"]["alpha_c"].as<double>();
  s.resistance.beta_c = fluid["resistance"]["beta_c"].as<double>();
  const auto form = fluid["resistance"]["form"].as<std::string>();
  using Form = PorousResistance::Form;
  s.resistance.form = form == "varans"            ? Form::varans
                      : form == "volume_averaged" ? Form::volume_averaged
                                                  : Form::eq6;
  for (const auto& z : fluid["porous_zones"]) {
    s.porous_zones.push_back({scene::as_vec<D>(z["min"]), scene::as_vec<D>(z["max"]),
                              z["porosity"].as<double>(), z["d50"].as<double>()});
  }
  const Vec<D> lo = scene::as_vec<D>(tank["min"]), hi = scene::as_vec<D>(tank["max"]);
  const double dx = s.spacing;
  s.porous_face_width = fluid["porous_face_width"].as<double>() * dx;
  const ZonePorosity<D> zones(s.porous_zones, lo, hi, s.porous_face_width);
  if (zones.most_overlaps() > 8) {
    throw IsphError(scene.location(fluid["porous_zones"], "fluid.porous_zones") +
                    "a zone overlaps " + std::to_string(zones.most_overlaps()) +
                    " zones listed before it (at most 8: each point's porosity sums over every "
                    "combination of them); split the zones so that fewer overlap");
  }
  const int layers = fluid["boundary_layers"].as<int>();
  check_particle_budget<D>(scene, fluid, lo, hi, dx, layers);
  s.tank_lo = lo;
  s.tank_hi = hi;
  s.domain_lo = lo.array() - layers * dx;
  s.domain_hi = hi.array() + layers * dx;
  // Particle masses are scaled so that the density sum on a full lattice is exactly rho0: the
  // raw sum over a lattice overshoots by about 1 % (Wendland, h = 1.3 dx), which the
  // density-relaxation term would otherwise read as compression and push the fluid apart.
  const Kernel<D> kernel(s.kernel, s.smoothing_ratio * dx);
  double lattice_sum = 0.0;
  const long reach = static_cast<long>(std::ceil(kernel.support() / dx)) + 1;
  for (long k = 0; k < std::pow(2 * reach + 1, D); ++k) {
    long rest = k;
    Vec<D> r;
    for (int a = 0; a < D; ++a) {
      r(a) = static_cast<double>(rest % (2 * reach + 1) - reach) * dx;
      rest /= 2 * reach + 1;
    }
    lattice_sum += kernel.w(r.norm());
  }
  const double cell = std::pow(dx, D) / (lattice_sum * std::pow(dx, D));
  s.lattice_volume = cell;
  if (const YAML::Node in = fluid["interaction"]) {
    InteractionSettings interaction;
    if (const auto drag = in["drag"].as<std::string>(); drag != "none")
      interaction.drag = drag_law_from_name(drag);
    if (const auto b = in["buoyancy"].as<std::string>(); b != "none")
      interaction.buoyancy = buoyancy_from_name(b);
    interaction.momentum = momentum_exchange_from_name(in["momentum"].as<std::string>());
    if (interaction.momentum == MomentumExchange::Conservative) {
      // Each of these breaks the antisymmetric pairs or the weights the form rests on.
      const auto refuse = [&](const YAML::Node& node, const std::string& key,
                              const std::string& why) {
        throw IsphError(scene.location(node, key) + why +
                        "; fluid.interaction.momentum: conservative needs it left out (or "
                        "choose momentum: eq6)");
      };
      if (!s.porous_zones.empty())
        refuse(fluid["porous_zones"], "fluid.porous_zones",
               "a fixed porous zone's matrix takes a share of the pressure force that no "
               "solid's reaction carries");
      if (s.corrected_gradient && scene.names("fluid.pressure_gradient"))
        refuse(fluid["pressure_gradient"], "fluid.pressure_gradient",
               "the corrected gradient has no antisymmetric pairs, so the fluid's pressure "
               "force does not sum to the walls' share");
      s.corrected_gradient = false;  // Eq. 14: the pairs this form rests on
      if (s.resistance.form != PorousResistance::Form::eq6)
        refuse(fluid["resistance"]["form"], "fluid.resistance.form",
               "the resistance form sets the weights of Eq. 6 that the conservative form "
               "replaces");
    }
    interaction.porosity_min = in["porosity_min"].as<double>();
    interaction.slab_depth = in["slab_depth"].as<double>();
    interaction.coupling_width = in["coupling_width"].as<double>();
    interaction.smoothing_ratio = s.smoothing_ratio;
    interaction.initial_relaxation_iterations = in["initial_relaxation_iterations"].as<int>();
    interaction.initial_relaxation_tolerance = in["initial_relaxation_tolerance"].as<double>();
    interaction.alpha_c = s.resistance.alpha_c;
    interaction.beta_c = s.resistance.beta_c;
    s.interaction = interaction;
  }
  // Eq. 14's zero-order error on particle disorder (2 p grad C) has only the relaxation to
  // hold it: at alpha 0.2 still water under Eq. 14 blows up within 0.1 s, at 0.5 it stays. The
  // corrected gradient has no such error, and a weaker relaxation puts less energy into violent
  // flows (docs/fluid.md), so it keeps the schema's default.
  if (!s.corrected_gradient && !scene.names("fluid.relaxation")) s.relaxation = 0.5;
  auto zone_eps = [&](const Vec<D>& x) { return zones.at(x); };

  // The solid boxes inside the tank: the gate first (wall 0), then the fixed `boxes`; for the
  // boundary particles each is widened to `layers` particles where it is thinner.
  struct SolidBox {
    std::string name;
    Vec<D> lo, hi;  // widened
    bool widened = false;
  };
  std::vector<SolidBox> boxes;
  std::vector<BoxWall<D>> walls;
  auto add_box = [&](const YAML::Node& node, const std::string& name, const Vec<D>& velocity,
                     double start_time) {
    SolidBox box{name, scene::as_vec<D>(node["min"]), scene::as_vec<D>(node["max"])};
    for (int a = 0; a < D; ++a) {
      const double need = layers * dx;
      if (box.hi(a) - box.lo(a) < need) {
        box.widened = true;
        const double mid = 0.5 * (box.lo(a) + box.hi(a));
        box.lo(a) = mid - 0.5 * need;
        box.hi(a) = mid + 0.5 * need;
      }
    }
    boxes.push_back(box);
    walls.push_back(
        {scene::as_vec<D>(node["min"]), scene::as_vec<D>(node["max"]), velocity, start_time});
  };
  const YAML::Node geometry = scene.root()["geometry"];
  if (const YAML::Node g = geometry["gate"]) {
    add_box(g, "the gate", scene::as_vec<D>(g["velocity"]), g["start_time"].as<double>());
    s.gate = true;
  }
  for (std::size_t k = 0; k < geometry["boxes"].size(); ++k)
    add_box(geometry["boxes"][k], "geometry.boxes[" + std::to_string(k) + "]", Vec<D>::Zero(), 0.0);

  // Boundary particles first (their kernel share normalizes the porosity of Eq. 22), added to
  // the store after the fluid. Tank walls: `layers` layers outside each face, corners included;
  // the layer touching the tank (within one spacing of it) is wall, the rest dummy.
  struct BoundaryPoint {
    Vec<D> x;
    int wall;
    bool dummy;
  };
  std::vector<BoundaryPoint> boundary;
  // Each face's layers are aligned with that face, whether or not the tank is a whole number
  // of spacings long.
  std::array<std::vector<double>, D> tank_axes;
  for (int a = 0; a < D; ++a)
    tank_axes[static_cast<std::size_t>(a)] = axis_points(lo(a), hi(a), dx, layers);
  for (const auto& x : product<D>(tank_axes)) {
    const bool inside = (x.array() > lo.array()).all() && (x.array() < hi.array()).all();
    if (inside) continue;
    const bool wall = (x.array() > lo.array() - dx).all() && (x.array() < hi.array() + dx).all();
    boundary.push_back({x, -1, !wall});
  }
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    for (const auto& x : lattice<D>(boxes[b].lo, boxes[b].hi, dx)) {
      if ((x.array() > lo.array()).all() && (x.array() < hi.array()).all()) {
        // The outer shell of a box faces the fluid; its core is dummy.
        const bool core = (x.array() > boxes[b].lo.array() + dx).all() &&
                          (x.array() < boxes[b].hi.array() - dx).all();
        boundary.push_back({x, static_cast<int>(b), core});
      }
    }
  }

  std::vector<Vec<D>> candidates, candidate_velocity;
  for (std::size_t r = 0; r < fluid["regions"].size(); ++r) {
    const YAML::Node region = fluid["regions"][r];
    const std::string key = "fluid.regions[" + std::to_string(r) + "]";
    const Vec<D> rlo = scene::as_vec<D>(region["min"]), rhi = scene::as_vec<D>(region["max"]);
    if ((rlo.array() < lo.array() - 1e-12).any() || (rhi.array() > hi.array() + 1e-12).any()) {
      throw IsphError(scene.location(region, key) + "the fluid region reaches outside the tank");
    }
    // The lattice fills whole spacings. A region that is no whole number of them long is
    // filled short, from its end at a tank wall if only one end is at one (a gap along a wall
    // would read as a free surface inside the water), and the log says by how much.
    std::array<std::vector<double>, D> axes;
    for (int a = 0; a < D; ++a) {
      const long cells = whole_spacings(rhi(a) - rlo(a), dx);
      const double short_by = rhi(a) - rlo(a) - cells * dx;
      const bool from_high = std::abs(rhi(a) - hi(a)) < 1e-12 && std::abs(rlo(a) - lo(a)) > 1e-12;
      auto& axis = axes[static_cast<std::size_t>(a)];
      for (long k = 0; k < cells; ++k)
        axis.push_back(from_high ? rlo(a) + short_by + (k + 0.5) * dx : rlo(a) + (k + 0.5) * dx);
      if (cells * dx < rhi(a) - rlo(a) - 1e-6 * dx) {
        std::ostringstream text;
        text << "NOTE: " << scene.location(region, key) << "the region is "
             << (rhi(a) - rlo(a)) / dx << " particle spacings long along axis " << a
             << ": filled with " << cells << ", " << short_by * 1e3 << " mm short at its "
             << (from_high ? "min" : "max") << " end";
        s.setup_notes.push_back(text.str());
      }
    }
    const Vec<D> velocity = scene::as_vec<D>(region["velocity"]);
    const double jitter = region["jitter"].as<double>() * dx;
    std::mt19937_64 random(r + 1);  // a region's disorder is the same on every run
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (Vec<D> x : product<D>(axes)) {
      if (jitter > 0.0)
        for (int a = 0; a < D; ++a) x(a) += jitter * uniform(random);
      // A particle closer than dx/2 to a box overlaps it (to round-off: a region may end
      // exactly at the box's face).
      const double clearance = 0.5 * dx * (1.0 - 1e-6);
      for (const auto& box : boxes) {
        if (!((x.array() > box.lo.array() - clearance).all() &&
              (x.array() < box.hi.array() + clearance).all()))
          continue;
        std::ostringstream text;
        text << scene.location(region, key) << "the fluid region overlaps " << box.name << " at "
             << to_string<D>(x);
        if (box.widened)
          text << " (" << box.name << " is widened to " << layers << " particle layers, "
               << layers * dx * 1e3 << " mm, at dx = " << dx
               << " m: make it that thick or the spacing finer)";
        throw IsphError(text.str());
      }
      candidates.push_back(x);
      candidate_velocity.push_back(velocity);
    }
  }
  const std::vector<double> keep = fraction_kept<D>(s, kernel, candidates, solids);

  // Where solids take up room, the lattice is thinned to the fraction eps of its points by
  // error diffusion (the solver then relaxes the particles), so that every
  // fluid particle carries the mass of a full lattice cell of water (Eq. 25 with one m for
  // all): a particle that leaves a bed is an ordinary particle of the clear water, and one that
  // enters a bed takes its volume m / (eps rho) there.
  FluidParticles<D> p;
  std::uint64_t next_id = 0;
  for (std::size_t c : dithered<D>(candidates, keep, dx)) {
    const Vec<D>& x = candidates[c];
    // The solver's velocity is the superficial one, eps times the water's (Eq. 6).
    p.add(next_id++, x, zone_eps(x) * candidate_velocity[c],
          s.density * zone_eps(x) * cell);  // Eq. 25: m constant
  }
  if (p.size() == 0) {
    throw IsphError(scene.location(fluid, "fluid.regions") + "no fluid particle: add a region");
  }
  p.fluid_count = p.size();
  for (const auto& b : boundary) {
    const double eps = zones.at_boundary(b.x);
    p.add(next_id++, b.x, Vec<D>::Zero(), s.density * eps * cell, b.wall, b.dummy);
  }
  s.max_speed = fluid["max_speed"].as<double>();
  if (s.max_speed == 0.0) {
    double speed = std::sqrt(2.0 * s.gravity.norm() * (hi - lo).maxCoeff());
    for (const auto& v : candidate_velocity) speed = std::max(speed, v.norm());
    for (const auto& w : walls) speed = std::max(speed, w.velocity.norm());
    for (const auto& v : solids.velocity) speed = std::max(speed, v.norm());
    s.max_speed = speed > 0.0 ? 10.0 * speed : std::numeric_limits<double>::infinity();
  }
  if (solver == "auto") {
    // Above about 20k particles the multigrid's setup pays for itself: at 51k (the dam break
    // of bench/fluid_dam_break_50k) it steps five times faster than cg_ic over the first 0.01 s, at
    // the same tolerance (docs/performance.md).
    const bool large = p.fluid_count > 20000 && ppe_solver_available(PpeSolverType::CgAmg);
    s.solver = large ? PpeSolverType::CgAmg : PpeSolverType::CgIncompleteCholesky;
  }
  return IsphSolver<D>(std::move(s), std::move(p), std::move(walls));
}

template IsphSolver<2> build_solver<2>(const scene::Scene&, const SolidSample<2>&);
template IsphSolver<3> build_solver<3>(const scene::Scene&, const SolidSample<3>&);

}  // namespace cosim::isph
