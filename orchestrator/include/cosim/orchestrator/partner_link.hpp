// The orchestrator's view of one partner: its process and its channel. Every wait for a reply
// watches the process too, so a partner that dies, hangs or answers out of turn becomes a
// PartnerFault that names it, instead of a hang.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/orchestrator/partner_process.hpp"
#include "cosim/protocol/transport.hpp"

namespace cosim::orchestrator {

namespace v1 = ::cosim::v1;

class PartnerFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A stop signal came while cosim waited on a partner that did not answer within the grace.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PartnerLink {
 public:
  PartnerLink(v1::Role role, std::string executable, protocol::Channel channel,
              PartnerProcess process, std::chrono::milliseconds timeout);

  // Waits for a Hello with this run's session token (refusing and ignoring every other
  // message meanwhile), then admits its sender as the only peer of the channel and refuses
  // (with an Error to the partner, and a fault) a wrong role or protocol version.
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

  // The other partner, whose process every wait on this one watches too: a partner that dies
  // while cosim waits on the other is noticed within a poll slice, not after the timeout.
  void watch_also(PartnerLink* sibling) { sibling_ = sibling; }
  // A fault naming the partner if its process has exited (unless it was shut down).
  void check_alive();
  // The count of stop signals received (SIGINT, SIGTERM). Once it is non-zero, a wait on this
  // partner lasts at most kSignalGrace more (the step may still finish and be checkpointed);
  // a second signal ends it at once. Either throws RunInterrupted.
  void watch_signals(const std::atomic<int>* count) { signals_ = count; }
  static constexpr std::chrono::seconds kSignalGrace{2};

  // A fault naming the partner: what it sent that cannot be used.
  [[noreturn]] void invalid_data(const std::string& detail);
  // Its max_stable_dt, refused unless positive (+inf: no limit).
  double checked_stable_dt(double max_stable_dt);

  // "fluid partner 'mock_fluid' (pid 123)"
  std::string describe() const;
  const std::string& code_name() const { return code_name_; }
  const std::string& code_version() const { return code_version_; }
  // Whether its Hello announced the capability.
  bool offers(const std::string& capability) const;
  v1::Role role() const { return role_; }

 private:
  [[noreturn]] void fault(const std::string& what_happened);
  void watch();  // between poll slices of every wait: both processes, and stop signals
  v1::Envelope await_hello(const std::string& session_token);
  void send_refusal(v1::Error::Code code, const std::string& text);
  std::string where() const;  // " during step N (last completed step M)"

  v1::Role role_;
  std::string executable_;
  std::string code_name_;
  std::string code_version_;
  std::vector<std::string> capabilities_;
  protocol::Channel channel_;
  PartnerProcess process_;
  std::chrono::milliseconds timeout_;
  std::uint64_t step_ = 0;
  std::uint64_t last_completed_ = 0;
  bool any_completed_ = false;
  bool in_step_ = false;
  bool finished_ = false;  // shut down or aborted: its exit is expected
  PartnerLink* sibling_ = nullptr;
  const std::atomic<int>* signals_ = nullptr;
  std::optional<std::chrono::steady_clock::time_point> signal_seen_;
};

}  // namespace cosim::orchestrator
