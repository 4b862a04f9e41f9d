// A partner solver running as a child process of the orchestrator, in its own process group
// (so a Ctrl-C reaches only the orchestrator, which then stops the partners in order) and
// killed by the kernel if the orchestrator dies.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cosim::orchestrator {

class PartnerProcess {
 public:
  PartnerProcess() = default;
  // Starts `program` with `arguments` and `environment` added to the orchestrator's own.
  // Throws std::runtime_error when the program cannot be started.
  static PartnerProcess start(const std::string& program, const std::vector<std::string>& arguments,
                              const std::map<std::string, std::string>& environment);

  PartnerProcess(PartnerProcess&& other) noexcept;
  PartnerProcess& operator=(PartnerProcess&& other) noexcept;
  PartnerProcess(const PartnerProcess&) = delete;
  ~PartnerProcess();  // stops the child if it still runs

  pid_t pid() const { return pid_; }

  // Non-blocking: true once the child has exited (the status is then recorded).
  bool has_exited();
  // "exited with status 3", "was killed by signal 9 (Killed)".
  std::string exit_description() const;
  std::optional<int> exit_code() const;

  // Waits up to `grace` for a voluntary exit, then SIGTERM, then SIGKILL. Always reaps.
  void stop(std::chrono::milliseconds grace);

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Finds an executable: a path with a '/' is taken relative to `base_dir`; a bare name is
// looked up beside the running cosim binary, then on PATH.
std::string resolve_executable(const std::string& name, const std::string& base_dir);

}  // namespace cosim::orchestrator
