// Validation tests run the scenes of configs/validation/ in-process: the same file a user runs
// with cosim is the one the test checks.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cosim/common/scene.hpp"
#include "cosim/common/scene_sections.hpp"

namespace cosim::validation {

using SceneEdits = std::vector<std::pair<std::string, std::string>>;

// Loads the scene at `path`, with textual replacements applied first (for parameter sweeps:
// {"restitution: 0.5", "restitution: 0.1"}). Fails loudly when a replacement does not apply.
inline scene::Scene load_edited(const std::string& path, const scene::Key& schema,
                                const SceneEdits& edits) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("missing validation scene " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error(path + " has no '" + from + "' to edit");
    text.replace(at, from.size(), to);
  }
  return scene::Scene::parse(text, path, schema);
}

// configs/validation/NAME, edited as load_edited does.
inline scene::Scene load_config(const std::string& name, const scene::Key& schema,
                                const SceneEdits& edits = {}) {
  return load_edited(std::string(COSIM_SOURCE_DIR) + "/configs/validation/" + name, schema, edits);
}

}  // namespace cosim::validation
