#include "cosim/orchestrator/run_folder.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <filesystem>
#include <fstream>

namespace cosim::orchestrator {

namespace fs = std::filesystem;

namespace {

// A path from the record that stays inside the folder (the record is a file in a folder the
// user may edit: nothing it says may reach outside).
bool inside(const std::string& relative) {
  const fs::path p(relative);
  if (relative.empty() || p.is_absolute()) return false;
  return std::none_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; });
}

bool all_digits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

// The names cosim and the built-in partners gave their files before the record was kept.
bool written_by_an_older_run(const std::string& name) {
  static const std::set<std::string> top = {"scene.yaml", "settings.yaml", "cosim.log",
                                            "metrics.csv", "checkpoints/latest.yaml"};
  if (top.count(name)) return true;
  const fs::path p(name);
  const std::string folder = p.parent_path().string(), file = p.filename().string();
  if (folder.rfind("checkpoints/step_", 0) == 0 && all_digits(folder.substr(17))) {
    return file == "manifest.yaml" || file == "fluid.h5" || file == "solid.h5" ||
           file == "coupling.h5";
  }
  if (folder != "frames") return false;
  for (const std::string role : {"fluid", "solid"}) {
    if (file == role + ".xdmf") return true;
    if (file.rfind(role + "_", 0) == 0 && file.size() > role.size() + 4 &&
        file.substr(file.size() - 3) == ".h5" &&
        all_digits(file.substr(role.size() + 1, file.size() - role.size() - 4))) {
      return true;
    }
    const std::string failure = "failure_" + role + "_step_";
    if (file.rfind(failure, 0) == 0 && file.size() > failure.size() + 3 &&
        file.substr(file.size() - 3) == ".h5" &&
        all_digits(file.substr(failure.size(), file.size() - failure.size() - 3))) {
      return true;
    }
  }
  return false;
}

}  // namespace

RunFolder::RunFolder(std::string path) : path_(std::move(path)) {
  recorded_ = read_record();
  if (recorded_.empty() && fs::exists(fs::path(path_) / "metrics.csv")) {
    // A run written before the record was kept: its files are known by their names.
    for (const auto& name : files_now()) {
      if (written_by_an_older_run(name)) recorded_.insert(name);
    }
  }
}

bool RunFolder::holds_resumable_run() const {
  return fs::exists(fs::path(path_) / "checkpoints" / "latest.yaml");
}

bool RunFolder::holds_previous_run() const {
  return !recorded_.empty() || fs::exists(fs::path(path_) / "metrics.csv");
}

bool RunFolder::holds_foreign(const std::string& name) const {
  return fs::exists(fs::path(path_) / name) && !recorded_.count(name);
}

std::set<std::string> RunFolder::read_record() const {
  std::set<std::string> names;
  std::ifstream in(fs::path(path_) / kRecordName);
  for (std::string line; std::getline(in, line);) {
    if (inside(line)) names.insert(line);
  }
  return names;
}

std::set<std::string> RunFolder::files_now() const {
  std::set<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(path_, ec)) return names;
  for (auto it = fs::recursive_directory_iterator(path_, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_symlink(ec)) {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;  // a link may lead anywhere: never ours
    }
    if (!it->is_regular_file(ec)) continue;
    const std::string name = fs::relative(it->path(), path_, ec).string();
    if (!ec && name != kRecordName) names.insert(name);
  }
  return names;
}

std::vector<std::string> RunFolder::clear_previous_run() {
  std::set<fs::path> folders;
  for (const auto& name : recorded_) {
    std::error_code ec;
    const fs::path file = fs::path(path_) / name;
    if (fs::is_symlink(file, ec) || fs::is_regular_file(file, ec)) fs::remove(file, ec);
    for (fs::path up = fs::path(name).parent_path(); !up.empty(); up = up.parent_path()) {
      folders.insert(up);
    }
  }
  // Deepest first, and only folders left empty.
  for (auto it = folders.rbegin(); it != folders.rend(); ++it) {
    std::error_code ec;
    const fs::path folder = fs::path(path_) / *it;
    if (fs::is_directory(folder, ec) && fs::is_empty(folder, ec)) fs::remove(folder, ec);
  }
  recorded_.clear();
  std::error_code ec;
  fs::remove(fs::path(path_) / kRecordName, ec);
  std::vector<std::string> kept;
  for (const auto& name : files_now()) {
    if (name.rfind("frames/", 0) == 0 || name.rfind("checkpoints/", 0) == 0) kept.push_back(name);
  }
  return kept;
}

void RunFolder::take_snapshot() {
  before_ = files_now();
}

void RunFolder::record_new_files() {
  bool grew = false;
  for (const auto& name : files_now()) {
    if (!before_.count(name) && recorded_.insert(name).second) grew = true;
  }
  if (!grew) return;
  // Written whole and renamed: a run killed mid-write leaves the previous record intact.
  const fs::path record = fs::path(path_) / kRecordName;
  const fs::path partial = record.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::trunc);
    for (const auto& name : recorded_) out << name << '\n';
  }
  std::error_code ec;
  fs::rename(partial, record, ec);
}

std::string RunFolder::path_problem(const std::string& path) {
  // The longest path a run writes below its folder.
  constexpr std::size_t kDeepest = sizeof("/checkpoints/step_000000000/coupling.h5.partial");
  const fs::path absolute = fs::absolute(path);
  for (const auto& part : absolute) {
    if (part.string().size() > NAME_MAX) {
      return "has a name of " + std::to_string(part.string().size()) +
             " characters, more than the file system's " + std::to_string(NAME_MAX);
    }
  }
  if (absolute.string().size() + kDeepest > PATH_MAX) {
    return "is " + std::to_string(absolute.string().size()) +
           " characters long: its files would pass the file system's limit of " +
           std::to_string(PATH_MAX);
  }
  return "";
}

bool RunFolder::prepare_fresh_run(const std::string& scene_path, bool overwrite) {
  if (holds_resumable_run() && !overwrite) {
    spdlog::error(
        "run folder '{}' holds a previous run: resume it with --restart {}/checkpoints/"
        "latest.yaml, choose another folder with --output, or replace it with --overwrite",
        path_, path_);
    return false;
  }
  if (holds_previous_run() || holds_resumable_run()) {
    if (!holds_resumable_run()) {
      spdlog::info(
          "run folder '{}' holds a run that stopped before its first checkpoint: its "
          "files are replaced",
          path_);
    }
    const auto kept = clear_previous_run();
    if (!kept.empty()) {
      spdlog::warn(
          "run folder '{}': {} file(s) under frames/ or checkpoints/ that cosim has no "
          "record of writing are kept (for example '{}')",
          path_, kept.size(), kept.front());
    }
  }
  if (holds_foreign("scene.yaml") &&
      fs::absolute(scene_path) != fs::absolute(fs::path(path_) / "scene.yaml")) {
    spdlog::error(
        "run folder '{}' holds a scene.yaml that cosim did not write; the run would "
        "replace it with its copy of '{}': choose another folder with --output",
        path_, scene_path);
    return false;
  }
  return true;
}

void RunFolder::say_last_checkpoint() const {
  if (holds_resumable_run()) {
    spdlog::error(
        "the run stopped; resume it from its last complete checkpoint: cosim --restart {}",
        (fs::path(path_) / "checkpoints" / "latest.yaml").string());
  } else {
    spdlog::error(
        "the run stopped before its first checkpoint: there is none to resume from; "
        "run the scene again (into the same folder) to start afresh");
  }
}

}  // namespace cosim::orchestrator
