// Hard case: the default scene (configs/glass_bead_column_dry.yaml): a column of glass beads
// behind a gate that starts at 0.68 m/s from rest, with the DEM step at its stability limit
// (t_c / 20). Every 10 ms: no bead outside the tank, overlaps below 5 % of a diameter, and the
// mechanical energy (kinetic, rotational, gravity, springs) never above its initial value by
// more than 1 % of the potential energy released (the gate's friction is the only other source).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../validation/config_scene.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"

using namespace cosim::dem;

namespace {

void gate_release_stays_bounded(const char* name, const cosim::validation::SceneEdits& edits = {}) {
  const std::string path = std::string(COSIM_SOURCE_DIR) + "/configs/glass_bead_column_dry.yaml";
  const auto scene = cosim::validation::load_edited(
      path,
      cosim::scene::scene_schema(cosim::scene::unchecked_section("fluid"), solid_section_schema()),
      edits);
  auto solver = build_solver<2>(scene);
  const double e0 = solver.energy().total();
  double lowest_potential = solver.energy().potential, worst_excess = 0.0, worst_overlap = 0.0;
  const double h = solver.stable_dt();
  const auto substeps = static_cast<unsigned>(std::ceil(0.01 / h));
  const auto& p = solver.particles();
  while (solver.time() < 0.6 - 1e-9) {
    solver.advance(0.01, substeps);
    const auto e = solver.energy();
    lowest_potential = std::min(lowest_potential, e.potential);
    worst_excess =
        std::max(worst_excess, (e.total() - e0) / std::max(e0 - lowest_potential, 1e-12));
    worst_overlap = std::max(worst_overlap, solver.contact_summary().max_overlap_ratio);
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_TRUE(p.position[i](0) > 0 && p.position[i](0) < 0.3 && p.position[i](1) > 0 &&
                  p.position[i](1) < 0.2)
          << name << ": bead id " << p.id[i] << " left the tank at t = " << solver.time();
    }
  }
  double x_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) x_max = std::max(x_max, p.position[i](0));
  std::printf(
      "%s: front at x = %.3f m, largest overlap %.4f d, largest energy excess %.4f of the "
      "released potential energy\n",
      name, x_max, worst_overlap, worst_excess);
  EXPECT_GT(x_max, 0.065) << "no bead passed the gate: the case tests nothing";
  EXPECT_LT(worst_overlap, 0.05);
  EXPECT_LT(worst_excess, 0.01);
}

}  // namespace

TEST(BeadColumn, GateReleaseStaysBounded) {
  gate_release_stays_bounded("bead column");
}

// Stiff contacts with the step nearer its limit: the spring 100 times stiffer (the contact time
// 10 times shorter) and 10 steps per contact time instead of 20 (velocity Verlet of an undamped
// spring is unstable above 0.64 t_c); the same bounds.
TEST(BeadColumn, StiffContactsWithFewerStepsPerContact) {
  gate_release_stays_bounded(
      "bead column, k = 1e5 N/m, t_c / 10",
      {{"contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}",
        "contact: {stiffness: 1.0e5, restitution: 0.5, friction: 0.2}\n  steps_per_contact: 10"}});
}
