// The angle of repose by the fixed-funnel method at full size (configs/validation/dem_pile*.yaml,
// 2D or 3D): pours until the beads are at rest, prints the heap's angle, flanks, apex and packing
// fraction, and appends them to a CSV.
//   dem_pile configs/validation/dem_pile_3d.yaml [--threads 2] [--csv bench/results/dem_pile.csv]
//            [--beads final_beads.csv]
#include <omp.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>

#include "../../tests/validation/dem/heap.hpp"
#include "cosim/common/scene_sections.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"

using namespace cosim;

// Pours, measures, and writes the beads' final positions and radii to `beads` (if named).
template <int D>
validation::Heap run(const scene::Scene& scene, const std::string& beads) {
  auto solver = dem::build_solver<D>(scene);
  const auto heap = validation::pour_heap<D>(scene, solver);
  if (!beads.empty()) {
    std::ofstream out(beads);
    const auto& p = solver.particles();
    out << (D == 2 ? "x,y,radius,fixed\n" : "x,y,z,radius,fixed\n");
    for (std::size_t k = 0; k < p.size(); ++k) {
      for (int a = 0; a < D; ++a) out << p.position[k](a) << ',';
      out << p.radius[k] << ',' << int(p.fixed[k]) << '\n';
    }
  }
  return heap;
}

int main(int argc, char** argv) {
  CLI::App app{"angle of repose by the fixed-funnel method"};
  std::string path, csv, beads;
  int threads = 2;
  app.add_option("scene", path, "a dem_pile scene")->required();
  app.add_option("--threads", threads, "OpenMP threads");
  app.add_option("--csv", csv, "append a row to this CSV");
  app.add_option("--beads", beads, "write the final bead positions to this CSV");
  CLI11_PARSE(app, argc, argv);
  omp_set_num_threads(threads);
  try {
    const auto scene = scene::Scene::load(
        path, scene::scene_schema(scene::unchecked_section("fluid"), dem::solid_section_schema()));
    const auto t0 = std::chrono::steady_clock::now();
    const int dim = scene.root()["dimension"].as<int>();
    const auto heap = dim == 2 ? run<2>(scene, beads) : run<3>(scene, beads);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: angle of repose %.1f degrees (flanks", path.c_str(), heap.angle());
    for (double f : heap.flanks) std::printf(" %.1f", f);
    std::printf(
        "), apex %.1f d, core packing fraction %.3f, spilled %zu / %zu, kinetic energy %.1e J at "
        "%.2f s; %.0f s wall on %d threads\n",
        heap.apex / heap.mean_diameter, heap.packing, heap.spilled_low, heap.spilled_high,
        heap.kinetic, heap.time, wall, threads);
    if (!csv.empty()) {
      std::ifstream exists(csv);
      const bool header = !exists.good();
      std::ofstream out(csv, std::ios::app);
      if (header)
        out << "scene,dimension,angle_deg,flank_min_deg,flank_max_deg,apex_d,packing,time_s,wall_"
               "s\n";
      double lo = 90.0, hi = 0.0;
      for (double f : heap.flanks) {
        lo = std::min(lo, f);
        hi = std::max(hi, f);
      }
      out << path << ',' << dim << ',' << heap.angle() << ',' << lo << ',' << hi << ','
          << heap.apex / heap.mean_diameter << ',' << heap.packing << ',' << heap.time << ','
          << wall << '\n';
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_pile: %s\n", e.what());
    return 1;
  }
  return 0;
}
