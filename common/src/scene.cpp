#include "cosim/common/scene.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace cosim::scene {
namespace {

std::string join_path(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

std::string quote(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a section";
  return "nothing";
}

constexpr double kLargestPlainInteger = 2147483647.0;

std::optional<double> to_number(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  const std::string& text = node.Scalar();
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return value;
}

class Validator {
 public:
  Validator(ErrorSink& errors, int dimension) : errors_(errors), dimension_(dimension) {}

  void section(YAML::Node node, const Key& schema, const std::string& path) {
    if (!node.IsMap()) {
      errors_.add(node.Mark(), path, "expected a section (key: value pairs), found " + quote(node));
      return;
    }
    std::vector<std::string> names;
    for (const auto& child : schema.children) names.push_back(child.name);
    const std::size_t issues_before = errors_.issues().size();
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      if (!schema.child(name) && !schema.is_open) {
        std::string message = "unknown key '" + name + "'";
        message += path.empty() ? " at the top level" : " in section '" + path + "'";
        if (auto guess = nearest(name, names)) message += "; did you mean '" + *guess + "'?";
        errors_.add(it->first.Mark(), join_path(path, name), message);
      }
    }
    for (const auto& child : schema.children) {
      const std::string child_path = join_path(path, child.name);
      if (YAML::Node value = node[child.name]; value) {
        this->value(value, child, child_path);
        continue;
      }
      if (child.is_required) {
        errors_.add(node.Mark(), child_path,
                    "required key '" + child.name + "' is missing" +
                        (path.empty() ? std::string() : " in section '" + path + "'") +
                        (child.meaning_text.empty() ? "" : " (" + child.meaning_text + ")"));
      } else if (!child.default_text.empty()) {
        node[child.name] = default_node(child);
      } else if (child.type == Type::Section && has_full_defaults(child)) {
        YAML::Node filled(YAML::NodeType::Map);
        node[child.name] = filled;
        this->value(node[child.name], child, child_path);
      }
    }
    if (schema.check && errors_.issues().size() == issues_before) schema.check(node, path, errors_);
  }

  void value(YAML::Node node, const Key& key, const std::string& path) {
    switch (key.type) {
      case Type::Free:
        return;
      case Type::Section:
        section(node, key, path);
        return;
      case Type::SectionList: {
        if (!node.IsSequence()) {
          errors_.add(node.Mark(), path, "expected a list of sections, found " + quote(node));
          return;
        }
        for (std::size_t i = 0; i < node.size(); ++i) {
          section(node[i], key, path + "[" + std::to_string(i) + "]");
        }
        return;
      }
      case Type::StringList: {
        if (!node.IsSequence()) {
          errors_.add(node.Mark(), path, "expected a list of strings, found " + quote(node));
          return;
        }
        for (std::size_t i = 0; i < node.size(); ++i) {
          if (!node[i].IsScalar()) {
            errors_.add(node[i].Mark(), path + "[" + std::to_string(i) + "]",
                        "expected a string, found " + quote(node[i]));
          }
        }
        return;
      }
      case Type::Vector:
        vector(node, key, path);
        return;
      case Type::Boolean: {
        bool flag;
        if (!node.IsScalar() || !YAML::convert<bool>::decode(node, flag)) {
          errors_.add(node.Mark(), path, "expected true or false, found " + quote(node));
        }
        return;
      }
      case Type::String:
        if (!node.IsScalar())
          errors_.add(node.Mark(), path, "expected a string, found " + quote(node));
        return;
      case Type::Choice: {
        if (!node.IsScalar()) {
          errors_.add(node.Mark(), path,
                      "expected one of " + type_name(key).substr(7) + ", found " + quote(node));
          return;
        }
        const std::string& text = node.Scalar();
        for (const auto& c : key.choice_list) {
          if (c == text) return;
        }
        std::string message = "'" + text + "' is not " + type_name(key);
        if (auto guess = nearest(text, key.choice_list))
          message += "; did you mean '" + *guess + "'?";
        errors_.add(node.Mark(), path, message);
        return;
      }
      case Type::Integer: {
        const auto number = to_number(node);
        if (!number || std::floor(*number) != *number ||
            node.Scalar().find_first_of(".eE") != std::string::npos) {
          errors_.add(node.Mark(), path, "expected an integer, found " + quote(node));
          return;
        }
        // A key without its own bound is read as a 32-bit integer.
        if (!key.upper && std::abs(*number) > kLargestPlainInteger) {
          errors_.add(node.Mark(), path,
                      "expected an integer of at most " +
                          std::to_string(static_cast<long long>(kLargestPlainInteger)) +
                          " in size, found " + quote(node));
          return;
        }
        range(node, key, path, *number);
        return;
      }
      case Type::Number: {
        const auto number = to_number(node);
        if (!number) {
          errors_.add(node.Mark(), path, "expected a number, found " + quote(node));
          return;
        }
        range(node, key, path, *number);
        return;
      }
    }
  }

 private:
  void vector(YAML::Node node, const Key& key, const std::string& path) {
    if (!node.IsSequence()) {
      errors_.add(node.Mark(), path,
                  "expected a list of numbers like [0, 1], found " + quote(node));
      return;
    }
    if (key.length_is_dimension && dimension_ > 0 && static_cast<int>(node.size()) != dimension_) {
      errors_.add(node.Mark(), path,
                  "has " + std::to_string(node.size()) + " components; the scene is " +
                      std::to_string(dimension_) + "D, so it needs " + std::to_string(dimension_));
      return;
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      const auto number = to_number(node[i]);
      const std::string item = path + "[" + std::to_string(i) + "]";
      if (!number) {
        errors_.add(node[i].Mark(), item, "expected a number, found " + quote(node[i]));
      } else {
        range(node[i], key, item, *number);
      }
    }
  }

  void range(const YAML::Node& node, const Key& key, const std::string& path, double v) {
    if (!std::isfinite(v)) {
      errors_.add(node.Mark(), path, "must be a finite number, found " + quote(node));
      return;
    }
    const std::string unit = key.unit_text.empty() ? "" : " " + key.unit_text;
    std::ostringstream bound;
    if (key.lower && (key.lower_exclusive ? !(v > *key.lower) : !(v >= *key.lower))) {
      bound << "is " << node.Scalar() << unit << "; it must be "
            << (key.lower_exclusive ? "greater than " : "at least ") << *key.lower << unit;
    } else if (key.upper && !(v <= *key.upper)) {
      bound << "is " << node.Scalar() << unit << "; it must be at most " << *key.upper << unit;
    }
    if (!bound.str().empty()) errors_.add(node.Mark(), path, bound.str());
  }

  YAML::Node default_node(const Key& key) const {
    YAML::Node value = YAML::Load(key.default_text);
    if (key.type == Type::Vector && key.length_is_dimension && value.IsScalar()) {
      YAML::Node filled(YAML::NodeType::Sequence);
      for (int i = 0; i < dimension_; ++i) filled.push_back(value.Scalar());
      return filled;
    }
    return value;
  }

  static bool has_full_defaults(const Key& section) {
    for (const auto& c : section.children) {
      if (c.is_required) return false;
    }
    return true;
  }

  ErrorSink& errors_;
  int dimension_;
};

bool is_flat_list(const YAML::Node& node) {
  if (!node.IsSequence()) return false;
  for (const auto& item : node)
    if (!item.IsScalar()) return false;
  return true;
}

// `given` is the same place in the file as written; a key the file leaves out is written on one
// line (a default section in flow style) and marked.
void emit_settings(YAML::Emitter& out, const YAML::Node& resolved, const YAML::Node& given,
                   bool in_file) {
  if (resolved.IsMap() && resolved.size() == 0) {
    out << YAML::Flow << YAML::BeginMap << YAML::EndMap;
  } else if (resolved.IsMap()) {
    out << YAML::Block << YAML::BeginMap;
    for (const auto& entry : resolved) {
      const std::string key = entry.first.as<std::string>();
      const bool child_in_file = in_file && given.IsMap() && static_cast<bool>(given[key]);
      out << YAML::Key << key << YAML::Value;
      if (child_in_file) {
        emit_settings(out, entry.second, given[key], true);
      } else {
        out << YAML::Flow << entry.second;
        if (in_file) out << YAML::Comment("default");
      }
    }
    out << YAML::EndMap;
  } else if (is_flat_list(resolved)) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& item : resolved) out << item;
    out << YAML::EndSeq;
  } else if (resolved.IsSequence()) {
    out << YAML::Block << YAML::BeginSeq;
    for (std::size_t k = 0; k < resolved.size(); ++k)
      emit_settings(out, resolved[k], given[k], true);
    out << YAML::EndSeq;
  } else {
    out << resolved;
  }
}

}  // namespace

std::string Scene::settings_yaml() const {
  YAML::Emitter out;
  out.SetIndent(2);
  emit_settings(out, root_, YAML::Load(text_), true);
  return std::string(out.c_str()) + "\n";
}

bool Scene::names(const std::string& dotted) const {
  YAML::Node node = YAML::Load(text_);
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', from);
    const std::string key = dotted.substr(from, dot == std::string::npos ? dot : dot - from);
    if (!node.IsMap() || !node[key]) return false;
    const YAML::Node child = node[key];
    node.reset(child);  // rebinds (operator= would write into the tree)
    if (dot == std::string::npos) return true;
    from = dot + 1;
  }
}

SceneError::SceneError(std::vector<SceneIssue> issues)
    : std::runtime_error([&] {
        std::string text;
        for (const auto& issue : issues) {
          if (!text.empty()) text += '\n';
          text += issue.format();
        }
        return text;
      }()),
      issues_(std::move(issues)) {}

Scene Scene::load(const std::string& path, const Key& schema) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    SceneIssue issue;
    issue.file = path;
    issue.message = "cannot open the scene file";
    throw SceneError({issue});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path, schema);
}

namespace {

// The length of the UTF-8 sequence that starts at text[i], 0 where none does (a stray byte, a
// cut sequence, an overlong form, a surrogate or a code point above U+10FFFF).
std::size_t utf8_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  const std::size_t length = c < 0x80                 ? 1
                             : c >= 0xC2 && c <= 0xDF ? 2
                             : (c >> 4) == 0xE        ? 3
                             : c >= 0xF0 && c <= 0xF4 ? 4
                                                      : 0;
  if (length == 0 || i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  const unsigned char next = length > 1 ? byte(i + 1) : 0;
  if ((c == 0xE0 && next < 0xA0) || (c == 0xED && next >= 0xA0) || (c == 0xF0 && next < 0x90) ||
      (c == 0xF4 && next >= 0x90)) {
    return 0;
  }
  return length;
}

// A scene is UTF-8 text: a stray byte, even in a comment, would pass the YAML parser and then
// break the partners' InitRequest (its scene text is a protobuf string, which must be UTF-8).
void check_utf8(const std::string& text, ErrorSink& errors) {
  YAML::Mark mark;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8_length(text, i);
    if (length == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[i]));
      errors.add(mark, "",
                 std::string("byte ") + hex +
                     " is not UTF-8 text; save the scene as UTF-8 (comments too)");
      return;
    }
    mark.pos = static_cast<int>(i);
    if (text[i] == '\n') {
      ++mark.line;
      mark.column = 0;
    } else {
      ++mark.column;
    }
    i += length;
  }
}

// yaml-cpp keeps both entries of a key given twice and reads the first; a scene must not say
// two things about one key.
void check_duplicate_keys(const YAML::Node& node, const std::string& path, ErrorSink& errors) {
  if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
      const std::string full = path.empty() ? key : path + "." + key;
      const auto [first, fresh] = first_line.emplace(key, it->first.Mark().line + 1);
      if (!fresh) {
        errors.add(it->first.Mark(), full,
                   "is given twice (first at line " + std::to_string(first->second) +
                       "); give each key once");
      }
      check_duplicate_keys(it->second, full, errors);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      check_duplicate_keys(node[i], path + "[" + std::to_string(i) + "]", errors);
    }
  }
}

}  // namespace

Scene Scene::parse(const std::string& text, const std::string& path, const Key& schema) {
  ErrorSink errors(path);
  Scene scene;
  scene.path_ = path;
  scene.text_ = text;
  check_utf8(text, errors);
  if (!errors.empty()) throw SceneError(errors.issues());
  try {
    scene.root_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    errors.add(e.mark, "", "not valid YAML: " + e.msg);
    throw SceneError(errors.issues());
  }
  check_duplicate_keys(scene.root_, "", errors);
  if (!errors.empty()) throw SceneError(errors.issues());
  if (!scene.root_.IsMap()) {
    errors.add(scene.root_.Mark(), "", "a scene is a YAML map of sections; found something else");
    throw SceneError(errors.issues());
  }
  // The dimension decides the length of every vector, so it is read first.
  if (YAML::Node dim = scene.root_["dimension"]; dim && dim.IsScalar()) {
    const auto value = to_number(dim);
    if (value && (*value == 2 || *value == 3)) scene.dimension_ = static_cast<int>(*value);
  }
  Validator(errors, scene.dimension_).section(scene.root_, schema, "");
  if (!errors.empty()) throw SceneError(errors.issues());
  return scene;
}

std::string Scene::location(const YAML::Node& node, const std::string& key) const {
  SceneIssue issue;
  issue.file = path_;
  issue.line = node.Mark().line + 1;
  issue.column = node.Mark().column + 1;
  issue.key = key;
  return issue.format();
}

std::vector<double> as_vector(const YAML::Node& node) {
  std::vector<double> values;
  values.reserve(node.size());
  for (const auto& item : node) values.push_back(item.as<double>());
  return values;
}

}  // namespace cosim::scene
