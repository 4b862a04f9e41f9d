// The fluid keeps its particles sorted by cell, so a checkpoint holds them in another order
// than the scene lists them: a solver built from the scene takes the checkpoint's order by id
// and goes on as the one that wrote it, and refuses a checkpoint whose ids are not the scene's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/common/hdf5_io.hpp"
#include "solver_from_text.hpp"

using namespace cosim::isph;

namespace {

// A collapsing column: the flow mixes the lattice's order, and 120 steps cross two sorts.
const std::string kScene = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.3, 0.2]}
fluid:
  executable: isph
  particle_spacing: 0.01
  regions:
    - {min: [0, 0], max: [0.1, 0.15]}
)";

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("cosim_" + name + "_" + std::to_string(::getpid()) + ".h5"))
      .string();
}

void step(IsphSolver<2>& fluid, int steps) {
  for (int k = 0; k < steps; ++k) fluid.step(std::min(2e-3, fluid.stable_dt()));
}

void write(const IsphSolver<2>& fluid, const std::string& path) {
  cosim::io::StateWriter file(path);
  fluid.write_state(file);
  file.commit();
}

}  // namespace

TEST(CheckpointOrder, ASortedStateResumesBitwise) {
  auto run = solver_from(kScene, "column.yaml");
  const std::vector<std::uint64_t> scene_ids = run.particles().id;
  step(run, 60);
  ASSERT_NE(run.particles().id, scene_ids) << "the fluid was never sorted: nothing to test";
  run.forget_preconditioner();  // as the partner does at a checkpoint
  const std::string path = temp_path("sorted_state");
  write(run, path);

  auto resumed = solver_from(kScene, "column.yaml");
  {
    cosim::io::StateReader file(path);
    resumed.read_state(file);
  }
  std::filesystem::remove(path);
  EXPECT_EQ(resumed.particles().id, run.particles().id);
  step(run, 60);
  step(resumed, 60);
  const auto& a = run.particles();
  const auto& b = resumed.particles();
  ASSERT_EQ(a.id, b.id);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << "particle id " << a.id[i];
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << "particle id " << a.id[i];
    ASSERT_EQ(a.pressure[i], b.pressure[i]) << "particle id " << a.id[i];
  }
}

TEST(CheckpointOrder, RefusesIdsThatAreNotTheScenes) {
  auto run = solver_from(kScene, "column.yaml");
  step(run, 2);
  const std::string written = temp_path("written_state");
  write(run, written);
  // The same file with one fluid id given twice (and so another missing).
  const std::string forged = temp_path("forged_state");
  {
    cosim::io::StateReader in(written);
    cosim::io::StateWriter out(forged);
    for (const char* name : {"dimension", "steps", "fluid_count"})
      out.attribute(name, in.integer(name));
    out.attribute("time", in.number("time"));
    std::vector<std::uint64_t> ids = in.u64s("ids");
    ids[1] = ids[0];
    out.put("ids", ids);
    out.put("position", in.doubles("position"), 2);
    out.put("velocity", in.doubles("velocity"), 2);
    for (const char* name : {"pressure", "mass", "eddy_viscosity", "porosity"})
      out.put(name, in.doubles(name));
    out.commit();
  }
  auto resumed = solver_from(kScene, "column.yaml");
  cosim::io::StateReader file(forged);
  EXPECT_THROW(resumed.read_state(file), IsphError);
  std::filesystem::remove(written);
  std::filesystem::remove(forged);
}
