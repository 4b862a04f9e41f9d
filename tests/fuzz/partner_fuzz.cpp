// Poses as cosim to a partner executable (isph, dem or any other) and sends it what cosim
// never would: after an honest handshake and Init, seeded random requests near valid ones and
// mutated frames. Each must be answered (a reply or an Error), or end the partner with one of
// its documented exit codes; a partner killed by a signal, or silent for the timeout, is a
// finding, and the input that did it is saved under --save. The corpus (--corpus) is sent
// first.
//   partner_fuzz --partner build/bin/isph --role fluid --scene SCENE --seconds 30 --seed 1
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <google/protobuf/stubs/logging.h>

#include "cosim/protocol/transport.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace cosim;
namespace fs = std::filesystem;
namespace v1 = ::cosim::v1;
using namespace std::chrono_literals;

constexpr auto kReplyTimeout = 10s;

struct Options {
  std::string partner, role = "fluid", scene, save = ".", corpus;
  double seconds = 10.0;
  std::uint64_t seed = 1;
};

class Partner {
 public:
  Partner(const Options& o, const fs::path& folder, int serial) {
    std::string endpoint = "ipc://";
    endpoint += (folder / ("partner" + std::to_string(serial))).string();
    channel_.emplace(protocol::Channel::bind(endpoint, 1 << 24));
    pid_ = fork();
    if (pid_ == 0) {
      // In the temporary folder, whatever paths it is sent; its log beside them.
      if (chdir(folder.c_str()) != 0) _exit(126);
      const std::string log = (folder / "partner.log").string();
      if (!freopen(log.c_str(), "a", stderr)) _exit(126);
      setenv("COSIM_ROLE", o.role.c_str(), 1);
      setenv("COSIM_ENDPOINT", endpoint.c_str(), 1);
      setenv("COSIM_SESSION_TOKEN", "0123456789abcdef0123456789abcdef", 1);
      setenv("COSIM_TIMEOUT_S", "5", 1);
      setenv("OMP_NUM_THREADS", "1", 1);
      execl(o.partner.c_str(), o.partner.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~Partner() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  protocol::Channel& channel() { return *channel_; }

  // Exited (status kept) or still running.
  bool exited() {
    if (!exited_ && waitpid(pid_, &status_, WNOHANG) == pid_) exited_ = true;
    return exited_;
  }
  int status() const { return status_; }

  // The next message, or nullopt after the timeout or when the partner exits.
  std::optional<v1::Envelope> await() {
    try {
      return channel_->receive(kReplyTimeout, [&] {
        if (exited()) throw std::runtime_error("exited");
      });
    } catch (const std::runtime_error&) {
      return std::nullopt;
    }
  }

 private:
  std::optional<protocol::Channel> channel_;
  pid_t pid_ = -1;
  int status_ = 0;
  bool exited_ = false;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Handshake and Init as cosim does them. Returns false (and says why) if the partner does not
// get that far: the fuzzer cannot run against it.
bool start(Partner& p, const Options& o, const std::string& scene_text, const fs::path& out) {
  auto hello = p.await();
  if (!hello || !hello->has_hello()) {
    std::cerr << "partner_fuzz: " << o.partner << " sent no Hello\n";
    return false;
  }
  p.channel().admit_last_sender();
  v1::Envelope welcome;
  welcome.mutable_welcome()->set_protocol_version(protocol::kProtocolVersion);
  p.channel().send(welcome);
  v1::Envelope init;
  init.mutable_init()->set_scene_path(o.scene);
  init.mutable_init()->set_scene_yaml(scene_text);
  init.mutable_init()->set_output_dir(out.string());
  init.mutable_init()->set_threads(1);
  p.channel().send(init);
  auto reply = p.await();
  if (!reply || !reply->has_init_reply()) {
    std::cerr << "partner_fuzz: " << o.partner << " did not answer Init"
              << (reply && reply->has_error() ? ": " + reply->error().text() : std::string())
              << '\n';
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Invalid UTF-8 in fuzzed strings is expected; protobuf would log every one.
  google::protobuf::SetLogHandler(
      [](google::protobuf::LogLevel, const char*, int, const std::string&) {});
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--partner")
      o.partner = value;
    else if (flag == "--role")
      o.role = value;
    else if (flag == "--scene")
      o.scene = value;
    else if (flag == "--seconds")
      o.seconds = std::stod(value);
    else if (flag == "--seed")
      o.seed = std::stoull(value);
    else if (flag == "--save")
      o.save = value;
    else if (flag == "--corpus")
      o.corpus = value;
    else {
      std::cerr << "partner_fuzz: unknown option " << flag << '\n';
      return 64;
    }
  }
  o.partner = fs::absolute(o.partner).string();  // the partner runs in the temporary folder
  const std::string scene_text = read_file(o.scene);
  char pattern[] = "/tmp/cosim-fuzz-XXXXXX";
  if (!mkdtemp(pattern)) return 70;
  const fs::path folder = pattern;
  fs::create_directories(folder / "frames");
  fs::create_directories(o.save);
  const unsigned dimension = scene_text.find("dimension: 3") != std::string::npos ? 3 : 2;

  fuzz::MessageSource source(o.seed);
  const std::vector<std::string> inputs = fuzz::corpus(o.corpus);
  std::size_t next_input = 0;
  std::size_t sent = 0, answered = 0, restarts = 0, findings = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
  for (int serial = 0; std::chrono::steady_clock::now() < end && findings == 0; ++serial) {
    Partner partner(o, folder, serial);
    if (!start(partner, o, scene_text, folder / "frames")) {
      fs::remove_all(folder);
      return 2;
    }
    ++restarts;
    while (std::chrono::steady_clock::now() < end) {
      // The corpus first (an input that parses is sent as an envelope, renumbered), then mostly
      // whole envelopes (the transport numbers them, so they reach the validators), sometimes
      // mutated frames.
      bool raw = false;
      std::string bytes;
      v1::Envelope envelope;
      if (next_input < inputs.size()) {
        bytes = inputs[next_input++];
        raw = !envelope.ParseFromString(bytes);
      } else {
        raw = source.pick(4) == 0;
        if (raw)
          bytes = source.frame(dimension);
        else
          envelope = source.envelope(dimension);
      }
      if (!raw && envelope.body_case() == v1::Envelope::kShutdown) continue;
      try {
        if (raw)
          partner.channel().send_raw(bytes);
        else
          partner.channel().send(envelope);
      } catch (const protocol::ProtocolError&) {
        break;  // its connection is gone: it exited
      }
      ++sent;
      if (!raw) bytes = envelope.SerializeAsString();
      const auto reply = partner.await();
      if (reply) {
        ++answered;
        continue;
      }
      // A closed connection can be seen before the exit it comes from.
      for (int i = 0; i < 40 && !partner.exited(); ++i) std::this_thread::sleep_for(50ms);
      std::string finding;
      if (!partner.exited()) {
        finding = "no answer within " + std::to_string(kReplyTimeout.count()) + " s";
      } else if (WIFSIGNALED(partner.status())) {
        finding = "killed by signal " + std::to_string(WTERMSIG(partner.status()));
      } else if (WEXITSTATUS(partner.status()) > 4) {
        finding = "exit status " + std::to_string(WEXITSTATUS(partner.status()));
      }
      if (!finding.empty()) {
        ++findings;
        const std::string path = o.save + "/finding-" + o.role + "-" + std::to_string(sent);
        std::ofstream(path, std::ios::binary) << bytes;
        std::cerr << "partner_fuzz: " << o.partner << ": " << finding << " (input saved to " << path
                  << ")\n";
      }
      break;  // start a fresh partner
    }
  }
  fs::remove_all(folder);
  std::cout << "partner_fuzz: " << o.partner << ": " << sent << " requests, " << answered
            << " answered, " << restarts << " partner starts, " << findings << " findings\n";
  return findings == 0 ? 0 : 1;
}
