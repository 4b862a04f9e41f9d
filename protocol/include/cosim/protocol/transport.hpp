// One ZeroMQ link between the orchestrator and one partner. The orchestrator binds, the partner
// connects. The bound side answers whoever spoke last until it admits one peer (the partner
// whose Hello carried the session token); from then on it reads and writes only that peer's
// connection and drops, counts and notes every frame from any other. Every receive has a timeout
// and polls in short slices so that the caller can check on the partner process between them.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "cosim/protocol/codec.hpp"

namespace cosim::protocol {

// Z85-encoded CURVE key pair (40 characters each).
struct CurveKeyPair {
  std::string public_key;
  std::string secret_key;
};

CurveKeyPair generate_curve_keypair();

// Security of a link. Plain links are for ipc:// in a private folder and tcp://127.0.0.1.
struct CurveServerConfig {
  CurveKeyPair server;
  std::string allowed_client_public_key;  // the only client the authenticator lets in
};
struct CurveClientConfig {
  std::string server_public_key;
  CurveKeyPair client;
};

class Channel {
 public:
  // Called between poll slices while waiting; may throw to abandon the wait.
  using WaitCheck = std::function<void()>;
  // Called with the running count when frames from other connections are dropped (the 1st,
  // 10th, 100th and every 1000th).
  using ForeignMessageNote = std::function<void(std::uint64_t dropped)>;

  static Channel bind(const std::string& endpoint, std::size_t max_message_bytes,
                      const std::optional<CurveServerConfig>& curve = std::nullopt);
  static Channel connect(const std::string& endpoint, std::size_t max_message_bytes,
                         const std::optional<CurveClientConfig>& curve = std::nullopt);

  Channel(Channel&&) noexcept;
  Channel& operator=(Channel&&) noexcept;
  ~Channel();

  // The address actually bound (resolves tcp://127.0.0.1:0 to its port).
  const std::string& endpoint() const;

  // Stamps the sequence number and sends one frame. Throws ProtocolError(CODE_IO) if ZeroMQ
  // cannot queue it within the timeout.
  void send(v1::Envelope envelope, std::chrono::milliseconds timeout = std::chrono::seconds(10));

  // Sends raw bytes as one frame (tests use it to deliver malformed input).
  void send_raw(const std::string& bytes);

  // Bound side: from now on only the connection of the last message read is read and written.
  void admit_last_sender();
  void on_foreign_message(ForeignMessageNote note);
  std::uint64_t foreign_messages_dropped() const;

  // Waits up to `timeout` for one message. Returns nullopt on timeout. Throws ProtocolError when
  // a frame arrives that does not decode.
  std::optional<v1::Envelope> receive(std::chrono::milliseconds timeout,
                                      const WaitCheck& check = {});

 private:
  struct Impl;
  explicit Channel(std::unique_ptr<Impl> impl);
  void send_frame(const std::string& bytes, std::chrono::milliseconds timeout);
  std::unique_ptr<Impl> impl_;
};

}  // namespace cosim::protocol
