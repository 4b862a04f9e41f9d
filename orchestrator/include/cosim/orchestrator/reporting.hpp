// What a run reports while it goes: metrics.csv (one row per coupling step) and the progress
// line on the terminal.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "cosim.pb.h"

namespace cosim::orchestrator {

struct StepTimings {
  double step = 0.0;      // s, wall time of the whole coupling step
  double fluid = 0.0;     // s, fluid compute as reported by the partner
  double solid = 0.0;     // s, solid compute
  double exchange = 0.0;  // s, serialization + transport + waiting not spent computing
};

class MetricsCsv {
 public:
  // On a restart, keeps the rows of steps before `first_step` and drops the rest.
  MetricsCsv(std::string path, std::uint64_t first_step);

  void row(std::uint64_t step, double time, double dt, std::uint32_t subcycles,
           const StepTimings& timings,
           const google::protobuf::RepeatedPtrField<cosim::v1::Stat>* fluid,
           const google::protobuf::RepeatedPtrField<cosim::v1::Stat>* solid);

 private:
  std::string path_;
  std::ofstream out_;
  std::vector<std::string> fluid_columns_;
  std::vector<std::string> solid_columns_;
  bool header_written_ = false;
};

class Progress {
 public:
  enum class Mode { Line, Log, Off };
  static Mode mode_from(const std::string& setting);  // "auto" looks at stderr

  Progress(Mode mode, double t_start, double t_end);
  void update(std::uint64_t step, double time, bool force = false);
  void finish();

 private:
  Mode mode_;
  double t_start_, t_end_;
  std::chrono::steady_clock::time_point wall_start_, last_print_;
  std::uint64_t first_step_ = 0;
  bool have_first_ = false;
  bool line_open_ = false;
};

}  // namespace cosim::orchestrator
