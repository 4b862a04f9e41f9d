// A scene file, parsed and validated against a schema, with every default filled in. Solvers
// read their values from root() after validation, so a value they read always exists and has
// the documented type and range.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/common/scene_schema.hpp"
#include "cosim/common/vector_types.hpp"

namespace cosim::scene {

// All problems found in a scene (not just the first), each with file, line and key.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<SceneIssue> issues);
  const std::vector<SceneIssue>& issues() const { return issues_; }

 private:
  std::vector<SceneIssue> issues_;
};

class Scene {
 public:
  // Throws SceneError when the file is missing, is not YAML, or breaks the schema.
  static Scene load(const std::string& path, const Key& schema);
  static Scene parse(const std::string& text, const std::string& path, const Key& schema);

  const YAML::Node& root() const { return root_; }
  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  int dimension() const { return dimension_; }
  bool has(const std::string& section) const { return static_cast<bool>(root_[section]); }

  // "file:line:column: key 'KEY': " for an error about `node`.
  std::string location(const YAML::Node& node, const std::string& key) const;

  // Whether the file itself sets the key at `dotted` ("fluid.pressure_gradient"), rather than
  // leaving it to its default.
  bool names(const std::string& dotted) const;

  // Every setting the run uses, as YAML: the scene's own values and, marked "# default", the
  // defaults of the keys it left out (the schema is the one place defaults are written).
  std::string settings_yaml() const;

 private:
  YAML::Node root_;
  std::string path_;
  std::string text_;
  int dimension_ = 0;
};

// Helpers for reading validated values.
std::vector<double> as_vector(const YAML::Node& node);

template <int D>
Vec<D> as_vec(const YAML::Node& node) {
  const auto v = as_vector(node);
  Vec<D> out;
  for (int a = 0; a < D; ++a) out(a) = v[static_cast<std::size_t>(a)];
  return out;
}

}  // namespace cosim::scene
