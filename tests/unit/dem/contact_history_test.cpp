// ContactHistory: springs follow their pairs into a rebuilt Verlet list, are named by partner id
// outside the solver, and a spring with an unknown partner is refused by name.
#include "cosim/dem/contact_history.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "cosim/common/hdf5_io.hpp"
#include "cosim/dem/dem_solver.hpp"

namespace {

using namespace cosim::dem;
using cosim::Vec;

TEST(ContactHistory, SpringsFollowTheirPairsIntoARebuiltList) {
  // Particle 0 had partners {1, 2, 3}; the new list has {2, 3, 4}: the springs with 2 and 3 move
  // to their new slots, the one with 1 is gone, the slot of 4 starts empty.
  const std::vector<std::size_t> old_start{0, 3, 3, 3, 3, 3}, old_list{1, 2, 3};
  const std::vector<std::size_t> new_start{0, 3, 3, 3, 3, 3}, new_list{2, 3, 4};
  ContactHistory<2> history;
  history.set_wall_count(5, 1);
  history.take_over({old_start, old_list}, {old_start, old_list});  // size the slots
  history.pair(0) = {Vec<2>(1, 0), true};
  history.pair(1) = {Vec<2>(2, 0), true};
  history.pair(2) = {Vec<2>(3, 0), false};  // not in contact: nothing to carry
  history.take_over({old_start, old_list}, {new_start, new_list});
  EXPECT_TRUE(history.pair(0).touching);
  EXPECT_EQ(history.pair(0).xi(0), 2.0);  // the spring of partner 2
  EXPECT_FALSE(history.pair(1).touching);
  EXPECT_FALSE(history.pair(2).touching);

  const std::vector<std::uint64_t> ids{10, 11, 12, 13, 14};
  history.wall(0, 0) = {Vec<2>(0, 5), true};
  const auto entries = history.entries(0, {new_start, new_list}, ids);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].partner, 12u);
  EXPECT_EQ(entries[1].partner, kWallKey | 0u);
  EXPECT_EQ(entries[1].xi(1), 5.0);
}

TEST(ContactHistory, RestoreRefusesAPartnerThatIsNotNear) {
  const std::vector<std::size_t> start{0, 1, 1}, list{1};
  const std::vector<std::uint64_t> ids{7, 8};
  ContactHistory<2> history;
  history.set_wall_count(2, 4);
  std::size_t bad_particle = 0;
  std::uint64_t bad_key = 0;
  std::vector<std::vector<HistoryEntry<2>>> good{
      {{8, Vec<2>(1e-6, 0)}, {kWallKey | 3, Vec<2>(0, 1e-6)}}, {}};
  ASSERT_TRUE(history.restore(good, {start, list}, ids, bad_particle, bad_key));
  EXPECT_TRUE(history.pair(0).touching);
  EXPECT_TRUE(history.wall(0, 3).touching);
  std::vector<std::vector<HistoryEntry<2>>> stranger{{}, {{99, Vec<2>::Zero()}}};
  EXPECT_FALSE(history.restore(stranger, {start, list}, ids, bad_particle, bad_key));
  EXPECT_EQ(bad_particle, 1u);
  EXPECT_EQ(bad_key, 99u);
  std::vector<std::vector<HistoryEntry<2>>> wall{{{kWallKey | 4, Vec<2>::Zero()}}, {}};
  EXPECT_FALSE(history.restore(wall, {start, list}, ids, bad_particle, bad_key));
  EXPECT_EQ(bad_key, kWallKey | 4u);
}

// An oblique collision with friction, once alone and once with a far-away bead flying at
// 50 m/s, which makes the Verlet list rebuild at every step. The springs must follow the pair
// through every rebuild: the pair's motion comes out bit for bit the same.
DemSolver<2> oblique_collision(bool with_fast_stranger, int steps) {
  ParticleStore<2> p;
  p.add(1, Vec<2>(0, 0), Vec<2>(0.1, 0.05), 2.7e-3, 2500);
  p.add(2, Vec<2>(3.0e-3, 0), Vec<2>(-0.1, -0.05), 2.7e-3, 2500);
  if (with_fast_stranger) p.add(3, Vec<2>(1, 1), Vec<2>(50, 0), 2.7e-3, 2500);
  DemSettings<2> s;
  ContactLaw law;
  law.normal_stiffness = 1000;
  law.restitution = 0.5;
  law.tangential_stiffness = 2.0 / 7.0 * 1000;
  law.friction = 0.5;
  s.contact = law;
  DemSolver<2> solver(s, std::move(p), {});
  if (steps > 0) solver.advance(steps * solver.stable_dt(), static_cast<unsigned>(steps));
  return solver;
}

TEST(ContactHistory, SpringsSurviveListRebuildsBitForBit) {
  for (const int steps : {95, 160}) {  // in contact (about steps 83-103), and after it
    const auto alone = oblique_collision(false, steps);
    const auto rebuilt = oblique_collision(true, steps);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(alone.particles().position[k], rebuilt.particles().position[k]) << steps;
      EXPECT_EQ(alone.particles().velocity[k], rebuilt.particles().velocity[k]) << steps;
      EXPECT_EQ(alone.particles().angular_velocity[k], rebuilt.particles().angular_velocity[k]);
    }
    const auto a = alone.springs_of(0), b = rebuilt.springs_of(0);
    ASSERT_EQ(a.size(), b.size()) << steps;
    for (std::size_t e = 0; e < a.size(); ++e) EXPECT_EQ(a[e].xi, b[e].xi);
    if (steps == 95) {
      ASSERT_EQ(a.size(), 1u);  // in contact: a spring with a length
      EXPECT_GT(a[0].xi.norm(), 0.0);
    }
  }
  // The collision happened and spun the beads up (friction acted).
  EXPECT_GT(std::abs(oblique_collision(false, 160).particles().angular_velocity[0](0)), 1.0);
}

TEST(ContactHistory, CheckpointPutsTheSpringsBackIntoTheList) {
  auto a = oblique_collision(false, 95);
  const std::string path = std::filesystem::temp_directory_path() / "contact_history_test.h5";
  {
    cosim::io::StateWriter file(path);
    a.write_state(file);
    file.commit();
  }
  auto b = oblique_collision(false, 0);
  {
    cosim::io::StateReader file(path);
    b.read_state(file);
  }
  std::filesystem::remove(path);
  ASSERT_EQ(b.springs_of(0).size(), 1u);
  EXPECT_EQ(b.springs_of(0)[0].xi, a.springs_of(0)[0].xi);
  a.advance(30 * a.stable_dt(), 30);
  b.advance(30 * b.stable_dt(), 30);
  EXPECT_EQ(a.particles().velocity[0], b.particles().velocity[0]);
  EXPECT_EQ(a.particles().angular_velocity[1], b.particles().angular_velocity[1]);
}

}  // namespace
