#include "cosim/orchestrator/partner_link.hpp"

#include <filesystem>
#include <sstream>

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

void PartnerLink::handshake(const std::string& session_token) {
  const auto hello = await(v1::Envelope::kHello, "Hello");
  const auto& h = hello.hello();
  if (!h.code_name().empty()) code_name_ = h.code_name();
  code_version_ = h.code_version();
  auto refuse = [&](v1::Error::Code code, const std::string& text) {
    try {
      channel_.send(protocol::make_error(code, "cosim refused the connection: " + text),
                    std::chrono::seconds(1));
    } catch (const std::exception&) {
      // The partner is gone already; the fault below says what matters.
    }
    fault("was refused at Hello: " + text);
  };
  if (h.protocol_version() != protocol::kProtocolVersion) {
    refuse(v1::Error::CODE_VERSION_MISMATCH,
           "it speaks protocol version " + std::to_string(h.protocol_version()) +
               ", cosim speaks " + std::to_string(protocol::kProtocolVersion));
  }
  if (h.session_token() != session_token) {
    refuse(v1::Error::CODE_BAD_TOKEN, "its session token does not match this run's");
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
    reply = channel_.receive(timeout_, [this] {
      if (process_.has_exited()) fault(process_.exit_description());
    });
  } catch (const ProtocolError& e) {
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
