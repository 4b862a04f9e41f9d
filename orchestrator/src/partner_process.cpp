#include "cosim/orchestrator/partner_process.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

namespace cosim::orchestrator {

namespace fs = std::filesystem;

std::string resolve_executable(const std::string& name, const std::string& base_dir) {
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) {
    fs::path p = fs::path(name).is_absolute() ? fs::path(name) : fs::path(base_dir) / name;
    if (executable(p)) return fs::absolute(p).lexically_normal().string();
    throw std::runtime_error("executable '" + name + "' (" + p.string() +
                             ") does not exist or is not executable");
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && executable(self.parent_path() / name)) return (self.parent_path() / name).string();
  if (const char* path = std::getenv("PATH")) {
    std::string dirs = path;
    std::size_t start = 0;
    while (start <= dirs.size()) {
      const std::size_t end = dirs.find(':', start);
      const std::string dir =
          dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!dir.empty() && executable(fs::path(dir) / name)) return (fs::path(dir) / name).string();
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  throw std::runtime_error("executable '" + name + "' was found neither beside cosim (" +
                           (ec ? std::string("?") : self.parent_path().string()) + ") nor on PATH");
}

PartnerProcess PartnerProcess::start(const std::string& program,
                                     const std::vector<std::string>& arguments,
                                     const std::map<std::string, std::string>& environment) {
  std::vector<std::string> argv_storage{program};
  argv_storage.insert(argv_storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: die with the orchestrator; own process group so terminal signals skip us.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    setpgid(0, 0);
    for (const auto& [key, value] : environment) setenv(key.c_str(), value.c_str(), 1);
    // The partners take turns (serial scheme) or wait on each other's messages: OpenMP threads
    // that spin while their partner computes take its cores (measured: a coupling step of the
    // glass-bead dam break 29 % slower on 2 cores). A user's own setting is kept.
    setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
    execv(program.c_str(), argv.data());
    const std::string message =
        "cosim: cannot execute '" + program + "': " + std::strerror(errno) + "\n";
    [[maybe_unused]] auto written = write(STDERR_FILENO, message.data(), message.size());
    _exit(127);
  }
  setpgid(pid, pid);  // also from the parent, so there is no race with the child's own call
  PartnerProcess process;
  process.pid_ = pid;
  return process;
}

PartnerProcess::PartnerProcess(PartnerProcess&& other) noexcept
    : pid_(other.pid_), status_(other.status_) {
  other.pid_ = -1;
}

PartnerProcess& PartnerProcess::operator=(PartnerProcess&& other) noexcept {
  if (this != &other) {
    if (pid_ > 0 && !status_) stop(std::chrono::milliseconds(0));
    pid_ = other.pid_;
    status_ = other.status_;
    other.pid_ = -1;
  }
  return *this;
}

PartnerProcess::~PartnerProcess() {
  if (pid_ > 0 && !status_) stop(std::chrono::milliseconds(0));
}

bool PartnerProcess::has_exited() {
  if (status_) return true;
  if (pid_ <= 0) return true;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    status_ = status;
    return true;
  }
  return false;
}

std::optional<int> PartnerProcess::exit_code() const {
  if (status_ && WIFEXITED(*status_)) return WEXITSTATUS(*status_);
  return std::nullopt;
}

std::string PartnerProcess::exit_description() const {
  if (!status_) return "is still running";
  if (WIFEXITED(*status_)) return "exited with status " + std::to_string(WEXITSTATUS(*status_));
  if (WIFSIGNALED(*status_)) {
    const int sig = WTERMSIG(*status_);
    return "was killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "ended with wait status " + std::to_string(*status_);
}

void PartnerProcess::stop(std::chrono::milliseconds grace) {
  if (pid_ <= 0 || has_exited()) return;
  using clock = std::chrono::steady_clock;
  auto wait_until = [this](clock::time_point deadline) {
    while (clock::now() < deadline) {
      if (has_exited()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return has_exited();
  };
  if (wait_until(clock::now() + grace)) return;
  kill(-pid_, SIGTERM);  // the whole group: a partner's own children go too
  kill(pid_, SIGTERM);
  if (wait_until(clock::now() + std::chrono::seconds(2))) return;
  kill(-pid_, SIGKILL);
  kill(pid_, SIGKILL);
  int status = 0;
  if (waitpid(pid_, &status, 0) == pid_) status_ = status;
}

}  // namespace cosim::orchestrator
