#include "cosim/protocol/partner.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>

#include "cosim/protocol/transport.hpp"

namespace cosim::protocol {
namespace {

std::string require_env(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') {
    throw std::runtime_error(std::string("environment variable ") + name +
                             " is not set: this program is a coupling partner and is started "
                             "by cosim (see docs/protocol.md)");
  }
  return value;
}

std::optional<CurveClientConfig> read_curve_keyfile(const std::string& path) {
  if (path.empty()) return std::nullopt;
  std::ifstream in(path);
  CurveClientConfig config;
  if (!(in >> config.server_public_key >> config.client.public_key >> config.client.secret_key)) {
    throw std::runtime_error("CURVE key file '" + path +
                             "' must hold three Z85 keys: server public, client public, "
                             "client secret");
  }
  return config;
}

}  // namespace

PartnerEnvironment PartnerEnvironment::from_environment() {
  PartnerEnvironment env;
  const std::string role = require_env("COSIM_ROLE");
  if (role == "fluid") {
    env.role = v1::ROLE_FLUID;
  } else if (role == "solid") {
    env.role = v1::ROLE_SOLID;
  } else {
    throw std::runtime_error("COSIM_ROLE is '" + role + "'; expected 'fluid' or 'solid'");
  }
  env.endpoint = require_env("COSIM_ENDPOINT");
  env.session_token = require_env("COSIM_SESSION_TOKEN");
  const std::string timeout = require_env("COSIM_TIMEOUT_S");
  try {
    env.timeout = std::chrono::milliseconds(static_cast<long>(std::stod(timeout) * 1000.0));
  } catch (const std::exception&) {
    throw std::runtime_error("COSIM_TIMEOUT_S is '" + timeout + "'; expected seconds");
  }
  if (const char* keyfile = std::getenv("COSIM_CURVE_KEYFILE")) env.curve_keyfile = keyfile;
  if (const char* max_bytes = std::getenv("COSIM_MAX_MESSAGE_BYTES")) {
    env.max_message_bytes = std::stoull(max_bytes);
  }
  return env;
}

int serve_partner(const PartnerIdentity& identity, PartnerHandler& handler) {
  const std::string me = role_name(identity.role) + " partner '" + identity.code_name + "'";
  PartnerEnvironment env;
  std::optional<Channel> channel;
  try {
    env = PartnerEnvironment::from_environment();
    if (env.role != identity.role) {
      std::cerr << me << ": started for role '" << role_name(env.role) << "'\n";
      return kPartnerRefused;
    }
    channel.emplace(Channel::connect(env.endpoint, env.max_message_bytes,
                                     read_curve_keyfile(env.curve_keyfile)));
  } catch (const std::exception& e) {
    std::cerr << me << ": " << e.what() << '\n';
    return kPartnerRefused;
  }

  const pid_t parent = getppid();
  // The orchestrator may legitimately be busy with the other partner for a whole step.
  const auto idle_limit = 2 * env.timeout + std::chrono::seconds(5);
  const auto orchestrator_alive = [parent] {
    if (getppid() != parent) throw std::runtime_error("the orchestrator process has exited");
  };

  std::uint64_t current_step = 0;
  try {
    v1::Envelope hello_envelope;
    auto* hello = hello_envelope.mutable_hello();
    hello->set_role(identity.role);
    hello->set_protocol_version(identity.announced_protocol_version.value_or(kProtocolVersion));
    hello->set_code_name(identity.code_name);
    hello->set_code_version(identity.code_version);
    for (const auto& c : identity.capabilities) hello->add_capabilities(c);
    hello->set_session_token(identity.announced_session_token.value_or(env.session_token));
    channel->send(std::move(hello_envelope), env.timeout);

    auto welcome = channel->receive(env.timeout, orchestrator_alive);
    if (!welcome) {
      std::cerr << me << ": no answer to Hello from " << env.endpoint << " within "
                << env.timeout.count() / 1000.0 << " s\n";
      return kPartnerLostOrchestrator;
    }
    if (welcome->has_error()) {
      std::cerr << me << ": the orchestrator refused the connection: " << welcome->error().text()
                << '\n';
      return kPartnerRefused;
    }
    if (!welcome->has_welcome()) {
      std::cerr << me << ": expected Welcome, got '" << body_name(*welcome) << "'\n";
      return kPartnerRefused;
    }

    while (true) {
      std::optional<v1::Envelope> request;
      try {
        request = channel->receive(idle_limit, orchestrator_alive);
      } catch (const ProtocolError& e) {
        channel->send(make_error(
            e.code(), std::string("partner could not read a request: ") + e.what(), current_step));
        continue;
      }
      if (!request) {
        std::cerr << me << ": no request from the orchestrator for "
                  << std::chrono::duration_cast<std::chrono::seconds>(idle_limit).count()
                  << " s; giving up\n";
        return kPartnerLostOrchestrator;
      }
      v1::Envelope reply;
      try {
        switch (request->body_case()) {
          case v1::Envelope::kInit:
            *reply.mutable_init_reply() = handler.init(request->init());
            break;
          case v1::Envelope::kAdvance:
            current_step = request->advance().step();
            *reply.mutable_advance_reply() = handler.advance(request->advance());
            break;
          case v1::Envelope::kCheckpoint:
            *reply.mutable_checkpoint_reply() = handler.checkpoint(request->checkpoint());
            break;
          case v1::Envelope::kRestore:
            *reply.mutable_restore_reply() = handler.restore(request->restore());
            break;
          case v1::Envelope::kShutdown:
            reply.mutable_shutdown_reply();
            channel->send(std::move(reply), env.timeout);
            return kPartnerDone;
          case v1::Envelope::kError:
            std::cerr << me << ": the orchestrator stopped the run: " << request->error().text()
                      << '\n';
            return kPartnerFailed;
          default:
            reply = make_error(v1::Error::CODE_UNEXPECTED,
                               "partner cannot answer a '" + body_name(*request) + "' message",
                               current_step);
        }
      } catch (const PartnerFailure& e) {
        std::cerr << me << ": " << e.what() << '\n';
        channel->send(make_error(e.code(), e.what(), current_step), env.timeout);
        return kPartnerFailed;
      } catch (const ProtocolError& e) {
        std::cerr << me << ": " << e.what() << '\n';
        channel->send(make_error(e.code(), e.what(), current_step), env.timeout);
        return kPartnerFailed;
      } catch (const std::exception& e) {
        std::cerr << me << ": " << e.what() << '\n';
        channel->send(make_error(v1::Error::CODE_INTERNAL, e.what(), current_step), env.timeout);
        return kPartnerFailed;
      }
      channel->send(std::move(reply), env.timeout);
    }
  } catch (const std::exception& e) {
    std::cerr << me << ": " << e.what() << '\n';
    return kPartnerLostOrchestrator;
  }
}

}  // namespace cosim::protocol
