// The files of one run folder that this program wrote. cosim keeps a record of them in the
// folder (RECORD_NAME, one path per line, relative to the folder), adds every file that
// appeared under it since the run started (its own, and the partners' frames and checkpoint
// files), and, when a run is replaced, deletes only what the record names: a user's file in
// the folder is never deleted, whatever its name.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace cosim::orchestrator {

class RunFolder {
 public:
  static constexpr const char* kRecordName = ".cosim-files";

  explicit RunFolder(std::string path);

  // Why the files of a run could not be written under `path` (empty when they can): a path
  // too long for the file system would otherwise fail at the first checkpoint, mid-run.
  static std::string path_problem(const std::string& path);

  const std::string& path() const { return path_; }
  // A previous run left a checkpoint to resume from.
  bool holds_resumable_run() const;
  // A previous run of this program wrote here (its record, or a metrics.csv before records).
  bool holds_previous_run() const;
  // `name` (relative) exists and the record does not name it: someone else's file.
  bool holds_foreign(const std::string& name) const;

  // Deletes the files the record names, then the folders that are left empty among theirs.
  // Returns the files that stay under the folders this program writes (frames, checkpoints)
  // because the record does not name them.
  std::vector<std::string> clear_previous_run();

  // Readies the folder for a new run of the scene at `scene_path`: a previous run's output is
  // never mixed with a new one, nor deleted unless `overwrite` (or unless it has no checkpoint
  // to resume), and a file this program did not write is never deleted. Says why and returns
  // false when the run is refused.
  bool prepare_fresh_run(const std::string& scene_path, bool overwrite);
  // Logs where a stopped run can be resumed from, or that it cannot.
  void say_last_checkpoint() const;

  // Remembers the files present now; record_new_files() adds the ones that appear after.
  void take_snapshot();
  // Adds to the record every file under the folder that was not there at the snapshot.
  void record_new_files();

 private:
  std::set<std::string> read_record() const;
  std::set<std::string> files_now() const;

  std::string path_;
  std::set<std::string> before_;
  std::set<std::string> recorded_;
};

}  // namespace cosim::orchestrator
