#include "cosim/orchestrator/reporting.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include <spdlog/spdlog.h>

namespace cosim::orchestrator {

MetricsCsv::MetricsCsv(std::string path, std::uint64_t first_step) : path_(std::move(path)) {
  std::vector<std::string> kept;
  std::string header;
  if (first_step > 0 && std::filesystem::exists(path_)) {
    std::ifstream in(path_);
    std::string line;
    std::getline(in, header);
    while (std::getline(in, line)) {
      if (std::stoull(line.substr(0, line.find(','))) < first_step) kept.push_back(line);
    }
  }
  out_.open(path_, std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write '" + path_ + "'");
  if (!header.empty()) {
    out_ << header << '\n';
    for (const auto& line : kept) out_ << line << '\n';
    header_written_ = true;
    // Recover the partner columns so that resumed rows line up with the header.
    std::istringstream columns(header);
    std::string column;
    while (std::getline(columns, column, ',')) {
      if (column.rfind("fluid.", 0) == 0) fluid_columns_.push_back(column.substr(6));
      if (column.rfind("solid.", 0) == 0) solid_columns_.push_back(column.substr(6));
    }
  }
  out_.flush();
}

namespace {

double lookup(const google::protobuf::RepeatedPtrField<cosim::v1::Stat>* stats,
              const std::string& name) {
  if (stats) {
    for (const auto& s : *stats) {
      if (s.name() == name) return s.value();
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

void MetricsCsv::row(std::uint64_t step, double time, double dt, std::uint32_t subcycles,
                     const StepTimings& t,
                     const google::protobuf::RepeatedPtrField<cosim::v1::Stat>* fluid,
                     const google::protobuf::RepeatedPtrField<cosim::v1::Stat>* solid) {
  if (!header_written_) {
    if (fluid)
      for (const auto& s : *fluid) fluid_columns_.push_back(s.name());
    if (solid)
      for (const auto& s : *solid) solid_columns_.push_back(s.name());
    out_ << "step,time,dt,subcycles,wall_step,wall_fluid,wall_solid,wall_exchange";
    for (const auto& c : fluid_columns_) out_ << ",fluid." << c;
    for (const auto& c : solid_columns_) out_ << ",solid." << c;
    out_ << '\n';
    header_written_ = true;
  }
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%llu,%.17g,%.17g,%u,%.6e,%.6e,%.6e,%.6e",
                static_cast<unsigned long long>(step), time, dt, subcycles, t.step, t.fluid,
                t.solid, t.exchange);
  out_ << buffer;
  for (const auto& c : fluid_columns_) {
    std::snprintf(buffer, sizeof buffer, ",%.17g", lookup(fluid, c));
    out_ << buffer;
  }
  for (const auto& c : solid_columns_) {
    std::snprintf(buffer, sizeof buffer, ",%.17g", lookup(solid, c));
    out_ << buffer;
  }
  out_ << '\n';
  out_.flush();
}

Progress::Mode Progress::mode_from(const std::string& setting) {
  if (setting == "off") return Mode::Off;
  if (setting == "line") return Mode::Line;
  if (setting == "log") return Mode::Log;
  return isatty(STDERR_FILENO) ? Mode::Line : Mode::Log;
}

Progress::Progress(Mode mode, double t_start, double t_end)
    : mode_(mode),
      t_start_(t_start),
      t_end_(t_end),
      wall_start_(std::chrono::steady_clock::now()),
      last_print_(wall_start_) {}

void Progress::update(std::uint64_t step, double time, bool force) {
  if (mode_ == Mode::Off) return;
  if (!have_first_) {
    first_step_ = step;
    have_first_ = true;
  }
  const auto now = std::chrono::steady_clock::now();
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  const double interval = mode_ == Mode::Line ? 0.5 : 10.0;
  if (!force && since_print < interval) return;
  last_print_ = now;
  const double wall = std::chrono::duration<double>(now - wall_start_).count();
  const double rate = wall > 0 ? static_cast<double>(step - first_step_) / wall : 0.0;
  const double done = (time - t_start_) / std::max(t_end_ - t_start_, 1e-300);
  const double eta = done > 0 ? wall * (1.0 - done) / done : 0.0;
  char text[256];
  std::snprintf(text, sizeof text, "t = %.6g / %.6g s  step %llu  %.1f steps/s  ETA %02d:%02d:%02d",
                time, t_end_, static_cast<unsigned long long>(step), rate,
                static_cast<int>(eta / 3600), static_cast<int>(eta / 60) % 60,
                static_cast<int>(eta) % 60);
  if (mode_ == Mode::Line) {
    std::fprintf(stderr, "\r%-78s", text);
    std::fflush(stderr);
    line_open_ = true;
  } else {
    spdlog::info("{}", text);
  }
}

void Progress::finish() {
  if (line_open_) std::fprintf(stderr, "\n");
  line_open_ = false;
}

}  // namespace cosim::orchestrator
