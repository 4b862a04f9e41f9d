// The solver side of the protocol: connect to the orchestrator, say Hello, then answer its
// requests by calling a PartnerHandler until Shutdown. A solver executable implements the
// handler as a thin adapter from messages to its library; it never touches ZeroMQ.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "cosim/protocol/codec.hpp"

namespace cosim::protocol {

// Thrown by a handler to refuse a request; the code and text go back in an Error.
class PartnerFailure : public std::runtime_error {
 public:
  PartnerFailure(v1::Error::Code code, const std::string& text)
      : std::runtime_error(text), code_(code) {}
  v1::Error::Code code() const { return code_; }

 private:
  v1::Error::Code code_;
};

class PartnerHandler {
 public:
  virtual ~PartnerHandler() = default;
  virtual v1::InitReply init(const v1::InitRequest& request) = 0;
  virtual v1::AdvanceReply advance(const v1::AdvanceRequest& request) = 0;
  virtual v1::CheckpointReply checkpoint(const v1::CheckpointRequest& request) = 0;
  virtual v1::RestoreReply restore(const v1::RestoreRequest& request) = 0;
};

// How the orchestrator told this process to reach it (environment variables, see
// docs/protocol.md): COSIM_ROLE, COSIM_ENDPOINT, COSIM_SESSION_TOKEN, COSIM_TIMEOUT_S,
// COSIM_CURVE_KEYFILE (optional), COSIM_MAX_MESSAGE_BYTES (optional).
struct PartnerEnvironment {
  v1::Role role = v1::ROLE_UNSPECIFIED;
  std::string endpoint;
  std::string session_token;
  std::chrono::milliseconds timeout{30000};
  std::string curve_keyfile;
  std::size_t max_message_bytes = kDefaultMaxMessageBytes;

  // Throws std::runtime_error naming the missing or malformed variable.
  static PartnerEnvironment from_environment();
};

struct PartnerIdentity {
  v1::Role role = v1::ROLE_UNSPECIFIED;
  std::string code_name;
  std::string code_version;
  std::vector<std::string> capabilities;
  // Test hooks: announce another protocol version or token than the real ones.
  std::optional<std::uint32_t> announced_protocol_version;
  std::optional<std::string> announced_session_token;
};

// Exit codes of serve_partner, also the process exit codes of the solver executables.
enum PartnerExit : int {
  kPartnerDone = 0,              // orderly Shutdown
  kPartnerFailed = 2,            // a request failed; an Error was sent
  kPartnerRefused = 3,           // the orchestrator refused the Hello
  kPartnerLostOrchestrator = 4,  // no message within the timeout, or the orchestrator died
};

// Runs the whole partner session. Never throws; reports on stderr and returns an exit code.
int serve_partner(const PartnerIdentity& identity, PartnerHandler& handler);

}  // namespace cosim::protocol
