// The orchestrator: reads a scene, starts the partners it names, drives the coupling loop,
// checkpoints, and stops everything cleanly on any fault.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "cosim/common/scene.hpp"
#include "cosim/common/scene_schema.hpp"

namespace cosim::orchestrator {

// Process exit codes of cosim.
enum RunExit : int {
  kRunDone = 0,
  kRunFailed = 1,         // unexpected error (I/O, internal)
  kRunBadScene = 2,       // the scene (or its run folder) was refused; no process was started
  kRunPartnerFault = 3,   // a partner died, hung, refused or reported an error
  kRunBadCheckpoint = 4,  // the restart manifest or a checkpoint file was refused
  kRunInterrupted = 130,  // SIGINT/SIGTERM: stopped after a final checkpoint
};

struct RunOptions {
  std::string scene_path;                       // the scene to run (unused with restart)
  std::optional<std::string> restart_manifest;  // resume from this checkpoint manifest
  std::optional<std::uint64_t>
      stop_at_step;  // stop (with a checkpoint) once this many steps are done
  std::optional<std::string> output_directory;  // overrides output.directory
  bool overwrite = false;  // replace the output of a previous run in the run folder
};

// The schema of a whole scene with the built-in fluid and solid sections.
scene::Key full_scene_schema();
// The schema a scene is checked with: the built-in solvers' sections where the scene's
// `executable` is one of them (isph, dem: cosim checks every key), the partner keys only where
// it is another program (which validates its section itself at Init). `text`: the scene's.
scene::Key scene_schema_for(const std::string& text);
// The scene file at `path` checked with scene_schema_for its text; throws SceneError.
scene::Scene load_scene(const std::string& path);

int run(const RunOptions& options);

// Prints every setting of the scene, defaults marked (what the run folder's settings.yaml will
// hold); a refused scene prints its problems and returns kRunBadScene.
int print_settings(const std::string& scene_path);

}  // namespace cosim::orchestrator
