#include "cosim/dem/scene_setup.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <unordered_map>

#include <unistd.h>

namespace cosim::dem {
namespace {

// Refuses, before anything is allocated, a fill whose beads would not fit in this machine's
// memory (a lattice of micrometre beads would otherwise outlast the Init timeout). About 1 kB per
// bead: its state, its cell and a dozen contacts with their history.
void check_bead_budget(const scene::Scene& scene, const YAML::Node& node, const std::string& key,
                       double beads) {
  const double bytes = beads * 1.0e3;
  const double memory =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  if (memory > 0.0 && bytes > 0.8 * memory) {
    std::ostringstream text;
    text << std::setprecision(3) << "the region asks for about " << beads << " beads, about "
         << bytes / 1073741824.0 << " GiB, more than 80 % of this machine's "
         << memory / 1073741824.0 << " GiB; choose larger beads or a smaller region";
    throw DemError(scene.location(node, key) + text.str());
  }
}

// Random sequential addition: candidates uniformly in the region, kept when they overlap no
// particle placed before. Gives a loose random packing (up to ~0.3-0.4 volume fraction).
template <int D>
void fill_random(const scene::Scene& scene, const YAML::Node& region, const std::string& key,
                 ParticleStore<D>& p, std::uint64_t& next_id) {
  const Vec<D> lo = scene::as_vec<D>(region["min"]), hi = scene::as_vec<D>(region["max"]);
  const double d_min = region["diameter"].as<double>();
  const double d_max = std::max(d_min, region["diameter_max"].as<double>());
  const std::size_t count = region["count"].as<std::size_t>();
  check_bead_budget(scene, region["count"], key + ".count", static_cast<double>(count));
  const Vec<D> v = scene::as_vec<D>(region["velocity"]);
  const double rho = region["density"].as<double>();
  std::mt19937_64 random(region["seed"].as<std::uint64_t>());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t first = p.size();
  const std::size_t attempts_allowed = 200 * count + 1000;
  // Placed particles by cell of side d_max, so a candidate is checked against its neighbours.
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  auto cell_key = [&](const Eigen::Array<std::int64_t, D, 1>& c) {
    std::int64_t key = 0;
    for (int a = 0; a < D; ++a) key = key * 2097152 + (c(a) + 1048576);
    return key;
  };
  auto cell_of = [&](const Vec<D>& x) {
    Eigen::Array<std::int64_t, D, 1> c;
    for (int a = 0; a < D; ++a)
      c(a) = static_cast<std::int64_t>(std::floor((x(a) - lo(a)) / d_max));
    return c;
  };
  std::size_t attempts = 0;
  while (p.size() - first < count) {
    if (++attempts > attempts_allowed) {
      throw DemError(scene.location(region, key) + "placed only " +
                     std::to_string(p.size() - first) + " of " + std::to_string(count) +
                     " particles without overlap after " + std::to_string(attempts_allowed) +
                     " attempts; enlarge the region or lower count");
    }
    const double d = d_min + (d_max - d_min) * unit(random);
    const double r = 0.5 * d;
    Vec<D> x;
    for (int a = 0; a < D; ++a) x(a) = lo(a) + r + (hi(a) - lo(a) - d) * unit(random);
    bool free = true;
    const auto c = cell_of(x);
    const int span = D == 2 ? 9 : 27;
    for (int k = 0; k < span && free; ++k) {
      Eigen::Array<std::int64_t, D, 1> n = c;
      int rest = k;
      for (int a = 0; a < D; ++a, rest /= 3) n(a) += rest % 3 - 1;
      const auto it = cells.find(cell_key(n));
      if (it == cells.end()) continue;
      for (std::size_t j : it->second) {
        if ((x - p.position[j]).norm() < r + p.radius[j]) {
          free = false;
          break;
        }
      }
    }
    if (free) {
      cells[cell_key(c)].push_back(p.size());
      p.add(next_id++, x, v, d, rho);
    }
  }
}

template <int D>
void fill_lattice(const scene::Scene& scene, const YAML::Node& region, const std::string& key,
                  ParticleStore<D>& p, std::uint64_t& next_id) {
  const Vec<D> lo = scene::as_vec<D>(region["min"]), hi = scene::as_vec<D>(region["max"]);
  const double d_min = region["diameter"].as<double>();
  const double d_max = std::max(d_min, region["diameter_max"].as<double>());
  const double pitch = region["spacing"].as<double>() * d_max;
  const Vec<D> v = scene::as_vec<D>(region["velocity"]);
  const double rho = region["density"].as<double>();
  std::mt19937_64 random(region["seed"].as<std::uint64_t>());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double beads = 1.0;
  for (int a = 0; a < D; ++a) {
    beads *= std::max(0.0, std::floor((hi(a) - lo(a) - d_max) / pitch + 1e-9) + 1.0);
  }
  check_bead_budget(scene, region, key, beads);
  Eigen::Array<long, D, 1> cells;
  for (int a = 0; a < D; ++a) {
    cells(a) = static_cast<long>(std::floor((hi(a) - lo(a) - d_max) / pitch + 1e-9)) + 1;
    if (hi(a) - lo(a) < d_max) cells(a) = 0;
  }
  if ((cells <= 0).any()) {
    throw DemError(scene.location(region, key) +
                   "the region is smaller than one particle diameter");
  }
  const long total = cells.prod();
  for (long k = 0; k < total; ++k) {
    long rest = k;
    Vec<D> x;
    for (int a = 0; a < D; ++a) {
      x(a) = lo(a) + 0.5 * d_max + static_cast<double>(rest % cells(a)) * pitch;
      rest /= cells(a);
    }
    const double d = d_max > d_min ? d_min + (d_max - d_min) * unit(random) : d_min;
    p.add(next_id++, x, v, d, rho);
  }
}

// Random U(-j, j) added to each velocity component of particles [first, end).
template <int D>
void jitter_velocities(const YAML::Node& region, ParticleStore<D>& p, std::size_t first) {
  const double j = region["velocity_jitter"].as<double>();
  if (j <= 0) return;
  std::mt19937_64 random(region["seed"].as<std::uint64_t>() + 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> u(-j, j);
  for (std::size_t i = first; i < p.size(); ++i) {
    for (int a = 0; a < D; ++a) p.velocity[i](a) += u(random);
  }
}

// Where in the scene the particles [previous end, end) come from, for messages.
struct Origin {
  std::size_t end;
  YAML::Node node;
  std::string key;
};

std::string origin_of(const scene::Scene& scene, const std::vector<Origin>& origins,
                      std::size_t index) {
  for (const auto& o : origins) {
    if (index < o.end) return scene.location(o.node, o.key);
  }
  return scene.path() + ": ";
}

template <int D>
void check_initial_state(const scene::Scene& scene, const DemSolver<D>& solver, double fraction,
                         const std::vector<Origin>& origins) {
  const auto& p = solver.particles();
  struct Pair {
    double ratio;
    std::uint64_t a, b;
    std::size_t second;  // the index of b, whose place in the scene the message names
  };
  std::vector<Pair> bad;
  CellGrid<D> grid;
  double max_r = 0;
  for (double r : p.radius) max_r = std::max(max_r, r);
  grid.build(p.position, 2.0 * max_r);
  for (std::size_t i = 0; i < p.size(); ++i) {
    grid.for_each_near(p.position[i], [&](int j) {
      if (static_cast<std::size_t>(j) <= i) return;
      const double overlap = p.radius[i] + p.radius[j] - (p.position[i] - p.position[j]).norm();
      const double ratio = overlap / (2.0 * std::min(p.radius[i], p.radius[j]));
      if (ratio > fraction) {
        bad.push_back({ratio, p.id[i], p.id[j], static_cast<std::size_t>(j)});
      }
    });
  }
  if (!bad.empty()) {
    std::sort(bad.begin(), bad.end(),
              [](const Pair& x, const Pair& y) { return x.ratio > y.ratio; });
    std::ostringstream text;
    text << origin_of(scene, origins, bad.front().second) << bad.size()
         << " particle pair(s) overlap by more than max_initial_overlap = " << fraction
         << " of the smaller diameter; worst:";
    for (std::size_t k = 0; k < std::min<std::size_t>(5, bad.size()); ++k) {
      text << "\n  ids " << bad[k].a << " and " << bad[k].b << ": " << bad[k].ratio;
    }
    throw DemError(text.str());
  }
  if (!scene.root()["solid"]["contact"]) return;  // no contacts: walls do not act
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const auto& plane : solver.walls().planes) {
      const double distance = (p.position[i] - plane.point).dot(plane.normal);
      if (distance < p.radius[i] * (1.0 - 2.0 * fraction)) {
        throw DemError(origin_of(scene, origins, i) + "particle id " + std::to_string(p.id[i]) +
                       " at " + to_string<D>(p.position[i]) + " is outside or inside wall '" +
                       plane.name + "' (centre " + std::to_string(distance) +
                       " m from it, radius " + std::to_string(p.radius[i]) + " m)");
      }
    }
    WallContact<D> c;
    for (const auto& box : solver.walls().boxes) {
      const Vec<D> inside = p.position[i].cwiseMax(box.lo).cwiseMin(box.hi);
      if (inside == p.position[i] || (box.touch(p.position[i], p.radius[i], 0.0, c) &&
                                      c.overlap > 2.0 * fraction * p.radius[i])) {
        throw DemError(origin_of(scene, origins, i) + "particle id " + std::to_string(p.id[i]) +
                       " at " + to_string<D>(p.position[i]) + " overlaps wall '" + box.name + "'");
      }
    }
  }
}

}  // namespace

template <int D>
WallSet<D> walls_from_scene(const scene::Scene& scene) {
  WallSet<D> walls;
  const YAML::Node geometry = scene.root()["geometry"];
  if (!geometry) return walls;
  if (const YAML::Node tank = geometry["tank"]) {
    walls.add_tank(scene::as_vec<D>(tank["min"]), scene::as_vec<D>(tank["max"]));
  }
  int k = 0;
  for (const auto& plane : geometry["planes"]) {
    const Vec<D> n = scene::as_vec<D>(plane["normal"]);
    walls.planes.push_back(
        {"planes[" + std::to_string(k++) + "]", scene::as_vec<D>(plane["point"]), n.normalized()});
  }
  if (const YAML::Node gate = geometry["gate"]) {
    walls.boxes.push_back({"gate", scene::as_vec<D>(gate["min"]), scene::as_vec<D>(gate["max"]),
                           scene::as_vec<D>(gate["velocity"]), gate["start_time"].as<double>()});
  }
  k = 0;
  for (const auto& box : geometry["boxes"]) {
    walls.boxes.push_back({"boxes[" + std::to_string(k++) + "]", scene::as_vec<D>(box["min"]),
                           scene::as_vec<D>(box["max"]), Vec<D>::Zero(), 0.0});
  }
  return walls;
}

template <int D>
DemSolver<D> build_solver(const scene::Scene& scene) {
  const YAML::Node solid = scene.root()["solid"];
  DemSettings<D> settings;
  settings.gravity = scene::as_vec<D>(scene.root()["gravity"]);
  if (const YAML::Node c = solid["contact"]) {
    ContactLaw law;
    law.normal_stiffness = c["stiffness"].as<double>();
    law.restitution = c["restitution"].as<double>();
    law.tangential_stiffness = c["tangential_stiffness_ratio"].as<double>() * law.normal_stiffness;
    law.friction = c["friction"].as<double>();
    law.rolling_friction = c["rolling_friction"].as<double>();
    settings.contact = law;
  }
  settings.rotation = solid["rotation"].as<bool>();
  settings.integrator = solid["integrator"].as<std::string>() == "symplectic_euler"
                            ? Integrator::SymplecticEuler
                            : Integrator::VelocityVerlet;
  settings.steps_per_contact = solid["steps_per_contact"].as<double>();
  if (const YAML::Node b = solid["buoyancy"]) {
    settings.buoyancy =
        StillWaterBuoyancy{b["fluid_density"].as<double>(), b["surface_height"].as<double>()};
  }

  ParticleStore<D> particles;
  std::uint64_t next_id = 0;
  std::vector<Origin> origins;
  for (std::size_t k = 0; k < solid["particles"].size(); ++k) {
    const YAML::Node item = solid["particles"][k];
    const auto id = item["id"].as<std::uint64_t>();
    particles.add(id, scene::as_vec<D>(item["position"]), scene::as_vec<D>(item["velocity"]),
                  item["diameter"].as<double>(), item["density"].as<double>());
    next_id = std::max(next_id, id + 1);
    origins.push_back({particles.size(), item["position"],
                       "solid.particles[" + std::to_string(k) + "].position"});
  }
  for (std::size_t k = 0; k < solid["fill"].size(); ++k) {
    const YAML::Node region = solid["fill"][k];
    const std::string key = "solid.fill[" + std::to_string(k) + "]";
    const std::size_t first = particles.size();
    if (region["arrangement"].as<std::string>() == "random") {
      fill_random<D>(scene, region, key, particles, next_id);
    } else {
      fill_lattice<D>(scene, region, key, particles, next_id);
    }
    origins.push_back({particles.size(), region, key});
    if (region["fixed"].as<bool>()) {
      // Kinematic: every particle of the region keeps the region's velocity (zero: glued).
      if (region["velocity_jitter"].as<double>() > 0.0) {
        throw DemError(scene.location(region, key) +
                       "fixed particles move together at the region's velocity: remove "
                       "velocity_jitter");
      }
      for (std::size_t i = first; i < particles.size(); ++i) particles.fixed[i] = 1;
    } else {
      jitter_velocities<D>(region, particles, first);
    }
  }
  DemSolver<D> solver(std::move(settings), std::move(particles), walls_from_scene<D>(scene));
  check_initial_state<D>(scene, solver, solid["max_initial_overlap"].as<double>(), origins);
  return solver;
}

template DemSolver<2> build_solver<2>(const scene::Scene&);
template DemSolver<3> build_solver<3>(const scene::Scene&);
template WallSet<2> walls_from_scene<2>(const scene::Scene&);
template WallSet<3> walls_from_scene<3>(const scene::Scene&);

}  // namespace cosim::dem
