// The scene's probes over a run (docs/probes.md): which partner measures each, when each is
// due, and probes.csv in the run folder: a row at t = 0 and at the end of every step at which a
// probe was due, one column per value with its unit in the header, a cell left empty where its
// probe was not due.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "cosim.pb.h"
#include "cosim/common/probes.hpp"
#include "cosim/common/scene.hpp"

namespace cosim::orchestrator {

using Samples = google::protobuf::RepeatedPtrField<cosim::v1::ProbeSample>;

class ProbeRecorder {
 public:
  explicit ProbeRecorder(const scene::Scene& scene);
  ProbeRecorder(const ProbeRecorder&) = delete;  // it points into its own list
  ProbeRecorder& operator=(const ProbeRecorder&) = delete;

  bool empty() const { return probes_.empty(); }
  // What the fluid and the solid partner measure (a force: both, each its share).
  const std::vector<const probes::Probe*>& for_fluid() const { return fluid_; }
  const std::vector<const probes::Probe*>& for_solid() const { return solid_; }

  // The probes due at the end of the step [time, time + dt].
  struct Due {
    std::vector<const probes::Probe*> fluid, solid, solid_state;
    bool any() const { return !fluid.empty() || !solid.empty() || !solid_state.empty(); }
  };
  // All of them (the start's row).
  Due all() const;
  // Those whose next sample falls within the step, and moves their next sample on.
  Due due(double time, double dt);
  // Sets every probe's next sample to the first multiple of its interval after `time` (the
  // start or a restored checkpoint).
  void schedule_from(double time);

  // Opens probes.csv. A resumed run keeps the rows up to and including its checkpoint's step
  // (completed_steps) and drops the rest, so that the file it leaves is the one an
  // uninterrupted run writes.
  void open(const std::string& path, bool resumed, std::uint64_t completed_steps);
  // A row after `completed_steps` steps at `time`: the samples of the partners (checked
  // against `due` by the caller) and the measurements on the solid state.
  void record(std::uint64_t completed_steps, double time, const Due& due, const Samples* fluid,
              const Samples* solid, const v1::SolidState& solids);

 private:
  std::vector<probes::Probe> probes_;
  std::vector<double> next_;  // s: each probe's next sample
  std::vector<const probes::Probe*> fluid_, solid_;
  int dimension_;
  std::string unit_of_force_;
  std::vector<std::size_t> first_column_;  // per probe: its fluid (or only) share's first column
  std::vector<std::size_t> solid_column_;  // per force probe: the beads' share's first column
  std::size_t columns_ = 0;
  std::ofstream out_;
  std::vector<std::string> header() const;
};

}  // namespace cosim::orchestrator
