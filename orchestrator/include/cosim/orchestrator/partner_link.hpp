// The orchestrator's view of one partner: its process and its channel. Every wait for a reply
// watches the process too, so a partner that dies, hangs or answers out of turn becomes a
// PartnerFault that names it, instead of a hang.
#pragma once

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "cosim/orchestrator/partner_process.hpp"
#include "cosim/protocol/transport.hpp"

namespace cosim::orchestrator {

namespace v1 = ::cosim::v1;

class PartnerFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PartnerLink {
 public:
  PartnerLink(v1::Role role, std::string executable, protocol::Channel channel,
              PartnerProcess process, std::chrono::milliseconds timeout);

  // Waits for Hello; refuses (with an Error to the partner) a wrong role, protocol version or
  // session token.
  void handshake(const std::string& session_token);

  void send(v1::Envelope request);
  // Waits for the reply to the last request. `what` names the request for messages.
  v1::Envelope await(v1::Envelope::BodyCase expected, const std::string& what);
  v1::Envelope request(v1::Envelope request, v1::Envelope::BodyCase expected,
                       const std::string& what);

  // Orderly end: Shutdown, wait for the reply and the exit.
  void shutdown(const std::string& reason);
  // Abnormal end: tell the partner (if it still listens) and stop the process.
  void abort(const std::string& reason);

  void set_step(std::uint64_t step) { step_ = step; }
  void set_last_completed(std::uint64_t step, bool any) {
    last_completed_ = step;
    any_completed_ = any;
  }

  // "fluid partner 'mock_fluid' (pid 123)"
  std::string describe() const;
  const std::string& code_name() const { return code_name_; }
  const std::string& code_version() const { return code_version_; }
  v1::Role role() const { return role_; }

 private:
  [[noreturn]] void fault(const std::string& what_happened);
  std::string where() const;  // " during step N (last completed step M)"

  v1::Role role_;
  std::string executable_;
  std::string code_name_;
  std::string code_version_;
  protocol::Channel channel_;
  PartnerProcess process_;
  std::chrono::milliseconds timeout_;
  std::uint64_t step_ = 0;
  std::uint64_t last_completed_ = 0;
  bool any_completed_ = false;
  bool in_step_ = false;
};

}  // namespace cosim::orchestrator
