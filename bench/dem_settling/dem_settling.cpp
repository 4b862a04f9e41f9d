// DEM throughput on the settling case shared with LIGGGHTS and LAMMPS (README.md here):
// 2.7 mm glass beads from a simple-cubic lattice at 1.1 d with random velocities, Hooke contacts
// k_n = 3333.36 N/m, k_t = 2/7 k_n, e = 0.5 (the peers' gamma_n), mu = 0.2, dt = 1e-5 s, gravity,
// six walls. Settles for --settle steps, then times --steps steps and prints particle-steps per
// second with the split between neighbour search, contacts and integration.
//   dem_settling --nx 25 --ny 25 --nz 16 [--dim 3] [--threads 2] [--csv out.csv]
#include <omp.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>

#include "cosim/dem/dem_solver.hpp"

using namespace cosim::dem;

// The elastic-gas energy check at full size: e = 1, no friction, no gravity, no
// rotation, the lattice beads flying with their random velocities; prints the largest relative
// change of total energy over `steps` steps at `steps_per_contact`. `trace`: every 1000 steps
// also the step, kinetic and elastic energy and the total's change (over the initial total)
// and the number of touching pairs.
template <int D>
int run_elastic(int nx, int ny, int nz, int steps, int threads, double steps_per_contact,
                bool trace) {
  omp_set_num_threads(threads);
  const double d = 2.7e-3, s = 1.5 * d;
  ParticleStore<D> p;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const int depth = D == 3 ? nz : 1;
  for (int k = 0; k < depth; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        Vec<D> x, v;
        x(0) = (i + 0.5) * s;
        x(1) = (j + 0.5) * s;
        if constexpr (D == 3) x(2) = (k + 0.5) * s;
        for (int a = 0; a < D; ++a) v(a) = u(random);
        p.add(p.size(), x, v, d, 2500);
      }
  WallSet<D> walls;
  Vec<D> hi;
  hi(0) = nx * s;
  hi(1) = ny * s;
  if constexpr (D == 3) hi(2) = nz * s;
  walls.add_tank(Vec<D>::Zero(), hi);
  DemSettings<D> settings;
  ContactLaw law;
  law.normal_stiffness = 1000.0;
  law.restitution = 1.0;
  settings.contact = law;
  settings.rotation = false;
  settings.steps_per_contact = steps_per_contact;
  DemSolver<D> solver(settings, std::move(p), walls);
  const double e0 = solver.energy().total();
  const double h = solver.stable_dt();
  double worst = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; k += 1000) {
    solver.advance(1000 * h, 1000);
    worst = std::max(worst, std::abs(solver.energy().total() - e0) / e0);
    if (trace) {
      const auto e = solver.energy();
      std::printf("%d %.6e %.6e %.6e %zu\n", k + 1000, e.kinetic / e0, e.elastic / e0,
                  (e.total() - e0) / e0, solver.contact_summary().particle_contacts);
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "elastic gas %dD, %zu beads, %d steps at %g steps per contact: largest relative energy "
      "change %.3e (%.1f s)\n",
      D, solver.particles().size(), steps, steps_per_contact, worst, wall);
  return 0;
}

template <int D>
int run(int nx, int ny, int nz, int settle, int steps, int threads, const std::string& csv) {
  omp_set_num_threads(threads);
  const double d = 2.7e-3, s = 1.1 * d;
  const int n_layers = D == 3 ? nz : ny;
  ParticleStore<D> p;
  std::mt19937_64 random(12345);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const int depth = D == 3 ? ny : 1;
  for (int k = 0; k < n_layers; ++k)
    for (int j = 0; j < depth; ++j)
      for (int i = 0; i < nx; ++i) {
        Vec<D> x, v;
        x(0) = (i + 0.5) * s;
        if constexpr (D == 3) {
          x(1) = (j + 0.5) * s;
          x(2) = (k + 0.5) * s;
        } else {
          x(1) = (k + 0.5) * s;
        }
        for (int a = 0; a < D; ++a) v(a) = u(random);
        p.add(p.size(), x, v, d, 2500);
      }
  WallSet<D> walls;
  Vec<D> hi;
  hi(0) = nx * s;
  if constexpr (D == 3) {
    hi(1) = ny * s;
    hi(2) = (nz + 4) * s;
  } else {
    hi(1) = (ny + 4) * s;
  }
  walls.add_tank(Vec<D>::Zero(), hi);
  DemSettings<D> settings;
  settings.gravity = Vec<D>::Zero();
  settings.gravity(D - 1) = -9.81;
  ContactLaw law;
  law.normal_stiffness = 3333.3637;
  law.restitution = 0.5;
  law.tangential_stiffness = 2.0 / 7.0 * law.normal_stiffness;
  law.friction = 0.2;
  settings.contact = law;
  // The peers run dt = 1e-5 s, 1.0005 times our default limit t_c / 20: allow it.
  settings.steps_per_contact = 19.9;
  DemSolver<D> solver(settings, std::move(p), walls);
  const double dt = 1e-5;
  const std::size_t n = solver.particles().size();
  std::printf("%dD, %zu beads, %d thread(s): settling %d steps ...\n", D, n, threads, settle);
  for (int k = 0; k < settle; k += 1000) solver.advance(1000 * dt, 1000);
  const auto before = solver.phase_seconds();
  const auto contacts = solver.contact_summary();
  const auto start = std::chrono::steady_clock::now();
  solver.advance(steps * dt, static_cast<unsigned>(steps));
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto after = solver.phase_seconds();
  const double rate = static_cast<double>(n) * steps / wall;
  const double nb = after.neighbours - before.neighbours, co = after.contacts - before.contacts,
               in = after.integration - before.integration;
  std::printf(
      "  %.3g particle-steps/s (%.2f contacts per bead); neighbours %.0f %%, contacts %.0f %%, "
      "integration %.0f %%\n",
      rate, 2.0 * contacts.particle_contacts / n, 100 * nb / wall, 100 * co / wall,
      100 * in / wall);
  if (!csv.empty()) {
    const bool fresh = !std::ifstream(csv).good();
    std::ofstream out(csv, std::ios::app);
    if (fresh)
      out << "dimension,particles,threads,steps,wall_s,particle_steps_per_s,neighbours_s,contacts_"
             "s,integration_s,contacts_per_bead\n";
    out << D << ',' << n << ',' << threads << ',' << steps << ',' << wall << ',' << rate << ','
        << nb << ',' << co << ',' << in << ',' << 2.0 * contacts.particle_contacts / n << '\n';
  }
  return 0;
}

int main(int argc, char** argv) {
  CLI::App app{"DEM settling benchmark (shared with LIGGGHTS/LAMMPS)"};
  int nx = 25, ny = 25, nz = 16, dim = 3, threads = 1, settle = 10000, steps = 2000;
  std::string csv;
  bool elastic = false;
  double steps_per_contact = 20;
  app.add_flag("--elastic", elastic, "elastic-gas energy check instead of the settling timing");
  app.add_option("--steps-per-contact", steps_per_contact, "with --elastic");
  bool trace = false;
  app.add_flag("--trace", trace, "with --elastic: print the energy every 1000 steps");
  app.add_option("--nx", nx);
  app.add_option("--ny", ny);
  app.add_option("--nz", nz);
  app.add_option("--dim", dim)->check(CLI::IsMember({2, 3}));
  app.add_option("--threads", threads);
  app.add_option("--settle", settle, "steps before timing");
  app.add_option("--steps", steps, "timed steps");
  app.add_option("--csv", csv, "append a result row to this CSV");
  CLI11_PARSE(app, argc, argv);
  if (elastic) {
    return dim == 2 ? run_elastic<2>(nx, ny, nz, steps, threads, steps_per_contact, trace)
                    : run_elastic<3>(nx, ny, nz, steps, threads, steps_per_contact, trace);
  }
  return dim == 2 ? run<2>(nx, ny, nz, settle, steps, threads, csv)
                  : run<3>(nx, ny, nz, settle, steps, threads, csv);
}
