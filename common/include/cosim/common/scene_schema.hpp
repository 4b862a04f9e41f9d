// The scene schema: one description of every key a scene may hold, which drives both the
// validating parser (scene.hpp) and the generated reference (docs/scenes.md), so the two cannot
// drift apart.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace cosim::scene {

enum class Type {
  Boolean,
  Integer,
  Number,
  String,
  Choice,       // a string from a fixed list
  Vector,       // a list of numbers
  StringList,   // a list of strings
  Section,      // a map with its own keys
  SectionList,  // a list of maps with the same keys
  Free,         // anything: validated by a foreign partner, not by cosim
};

class ErrorSink;

// One key of the scene. Built fluently:
//   Key::number("density").unit("kg/m^3").above(0).fallback("1000").meaning("...")
struct Key {
  std::string name;
  Type type = Type::Free;
  std::string unit_text;  // SI unit, empty when dimensionless
  std::string meaning_text;
  std::string default_text;  // YAML text; empty: no default
  bool is_required = false;
  std::optional<double> lower;
  bool lower_exclusive = false;
  std::optional<double> upper;
  std::vector<std::string> choice_list;
  bool length_is_dimension = false;  // Vector: one entry per spatial dimension
  std::vector<Key> children;         // Section, SectionList
  bool is_open = false;  // Section: keys beyond its children pass unread (a foreign partner's)
  // Cross-key checks of a Section or each SectionList item, after its keys are valid.
  std::function<void(const YAML::Node& node, const std::string& path, ErrorSink& errors)> check;

  static Key boolean(std::string name) { return make(std::move(name), Type::Boolean); }
  static Key integer(std::string name) { return make(std::move(name), Type::Integer); }
  static Key number(std::string name) { return make(std::move(name), Type::Number); }
  static Key string(std::string name) { return make(std::move(name), Type::String); }
  static Key choice(std::string name, std::vector<std::string> choices) {
    Key k = make(std::move(name), Type::Choice);
    k.choice_list = std::move(choices);
    return k;
  }
  // A vector with one component per dimension; a scalar default fills every component.
  static Key vector(std::string name) {
    Key k = make(std::move(name), Type::Vector);
    k.length_is_dimension = true;
    return k;
  }
  static Key strings(std::string name) { return make(std::move(name), Type::StringList); }
  static Key section(std::string name, std::vector<Key> children) {
    Key k = make(std::move(name), Type::Section);
    k.children = std::move(children);
    return k;
  }
  static Key section_list(std::string name, std::vector<Key> children) {
    Key k = make(std::move(name), Type::SectionList);
    k.children = std::move(children);
    return k;
  }
  static Key free(std::string name) { return make(std::move(name), Type::Free); }

  Key&& unit(std::string u) && {
    unit_text = std::move(u);
    return std::move(*this);
  }
  Key&& meaning(std::string m) && {
    meaning_text = std::move(m);
    return std::move(*this);
  }
  Key&& fallback(std::string d) && {
    default_text = std::move(d);
    return std::move(*this);
  }
  Key&& required() && {
    is_required = true;
    return std::move(*this);
  }
  Key&& at_least(double v) && {
    lower = v;
    lower_exclusive = false;
    return std::move(*this);
  }
  Key&& above(double v) && {
    lower = v;
    lower_exclusive = true;
    return std::move(*this);
  }
  Key&& at_most(double v) && {
    upper = v;
    return std::move(*this);
  }
  Key&& open() && {
    is_open = true;
    return std::move(*this);
  }
  Key&& checked(decltype(check) c) && {
    check = std::move(c);
    return std::move(*this);
  }

  const Key* child(const std::string& child_name) const;

 private:
  static Key make(std::string name, Type type) {
    Key k;
    k.name = std::move(name);
    k.type = type;
    return k;
  }
};

// Where a scene error is and what it says.
struct SceneIssue {
  std::string file;
  int line = 0;     // 1-based; 0 when unknown
  int column = 0;   // 1-based
  std::string key;  // dotted path, e.g. "fluid.density" or "solid.particles[3].diameter"
  std::string message;

  std::string format() const;  // "file:line:column: key 'a.b': message"
};

class ErrorSink {
 public:
  explicit ErrorSink(std::string file) : file_(std::move(file)) {}
  void add(const YAML::Mark& mark, const std::string& key, const std::string& message);
  const std::vector<SceneIssue>& issues() const { return issues_; }
  bool empty() const { return issues_.empty(); }

 private:
  std::string file_;
  std::vector<SceneIssue> issues_;
};

// The key closest to `word` by edit distance, if close enough to be a likely typo.
std::optional<std::string> nearest(const std::string& word,
                                   const std::vector<std::string>& options);

std::string type_name(const Key& key);

// Markdown reference of a schema: one table per section.
std::string reference_markdown(const Key& root);

}  // namespace cosim::scene
