#include "cosim/isph/probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace cosim::isph {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <int D>
Vec<D> vec_of(const std::vector<double>& v) {
  Vec<D> out;
  for (int a = 0; a < D; ++a) out(a) = v[static_cast<std::size_t>(a)];
  return out;
}

// The volume a particle stands for: a fluid particle's m / <rho_bar> (its share of any solids
// included), a boundary particle's rest volume.
template <int D>
double volume(const FluidParticles<D>& p, std::size_t j, double rest_density) {
  if (p.is_fluid(j) && p.density[j] > 0.0) return p.mass[j] / p.density[j];
  return p.mass[j] / rest_density;
}

// Kernel sums at a point: the fluid's fill, and the Shepard averages of the pressure (fluid and
// walls, whose pressure is the wall treatment's) and of the interstitial velocity (fluid).
template <int D>
struct PointSums {
  double fluid_fill = 0.0;
  double all_weight = 0.0;
  double pressure = 0.0;
  Vec<D> velocity = Vec<D>::Zero();
};

template <int D>
PointSums<D> sums_at(const IsphSolver<D>& solver, const Vec<D>& x) {
  const auto& p = solver.particles();
  const auto& kernel = solver.kernel();
  const double support2 = kernel.support() * kernel.support();
  const double rho0 = solver.settings().density;
  PointSums<D> s;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double r2 = (p.position[j] - x).squaredNorm();
    if (r2 >= support2) continue;
    const double vw = volume(p, j, rho0) * kernel.w(std::sqrt(r2));
    s.all_weight += vw;
    s.pressure += vw * p.pressure[j];
    if (p.is_fluid(j)) {
      s.fluid_fill += vw;
      s.velocity += vw * p.velocity[j] / p.porosity[j];
    }
  }
  return s;
}

// The pressure at a point: NaN where fluid fills less than a quarter of its kernel.
template <int D>
double pressure_at(const IsphSolver<D>& solver, const Vec<D>& x) {
  const PointSums<D> s = sums_at(solver, x);
  return s.fluid_fill < 0.25 ? kNaN : s.pressure / s.all_weight;
}

// The mean pressure over a sensor `diameter` wide on a wall face (a segment in 2D, a disc in
// 3D) centred at x, with the face's normal n: the pressure at points a quarter spacing apart
// over it, a point the water does not reach counting as the air's 0; NaN where none is wet.
template <int D>
double sensor_pressure(const IsphSolver<D>& solver, const Vec<D>& x, const Vec<D>& n,
                       double diameter) {
  const double radius = 0.5 * diameter;
  const int half =
      std::max(2, static_cast<int>(std::ceil(radius / (0.25 * solver.settings().spacing))));
  const double step = radius / half;
  Vec<D> t1 = Vec<D>::Zero(), t2 = Vec<D>::Zero();  // tangents of the face
  if constexpr (D == 2) {
    t1 << -n(1), n(0);
  } else {
    t1 = (std::abs(n(0)) < 0.9 ? Vec<D>::UnitX() : Vec<D>::UnitY()).cross(n).normalized();
    t2 = n.cross(t1);
  }
  double sum = 0.0;
  int points = 0, wet = 0;
  for (int u = -half; u <= half; ++u) {
    for (int v = (D == 3 ? -half : 0); v <= (D == 3 ? half : 0); ++v) {
      if (u * u + v * v > half * half) continue;  // inside the disc
      const double p = pressure_at(solver, Vec<D>(x + u * step * t1 + v * step * t2));
      ++points;
      if (std::isnan(p)) continue;
      sum += p;
      ++wet;
    }
  }
  return wet == 0 ? kNaN : sum / points;
}

// The free surface's height above the foot on the line up from it: the first point, going up
// in quarter spacings, where the kernel is less than half filled by fluid and walls (a wall
// counts as filled, so that a foot on the floor starts inside), interpolated linearly between
// the samples around the crossing. 0 where the foot itself is not half filled.
template <int D>
double water_level(const IsphSolver<D>& solver, const Vec<D>& foot, const Vec<D>& up) {
  const auto& p = solver.particles();
  const auto& kernel = solver.kernel();
  const double support = kernel.support();
  const double rho0 = solver.settings().density;
  // The particles within the kernel's reach of the line, sorted by their height along it, so
  // that each point of the line sums only those within its kernel's height.
  struct Near {
    double height, off_line2, volume;
  };
  std::vector<Near> near;
  double top = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const Vec<D> d = p.position[j] - foot;
    const double height = d.dot(up);
    const double lateral2 = (d - height * up).squaredNorm();
    if (lateral2 >= support * support || height < -support) continue;
    near.push_back({height, lateral2, volume(p, j, rho0)});
    if (p.is_fluid(j)) top = std::max(top, height);
  }
  std::stable_sort(near.begin(), near.end(),
                   [](const Near& a, const Near& b) { return a.height < b.height; });
  auto fill = [&](double s) {
    auto k = std::lower_bound(near.begin(), near.end(), s - support,
                              [](const Near& n, double h) { return n.height < h; });
    double sum = 0.0;
    for (; k != near.end() && k->height < s + support; ++k) {
      const double dh = k->height - s;
      const double r2 = dh * dh + k->off_line2;
      if (r2 < support * support) sum += k->volume * kernel.w(std::sqrt(r2));
    }
    return sum;
  };
  const double ds = 0.25 * solver.settings().spacing;
  double below = fill(0.0);
  if (!(below >= 0.5)) return 0.0;
  for (double s = ds; s <= top + support; s += ds) {
    const double here = fill(s);
    if (here < 0.5) return s - ds + ds * (below - 0.5) / (below - here);
    below = here;
  }
  return top + support;
}

// The furthest leading edge (centre plus half a spacing along the direction) of a fluid
// particle with at least two others within two spacings: the front of the flow, not of the
// drops thrown ahead of it. Looks at the particles within a band behind the furthest one,
// widening it until such a particle is found.
template <int D>
double fluid_front(const IsphSolver<D>& solver, const Vec<D>& direction) {
  const auto& p = solver.particles();
  const std::size_t n = p.fluid_count;
  if (n == 0) return kNaN;
  const double dx = solver.settings().spacing;
  const double reach = 2.0 * dx;
  std::vector<double> along(n);
  double furthest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    along[i] = p.position[i].dot(direction);
    furthest = std::max(furthest, along[i]);
  }
  for (double band = 8.0 * dx;; band *= 2.0) {
    std::vector<std::size_t> inside;  // the band and the reach behind it
    for (std::size_t i = 0; i < n; ++i)
      if (along[i] >= furthest - band - reach) inside.push_back(i);
    std::vector<std::size_t> candidates;
    for (std::size_t i : inside)
      if (along[i] >= furthest - band) candidates.push_back(i);
    std::sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
      return along[a] > along[b] || (along[a] == along[b] && a < b);
    });
    for (std::size_t i : candidates) {
      int close = 0;
      for (std::size_t j : inside) {
        if (j != i && (p.position[j] - p.position[i]).squaredNorm() < reach * reach) ++close;
        if (close >= 2) return along[i] + 0.5 * dx;
      }
    }
    if (inside.size() == n) return kNaN;  // no particle has two others near it
  }
}

// The solver's name for a wall a force probe names one by one; none for the gate and all walls.
std::optional<WallTarget> wall_of(const probes::Probe& probe, bool gate) {
  const probes::ForceTarget target = probes::force_target(probe.target);
  switch (target.kind) {
    case probes::ForceTarget::Kind::TankFace:
      return WallTarget{WallTarget::Kind::TankFace, 2 * target.axis + (target.max ? 1 : 0)};
    case probes::ForceTarget::Kind::Box:
      return WallTarget{WallTarget::Kind::Box, target.box + (gate ? 1 : 0)};
    default:
      return std::nullopt;
  }
}

// The force on the wall the probe names, over the last step.
template <int D>
Vec<D> force_on(const IsphSolver<D>& solver, const probes::Probe& probe) {
  const auto wall = wall_of(probe, solver.settings().gate);
  if (!wall) {
    const IsphStepStats& stats = solver.last_stats();
    const bool gate = probes::force_target(probe.target).kind == probes::ForceTarget::Kind::Gate;
    const auto& f = gate ? stats.moving_wall_force : stats.wall_force;
    Vec<D> out;
    for (int a = 0; a < D; ++a) out(a) = f[static_cast<std::size_t>(a)];
    return out;
  }
  const auto& tracked = solver.tracked_walls();
  const auto at = std::find(tracked.begin(), tracked.end(), *wall);
  if (at == tracked.end())
    throw std::invalid_argument("the force on " + probe.target + " is not tracked");
  return solver.tracked_wall_forces()[static_cast<std::size_t>(at - tracked.begin())];
}

}  // namespace

template <int D>
void track_probed_walls(IsphSolver<D>& solver, const std::vector<probes::Probe>& probes) {
  std::vector<WallTarget> walls;
  for (const auto& probe : probes) {
    if (probe.kind != probes::Kind::Force) continue;
    const auto wall = wall_of(probe, solver.settings().gate);
    if (wall && std::find(walls.begin(), walls.end(), *wall) == walls.end()) walls.push_back(*wall);
  }
  if (!walls.empty()) solver.track_forces_on(std::move(walls));
}

template <int D>
std::vector<double> measure_probe(const IsphSolver<D>& solver, const probes::Probe& probe) {
  using probes::Kind;
  switch (probe.kind) {
    case Kind::WaterLevel:
      return {water_level(solver, vec_of<D>(probe.position), vec_of<D>(probe.direction))};
    case Kind::Pressure:
      if (probe.diameter > 0.0) {
        return {sensor_pressure(solver, vec_of<D>(probe.position), vec_of<D>(probe.direction),
                                probe.diameter)};
      }
      return {pressure_at(solver, vec_of<D>(probe.position))};
    case Kind::Velocity: {
      const PointSums<D> s = sums_at(solver, vec_of<D>(probe.position));
      std::vector<double> v(D, kNaN);
      if (s.fluid_fill >= 0.25)
        for (int a = 0; a < D; ++a) v[static_cast<std::size_t>(a)] = s.velocity(a) / s.fluid_fill;
      return v;
    }
    case Kind::Force: {
      std::vector<double> out(D, kNaN);
      if (solver.steps() == 0) return out;
      const Vec<D> f = force_on(solver, probe);
      for (int a = 0; a < D; ++a) out[static_cast<std::size_t>(a)] = f(a);
      return out;
    }
    case Kind::Front:
      return {fluid_front(solver, vec_of<D>(probe.direction))};
    case Kind::BedHeight:
      break;
  }
  throw std::invalid_argument("the fluid does not measure " + probes::kind_name(probe.kind) +
                              " probes");
}

template std::vector<double> measure_probe<2>(const IsphSolver<2>&, const probes::Probe&);
template std::vector<double> measure_probe<3>(const IsphSolver<3>&, const probes::Probe&);
template void track_probed_walls<2>(IsphSolver<2>&, const std::vector<probes::Probe>&);
template void track_probed_walls<3>(IsphSolver<3>&, const std::vector<probes::Probe>&);

}  // namespace cosim::isph
