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
