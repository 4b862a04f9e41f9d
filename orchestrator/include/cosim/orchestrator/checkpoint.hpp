// Checkpoint manifests and the coupling data in flight. A checkpoint is a folder
// checkpoints/step_NNNNNNNNN/ with one HDF5 file per partner, coupling.h5 (the solid state and
// the lagged forces held by the orchestrator) and manifest.yaml naming all of them with their
// checksums. checkpoints/latest.yaml repeats the newest manifest.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "cosim.pb.h"

namespace cosim::orchestrator {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CheckpointFile {
  std::string path;  // absolute
  std::string checksum;
  std::string code;  // partner code name (empty for coupling data)
};

struct Manifest {
  std::uint64_t step = 0;  // steps completed
  double time = 0.0;       // s
  std::string scene_path;  // absolute
  std::string scene_checksum;
  std::map<std::string, CheckpointFile> partners;  // "fluid", "solid"
  CheckpointFile coupling;
};

// Writes manifest.yaml in `folder` (temporary name, then rename) and returns its path.
std::string write_manifest(const Manifest& manifest, const std::string& folder,
                           const std::string& file_name = "manifest.yaml");

// Reads and checks a manifest: format, presence and checksum of every file it names.
// Throws CheckpointError naming the manifest and the offending file.
Manifest read_manifest(const std::string& path);

// Coupling data the orchestrator holds between steps.
struct CouplingData {
  // The step and time the data belong to, checked against the manifest on a restart (absent
  // from older checkpoints: nullopt when read from one).
  std::optional<std::uint64_t> step;
  std::optional<double> time;
  double fluid_max_dt = 0.0;
  double solid_max_dt = 0.0;
  double time_compensation = 0.0;  // s, the rounding error carried by the time sum
  cosim::v1::SolidState solids;
  cosim::v1::SolidForces forces;
};

std::string write_coupling_data(const std::string& path, const CouplingData& data);
CouplingData read_coupling_data(const std::string& path, const std::string& checksum);

}  // namespace cosim::orchestrator
