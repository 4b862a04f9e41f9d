// Fuzzes the envelope decoder and every validator on the bytes a partner or cosim could be
// sent: the regression corpus first, then seeded random frames near valid ones for the given
// time. A refusal (ProtocolError) is the right answer; any other exception, or a crash, is a
// finding: the input is saved under --save (a crash's by the signal handler) for the corpus.
//   envelope_fuzz --seconds 30 --seed 1 --corpus tests/fuzz/corpus --save /tmp/findings
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <google/protobuf/stubs/logging.h>

#include "cosim/protocol/validate.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace cosim;
namespace v1 = ::cosim::v1;

// The input being tried, for the crash handler (which may only call async-signal-safe code).
std::string current;
char crash_path[4096] = "";

extern "C" void on_crash(int signal_number) {
  if (crash_path[0] != '\0') {
    const int fd = open(crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      (void)!write(fd, current.data(), current.size());
      close(fd);
    }
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

// What cosim and the partners do with a frame they are sent.
void exercise(const std::string& bytes) {
  const v1::Envelope e = protocol::decode(bytes.data(), bytes.size(), 1 << 20);
  for (unsigned dimension : {2u, 3u}) {
    try {
      switch (e.body_case()) {
        case v1::Envelope::kAdvance:
          protocol::validate_advance_request(e.advance(), dimension);
          break;
        case v1::Envelope::kAdvanceReply:
          protocol::validate_advance_reply(e.advance_reply(), e.advance_reply().step(), 0.0);
          protocol::validate_solid_state_or_none(e.advance_reply().solids(), dimension);
          protocol::validate_solid_forces(e.advance_reply().forces(), dimension);
          break;
        case v1::Envelope::kInit:
          protocol::validate_solid_state_or_none(e.init().solids(), dimension);
          break;
        default:
          (void)protocol::body_name(e);
      }
    } catch (const protocol::ProtocolError&) {
      // refused: the right answer
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Invalid UTF-8 in fuzzed strings is expected; protobuf would log every one.
  google::protobuf::SetLogHandler(
      [](google::protobuf::LogLevel, const char*, int, const std::string&) {});
  double seconds = 10.0;
  std::uint64_t seed = 1;
  std::string corpus_dir, save_dir = ".";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--seconds")
      seconds = std::stod(value);
    else if (flag == "--seed")
      seed = std::stoull(value);
    else if (flag == "--corpus")
      corpus_dir = value;
    else if (flag == "--save")
      save_dir = value;
    else {
      std::cerr << "envelope_fuzz: unknown option " << flag << '\n';
      return 64;
    }
  }
  std::filesystem::create_directories(save_dir);
  std::snprintf(crash_path, sizeof crash_path, "%s/crash-envelope-seed%llu", save_dir.c_str(),
                static_cast<unsigned long long>(seed));
  for (int s : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) std::signal(s, on_crash);

  std::size_t tried = 0, refused = 0, findings = 0;
  auto attempt = [&](const std::string& bytes) {
    current = bytes;
    ++tried;
    try {
      exercise(bytes);
    } catch (const protocol::ProtocolError&) {
      ++refused;
    } catch (const std::exception& e) {
      ++findings;
      const std::string path = save_dir + "/finding-envelope-" + std::to_string(tried);
      std::ofstream(path, std::ios::binary) << bytes;
      std::cerr << "envelope_fuzz: " << e.what() << " (input saved to " << path << ")\n";
    }
  };
  for (const auto& input : fuzz::corpus(corpus_dir)) attempt(input);
  const std::size_t from_corpus = tried;
  fuzz::MessageSource source(seed);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    for (int k = 0; k < 256; ++k) attempt(source.frame(source.pick(2) == 0 ? 2 : 3));
  }
  std::cout << "envelope_fuzz: " << tried << " inputs (" << from_corpus << " from the corpus), "
            << refused << " refused, " << findings << " findings\n";
  return findings == 0 ? 0 : 1;
}
