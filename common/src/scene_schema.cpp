#include "cosim/common/scene_schema.hpp"

#include <algorithm>
#include <sstream>

namespace cosim::scene {

const Key* Key::child(const std::string& child_name) const {
  for (const auto& c : children) {
    if (c.name == child_name) return &c;
  }
  return nullptr;
}

std::string SceneIssue::format() const {
  std::ostringstream out;
  out << file;
  if (line > 0) out << ':' << line << ':' << column;
  out << ": ";
  if (!key.empty()) out << "key '" << key << "': ";
  out << message;
  return out.str();
}

void ErrorSink::add(const YAML::Mark& mark, const std::string& key, const std::string& message) {
  SceneIssue issue;
  issue.file = file_;
  if (!mark.is_null()) {
    issue.line = mark.line + 1;
    issue.column = mark.column + 1;
  }
  issue.key = key;
  issue.message = message;
  issues_.push_back(std::move(issue));
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<std::string> nearest(const std::string& word,
                                   const std::vector<std::string>& options) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& option : options) {
    const std::size_t d = edit_distance(word, option);
    if (!best || d < best_distance) {
      best = option;
      best_distance = d;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  if (best && best_distance <= limit) return best;
  return std::nullopt;
}

std::string type_name(const Key& key) {
  switch (key.type) {
    case Type::Boolean:
      return "boolean";
    case Type::Integer:
      return "integer";
    case Type::Number:
      return "number";
    case Type::String:
      return "string";
    case Type::Choice: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < key.choice_list.size(); ++i) {
        s += (i ? ", " : "") + ("`" + key.choice_list[i] + "`");
      }
      return s;
    }
    case Type::Vector:
      return key.length_is_dimension ? "vector (one number per dimension)" : "list of numbers";
    case Type::StringList:
      return "list of strings";
    case Type::Section:
      return "section";
    case Type::SectionList:
      return "list of sections";
    case Type::Free:
      return "any (passed to the partner)";
  }
  return "?";
}

namespace {

std::string range_text(const Key& key) {
  std::ostringstream out;
  if (key.lower) out << (key.lower_exclusive ? "> " : ">= ") << *key.lower;
  if (key.upper) out << (key.lower ? ", " : "") << "<= " << *key.upper;
  return out.str();
}

std::string escape_cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

void write_section(const Key& section, const std::string& path, std::ostringstream& out) {
  out << "\n## `" << (path.empty() ? "(top level)" : path) << "`\n\n";
  if (!section.meaning_text.empty()) out << section.meaning_text << "\n\n";
  out << "| key | type | unit | default | range | meaning |\n";
  out << "|---|---|---|---|---|---|\n";
  for (const auto& key : section.children) {
    std::string fallback = key.is_required ? "required" : "`" + key.default_text + "`";
    if (!key.is_required && key.default_text.empty()) {
      fallback = key.type == Type::Section ? "optional" : "(none)";
    }
    out << "| `" << key.name << "` | " << escape_cell(type_name(key)) << " | "
        << (key.unit_text.empty() ? "-" : key.unit_text) << " | " << escape_cell(fallback) << " | "
        << escape_cell(range_text(key)) << " | " << escape_cell(key.meaning_text) << " |\n";
  }
  for (const auto& key : section.children) {
    if (key.type == Type::Section || key.type == Type::SectionList) {
      const std::string child_path =
          (path.empty() ? "" : path + ".") + key.name + (key.type == Type::SectionList ? "[]" : "");
      write_section(key, child_path, out);
    }
  }
}

}  // namespace

std::string reference_markdown(const Key& root) {
  std::ostringstream out;
  write_section(root, "", out);
  return out.str();
}

}  // namespace cosim::scene
