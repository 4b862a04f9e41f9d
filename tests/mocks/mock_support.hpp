// Shared by the C++ mock partners: fault injection from the command line and scene loading.
// The mocks stand in for the real solvers in integration and fault tests; their physics is
// simple enough to have a closed-form answer.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "cosim/common/scene.hpp"
#include "cosim/common/scene_sections.hpp"
#include "cosim/protocol/partner.hpp"

namespace cosim::mocks {

namespace v1 = ::cosim::v1;

// --exit-at-step N, --hang-at-step N, --nan-at-step N, --error-at-step N,
// --oversize-at-step N (a reply of about 2 MB), --protocol-version V, --token T, --max-dt S; and
// MOCK_SOLID_EXIT_AT_STEP=N in the environment (for a resumed run, whose scene cannot change)
struct MockFaults {
  std::optional<std::uint64_t> exit_at, hang_at, nan_at, error_at, oversize_at;
  std::optional<std::uint32_t> protocol_version;
  std::optional<std::string> token;
  double max_dt = std::numeric_limits<double>::infinity();

  static MockFaults parse(int argc, char** argv) {
    MockFaults f;
    if (const char* at = std::getenv("MOCK_SOLID_EXIT_AT_STEP");
        at && std::string(argv[0]).find("mock_solid") != std::string::npos) {
      f.exit_at = std::stoull(at);
    }
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      const std::string value = argv[i + 1];
      if (flag == "--exit-at-step")
        f.exit_at = std::stoull(value);
      else if (flag == "--hang-at-step")
        f.hang_at = std::stoull(value);
      else if (flag == "--nan-at-step")
        f.nan_at = std::stoull(value);
      else if (flag == "--error-at-step")
        f.error_at = std::stoull(value);
      else if (flag == "--oversize-at-step")
        f.oversize_at = std::stoull(value);
      else if (flag == "--protocol-version")
        f.protocol_version = static_cast<std::uint32_t>(std::stoul(value));
      else if (flag == "--token")
        f.token = value;
      else if (flag == "--max-dt")
        f.max_dt = std::stod(value);
      else {
        std::cerr << argv[0] << ": unknown option " << flag << '\n';
        std::exit(64);
      }
    }
    return f;
  }

  // Called at the start of every Advance.
  void before_step(std::uint64_t step) const {
    if (exit_at && step == *exit_at) std::_Exit(3);
    if (hang_at && step == *hang_at) {
      while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    if (error_at && step == *error_at) {
      throw protocol::PartnerFailure(v1::Error::CODE_NUMERICAL,
                                     "mock failure injected at step " + std::to_string(step));
    }
  }

  // Called on every Advance reply.
  void after_step(std::uint64_t step, v1::AdvanceReply& reply) const {
    if (oversize_at && step == *oversize_at) {
      reply.add_stats()->set_name(std::string(2000000, 'x'));
    }
  }

  void announce(protocol::PartnerIdentity& identity) const {
    identity.announced_protocol_version = protocol_version;
    identity.announced_session_token = token;
  }
};

inline double sphere_volume(double d) {
  return M_PI * d * d * d / 6.0;
}

}  // namespace cosim::mocks
