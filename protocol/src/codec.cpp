#include "cosim/protocol/codec.hpp"

#include <limits>

namespace cosim::protocol {

std::string encode(v1::Envelope envelope) {
  if (envelope.protocol_version() == 0) envelope.set_protocol_version(kProtocolVersion);
  std::string bytes;
  if (!envelope.SerializeToString(&bytes)) {
    throw ProtocolError(v1::Error::CODE_INTERNAL,
                        "could not serialize a '" + body_name(envelope) + "' message");
  }
  return bytes;
}

v1::Envelope decode(const void* data, std::size_t size, std::size_t max_bytes) {
  if (size > max_bytes) {
    throw ProtocolError(v1::Error::CODE_BAD_MESSAGE, "message of " + std::to_string(size) +
                                                         " bytes exceeds the limit of " +
                                                         std::to_string(max_bytes) + " bytes");
  }
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw ProtocolError(v1::Error::CODE_BAD_MESSAGE, "message larger than 2 GiB");
  }
  v1::Envelope envelope;
  if (!envelope.ParseFromArray(data, static_cast<int>(size))) {
    throw ProtocolError(v1::Error::CODE_BAD_MESSAGE,
                        "message of " + std::to_string(size) +
                            " bytes is not a cosim.v1.Envelope (truncated or corrupt)");
  }
  if (envelope.protocol_version() != kProtocolVersion) {
    throw ProtocolError(v1::Error::CODE_VERSION_MISMATCH,
                        "message speaks protocol version " +
                            std::to_string(envelope.protocol_version()) + ", this side speaks " +
                            std::to_string(kProtocolVersion));
  }
  if (envelope.body_case() == v1::Envelope::BODY_NOT_SET) {
    throw ProtocolError(v1::Error::CODE_BAD_MESSAGE, "message carries no body");
  }
  return envelope;
}

std::string body_name(const v1::Envelope& envelope) {
  if (envelope.body_case() == v1::Envelope::BODY_NOT_SET) return "(empty)";
  const auto* field = v1::Envelope::descriptor()->FindFieldByNumber(envelope.body_case());
  return field ? field->name() : "(unknown)";
}

std::string role_name(v1::Role role) {
  switch (role) {
    case v1::ROLE_FLUID:
      return "fluid";
    case v1::ROLE_SOLID:
      return "solid";
    case v1::ROLE_ORCHESTRATOR:
      return "orchestrator";
    default:
      return "unspecified";
  }
}

v1::Envelope make_error(v1::Error::Code code, const std::string& text, std::uint64_t step) {
  v1::Envelope envelope;
  auto* error = envelope.mutable_error();
  error->set_code(code);
  error->set_text(text);
  error->set_step(step);
  return envelope;
}

}  // namespace cosim::protocol
