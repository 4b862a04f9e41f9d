// Encoding and decoding of protocol envelopes, with the checks that keep a malformed, truncated
// or oversized message from reaching a solver.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "cosim.pb.h"

namespace cosim::protocol {

namespace v1 = ::cosim::v1;

inline constexpr std::uint32_t kProtocolVersion = v1::PROTOCOL_VERSION_CURRENT;
// Large enough for 50M particles of SolidState; scenes can lower it.
inline constexpr std::size_t kDefaultMaxMessageBytes = std::size_t{1} << 31;

// A message that must be refused. `code` is what goes back to the sender in an Error.
class ProtocolError : public std::runtime_error {
 public:
  ProtocolError(v1::Error::Code code, const std::string& text)
      : std::runtime_error(text), code_(code) {}
  v1::Error::Code code() const { return code_; }

 private:
  v1::Error::Code code_;
};

// Serializes the envelope; stamps the protocol version when the caller left it unset.
std::string encode(v1::Envelope envelope);

// Parses one frame. Throws ProtocolError(CODE_BAD_MESSAGE) when the frame is larger than
// `max_bytes`, does not parse, or carries no body, and CODE_VERSION_MISMATCH when the envelope
// was written for another protocol version.
v1::Envelope decode(const void* data, std::size_t size,
                    std::size_t max_bytes = kDefaultMaxMessageBytes);

// Name of the body field ("advance_reply", ...), for messages and logs.
std::string body_name(const v1::Envelope& envelope);

std::string role_name(v1::Role role);

v1::Envelope make_error(v1::Error::Code code, const std::string& text, std::uint64_t step = 0);

}  // namespace cosim::protocol
