#include "cosim/orchestrator/partner_link.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>
#include <thread>

#include <spdlog/spdlog.h>

namespace cosim::orchestrator {

using protocol::ProtocolError;

PartnerLink::PartnerLink(v1::Role role, std::string executable, protocol::Channel channel,
                         PartnerProcess process, std::chrono::milliseconds timeout)
    : role_(role),
      executable_(std::move(executable)),
      code_name_(std::filesystem::path(executable_).filename().string()),
      channel_(std::move(channel)),
      process_(std::move(process)),
      timeout_(timeout) {}

std::string PartnerLink::describe() const {
  std::ostringstream out;
  out << protocol::role_name(role_) << " partner '" << code_name_ << "' (pid " << process_.pid()
      << ")";
  return out.str();
}

std::string PartnerLink::where() const {
  if (!in_step_) return "";
  std::string text = " during step " + std::to_string(step_);
  text += any_completed_ ? " (last completed step " + std::to_string(last_completed_) + ")"
                         : " (no step completed)";
  return text;
}

void PartnerLink::fault(const std::string& what_happened) {
  throw PartnerFault(describe() + " " + what_happened + where());
}

void PartnerLink::check_alive() {
  if (!finished_ && process_.has_exited()) fault(process_.exit_description());
}

void PartnerLink::watch() {
  check_alive();
  if (sibling_) sibling_->check_alive();
  if (!signals_ || signals_->load() == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (!signal_seen_) signal_seen_ = now;
  if (signals_->load() > 1 || now - *signal_seen_ > kSignalGrace) {
    throw RunInterrupted(describe() + " had not answered" + where() + " within " +
                         std::to_string(kSignalGrace.count()) +
                         " s of the stop signal: the run stops without a new checkpoint");
  }
}

void PartnerLink::invalid_data(const std::string& detail) {
  fault("sent invalid coupling data: " + detail);
}

double PartnerLink::checked_stable_dt(double max_stable_dt) {
  if (!(max_stable_dt > 0.0)) {
    std::ostringstream text;
    text << "max_stable_dt is " << max_stable_dt << " s; it must be positive (+inf for no limit)";
    invalid_data(text.str());
  }
  return max_stable_dt;
}

void PartnerLink::handshake(const std::string& session_token) {
  channel_.on_foreign_message([this](std::uint64_t dropped) {
    spdlog::warn(
        "{}: dropped a message from another connection on its coupling socket ({} so "
        "far); only the partner that presented the session token is read",
        describe(), dropped);
  });
  const v1::Envelope hello = await_hello(session_token);
  // The token is this run's: the speaker is the partner, and the only one heard from now on.
  channel_.admit_last_sender();
  const auto& h = hello.hello();
  if (!h.code_name().empty()) code_name_ = h.code_name();
  code_version_ = h.code_version();
  capabilities_.assign(h.capabilities().begin(), h.capabilities().end());
  auto refuse = [&](v1::Error::Code code, const std::string& text) {
    send_refusal(code, text);
    fault("was refused at Hello: " + text);
  };
  if (h.protocol_version() != protocol::kProtocolVersion) {
    refuse(v1::Error::CODE_VERSION_MISMATCH,
           "it speaks protocol version " + std::to_string(h.protocol_version()) +
               ", cosim speaks " + std::to_string(protocol::kProtocolVersion));
  }
  if (h.role() != role_) {
    refuse(v1::Error::CODE_UNEXPECTED, "it announced role '" + protocol::role_name(h.role()) +
                                           "' but was started as '" + protocol::role_name(role_) +
                                           "'");
  }
  v1::Envelope welcome;
  welcome.mutable_welcome()->set_protocol_version(protocol::kProtocolVersion);
  welcome.mutable_welcome()->set_orchestrator_version(COSIM_VERSION);
  send(std::move(welcome));
}

bool PartnerLink::offers(const std::string& capability) const {
  return std::find(capabilities_.begin(), capabilities_.end(), capability) != capabilities_.end();
}

v1::Envelope PartnerLink::await_hello(const std::string& session_token) {
  // Until a Hello carries this run's token, any local process may be the one speaking: what it
  // sends is refused or ignored, never fatal. The partner's own process is watched meanwhile,
  // and what the last refusal said is part of the fault if it exits or stays silent.
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  std::string refused;
  while (true) {
    const std::string context =
        refused.empty() ? "" : " (before that, cosim refused " + refused + ")";
    const auto left = std::max(std::chrono::milliseconds(0),
                               std::chrono::duration_cast<std::chrono::milliseconds>(
                                   deadline - std::chrono::steady_clock::now()));
    std::optional<v1::Envelope> message;
    try {
      message = channel_.receive(left, [&] {
        if (process_.has_exited()) fault(process_.exit_description() + context);
        watch();
      });
    } catch (const ProtocolError& e) {
      refused = std::string("a message that does not decode: ") + e.what();
      spdlog::warn("{}: ignored {} on its coupling socket", describe(), refused);
      continue;
    }
    if (!message) {
      if (process_.has_exited()) fault(process_.exit_description() + context);
      std::ostringstream text;
      text << "sent no Hello within " << timeout_.count() / 1000.0 << " s (coupling.timeout)"
           << context;
      fault(text.str());
    }
    if (message->has_hello() && message->hello().session_token() == session_token) {
      return *message;
    }
    refused = message->has_hello()
                  ? std::string("a Hello whose session token does not match this run's")
                  : "a '" + protocol::body_name(*message) + "' message before any Hello";
    spdlog::warn("{}: a connection on its coupling socket sent {}; refused", describe(), refused);
    send_refusal(v1::Error::CODE_BAD_TOKEN, refused);
  }
}

void PartnerLink::send_refusal(v1::Error::Code code, const std::string& text) {
  try {
    channel_.send(protocol::make_error(code, "cosim refused the connection: " + text),
                  std::chrono::seconds(1));
  } catch (const std::exception&) {
    // The sender is gone already; what matters is said by the caller.
  }
}

void PartnerLink::send(v1::Envelope request) {
  if (request.has_advance()) {
    step_ = request.advance().step();
    in_step_ = true;
  }
  try {
    channel_.send(std::move(request), timeout_);
  } catch (const ProtocolError& e) {
    if (process_.has_exited()) fault(process_.exit_description());
    fault(std::string("could not be sent a request: ") + e.what());
  }
}

v1::Envelope PartnerLink::await(v1::Envelope::BodyCase expected, const std::string& what) {
  std::optional<v1::Envelope> reply;
  try {
    reply = channel_.receive(timeout_, [this] { watch(); });
  } catch (const ProtocolError& e) {
    if (e.code() == v1::Error::CODE_IO) {
      // The connection closed: a partner that is exiting says more than the socket does.
      for (int i = 0; i < 20 && !process_.has_exited(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (process_.has_exited()) fault(process_.exit_description());
      fault(std::string("is running but ") + e.what() + "; it most likely sent a larger one");
    }
    fault(std::string("sent a message cosim cannot read: ") + e.what());
  }
  if (!reply) {
    // It may have died right at the deadline; say so rather than "hung".
    if (process_.has_exited()) fault(process_.exit_description());
    std::ostringstream text;
    text << "sent no reply to '" << what << "' within " << timeout_.count() / 1000.0
         << " s (coupling.timeout)";
    fault(text.str());
  }
  if (reply->has_error()) {
    const auto& e = reply->error();
    fault("reported an error: " + e.text());
  }
  if (reply->body_case() != expected) {
    fault("answered '" + what + "' with a '" + protocol::body_name(*reply) + "' message");
  }
  return *reply;
}

v1::Envelope PartnerLink::request(v1::Envelope request, v1::Envelope::BodyCase expected,
                                  const std::string& what) {
  send(std::move(request));
  return await(expected, what);
}

void PartnerLink::shutdown(const std::string& reason) {
  in_step_ = false;
  finished_ = true;
  v1::Envelope message;
  message.mutable_shutdown()->set_reason(reason);
  try {
    request(std::move(message), v1::Envelope::kShutdownReply, "Shutdown");
  } catch (const PartnerFault&) {
    process_.stop(std::chrono::milliseconds(0));
    throw;
  }
  process_.stop(std::chrono::seconds(5));
}

void PartnerLink::abort(const std::string& reason) {
  finished_ = true;
  if (!process_.has_exited()) {
    try {
      channel_.send(
          protocol::make_error(v1::Error::CODE_UNEXPECTED, "run stopped: " + reason, step_),
          std::chrono::milliseconds(200));
    } catch (const std::exception&) {
      // Nobody listens any more; stop() below ends it regardless.
    }
  }
  process_.stop(std::chrono::seconds(2));
}

}  // namespace cosim::orchestrator
