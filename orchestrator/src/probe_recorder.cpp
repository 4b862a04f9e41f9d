#include "cosim/orchestrator/probe_recorder.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace cosim::orchestrator {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

std::string unit_of(probes::Kind kind, const std::string& force_unit) {
  switch (kind) {
    case probes::Kind::Pressure:
      return "Pa";
    case probes::Kind::Velocity:
      return "m/s";
    case probes::Kind::Force:
      return force_unit;
    default:
      return "m";
  }
}

const char* kAxes[3] = {"x", "y", "z"};

}  // namespace

ProbeRecorder::ProbeRecorder(const scene::Scene& scene)
    : probes_(probes::probes_of(scene.root())),
      dimension_(scene.dimension()),
      unit_of_force_(scene.dimension() == 2 ? "N/m" : "N") {
  const bool fluid = scene.has("fluid"), solid = scene.has("solid");
  for (const auto& probe : probes_) {
    const std::size_t count = probes::value_count(probe.kind, dimension_);
    first_column_.push_back(kNone);
    solid_column_.push_back(kNone);
    if (probes::measured_by_fluid(probe) && fluid) {
      fluid_.push_back(&probe);
      first_column_.back() = columns_;
      columns_ += count;
    }
    if (probes::measured_from_solid_state(probe)) {
      first_column_.back() = columns_;
      columns_ += count;
    }
    if (probes::measured_by_solid(probe) && solid) {
      solid_.push_back(&probe);
      solid_column_.back() = columns_;
      columns_ += count;
    }
  }
  next_.assign(probes_.size(), 0.0);
}

std::vector<std::string> ProbeRecorder::header() const {
  std::vector<std::string> names = {"step", "time [s]"};
  for (const auto& probe : probes_) {
    const std::string unit = " [" + unit_of(probe.kind, unit_of_force_) + "]";
    const std::size_t count = probes::value_count(probe.kind, dimension_);
    auto add = [&](const std::string& share) {
      for (std::size_t a = 0; a < count; ++a) {
        names.push_back(probe.name + share + (count > 1 ? std::string(".") + kAxes[a] : "") + unit);
      }
    };
    if (probe.kind == probes::Kind::Force) {
      if (first_column_[probe.id] != kNone) add(".fluid");
      if (solid_column_[probe.id] != kNone) add(".beads");
    } else {
      add("");
    }
  }
  return names;
}

ProbeRecorder::Due ProbeRecorder::all() const {
  Due due;
  due.fluid = fluid_;
  due.solid = solid_;
  for (const auto& probe : probes_)
    if (probes::measured_from_solid_state(probe)) due.solid_state.push_back(&probe);
  return due;
}

void ProbeRecorder::schedule_from(double time) {
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    const double interval = probes_[k].interval;
    next_[k] = interval > 0 ? (std::floor(time / interval + 1e-9) + 1.0) * interval : 0.0;
  }
}

ProbeRecorder::Due ProbeRecorder::due(double time, double dt) {
  std::vector<bool> now(probes_.size(), false);
  const double end = time + dt;
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    const double interval = probes_[k].interval;
    if (interval <= 0) {
      now[k] = true;
    } else if (end >= next_[k] - 1e-9 * dt) {
      now[k] = true;
      next_[k] = (std::floor(end / interval + 1e-9) + 1.0) * interval;
    }
  }
  Due due;
  for (const auto* probe : fluid_)
    if (now[probe->id]) due.fluid.push_back(probe);
  for (const auto* probe : solid_)
    if (now[probe->id]) due.solid.push_back(probe);
  for (const auto& probe : probes_)
    if (now[probe.id] && probes::measured_from_solid_state(probe))
      due.solid_state.push_back(&probe);
  return due;
}

void ProbeRecorder::open(const std::string& path, bool resumed, std::uint64_t completed_steps) {
  std::vector<std::string> kept;
  if (resumed && std::filesystem::exists(path)) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // the header: written again below
    while (std::getline(in, line)) {
      if (std::stoull(line.substr(0, line.find(','))) <= completed_steps) kept.push_back(line);
    }
  }
  out_.open(path, std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write '" + path + "'");
  const auto names = header();
  for (std::size_t k = 0; k < names.size(); ++k) out_ << (k ? "," : "") << names[k];
  out_ << '\n';
  for (const auto& line : kept) out_ << line << '\n';
  out_.flush();
}

void ProbeRecorder::record(std::uint64_t completed_steps, double time, const Due& due,
                           const Samples* fluid, const Samples* solid,
                           const v1::SolidState& solids) {
  std::vector<double> cell(columns_, std::numeric_limits<double>::quiet_NaN());
  std::vector<bool> filled(columns_, false);
  auto put = [&](std::size_t first, const Samples* samples, std::size_t k) {
    const auto& values = (*samples)[static_cast<int>(k)].values();
    for (int a = 0; a < values.size(); ++a) {
      cell[first + static_cast<std::size_t>(a)] = values[a];
      filled[first + static_cast<std::size_t>(a)] = true;
    }
  };
  for (std::size_t k = 0; k < due.fluid.size(); ++k) put(first_column_[due.fluid[k]->id], fluid, k);
  for (std::size_t k = 0; k < due.solid.size(); ++k) put(solid_column_[due.solid[k]->id], solid, k);
  if (!due.solid_state.empty()) {
    probes::Beads beads;
    beads.dimension = dimension_;
    beads.coordinate[0].assign(solids.x().begin(), solids.x().end());
    beads.coordinate[1].assign(solids.y().begin(), solids.y().end());
    beads.coordinate[2].assign(solids.z().begin(), solids.z().end());
    beads.diameter.assign(solids.diameter().begin(), solids.diameter().end());
    for (const auto* probe : due.solid_state) {
      const std::size_t c = first_column_[probe->id];
      cell[c] = probe->kind == probes::Kind::BedHeight
                    ? probes::bed_height(beads, probe->position, probe->direction)
                    : probes::bead_front(beads, probe->direction);
      filled[c] = true;
    }
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%llu,%.17g",
                static_cast<unsigned long long>(completed_steps), time);
  out_ << buffer;
  for (std::size_t c = 0; c < columns_; ++c) {
    out_ << ',';
    if (!filled[c]) continue;
    std::snprintf(buffer, sizeof buffer, "%.17g", cell[c]);
    out_ << buffer;
  }
  out_ << '\n';
  out_.flush();
}

}  // namespace cosim::orchestrator
