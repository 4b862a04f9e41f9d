#include "cosim/protocol/transport.hpp"

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <optional>
#include <thread>
#include <vector>
#include <zmq.hpp>

namespace cosim::protocol {
namespace {

constexpr auto kPollSlice = std::chrono::milliseconds(50);
constexpr auto kDisconnectGrace = std::chrono::milliseconds(300);

// ZeroMQ's authentication protocol (RFC 27): the library asks this handler, over an inproc
// socket of the same context, whether a CURVE client may connect. Only the one client key
// the orchestrator generated for this partner is let in.
class ZapAuthenticator {
 public:
  ZapAuthenticator(zmq::context_t& context, std::string allowed_client_z85)
      : socket_(context, zmq::socket_type::rep), allowed_(std::move(allowed_client_z85)) {
    socket_.set(zmq::sockopt::linger, 0);
    socket_.bind("inproc://zeromq.zap.01");
    thread_ = std::thread([this] { serve(); });
  }
  ~ZapAuthenticator() {
    stop_ = true;
    thread_.join();
  }

 private:
  void serve() {
    std::uint8_t allowed_raw[32];
    zmq_z85_decode(allowed_raw, allowed_.c_str());
    while (!stop_) {
      zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
      zmq::poll(&item, 1, kPollSlice);
      if (!(item.revents & ZMQ_POLLIN)) continue;
      std::vector<zmq::message_t> frames;
      zmq::message_t frame;
      do {
        if (!socket_.recv(frame)) break;
        frames.emplace_back(std::move(frame));
        frame = zmq::message_t();
      } while (socket_.get(zmq::sockopt::rcvmore));
      // version, request id, domain, address, identity, mechanism, credentials...
      const bool well_formed = frames.size() >= 7;
      const bool accepted = well_formed && frames[5].to_string() == "CURVE" &&
                            frames[6].size() == 32 &&
                            std::memcmp(frames[6].data(), allowed_raw, 32) == 0;
      const std::string request_id = well_formed ? frames[1].to_string() : std::string();
      socket_.send(zmq::buffer(std::string("1.0")), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(request_id), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(std::string(accepted ? "200" : "400")), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(std::string(accepted ? "OK" : "client key not allowed")),
                   zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(std::string("cosim-partner")), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(std::string()), zmq::send_flags::none);
    }
  }

  zmq::socket_t socket_;
  std::string allowed_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

CurveKeyPair generate_curve_keypair() {
  char public_key[41];
  char secret_key[41];
  if (zmq_curve_keypair(public_key, secret_key) != 0) {
    throw ProtocolError(v1::Error::CODE_INTERNAL,
                        "this ZeroMQ build has no CURVE support (libzmq without libsodium)");
  }
  return {public_key, secret_key};
}

struct Channel::Impl {
  zmq::context_t context{1};
  std::unique_ptr<ZapAuthenticator> authenticator;  // before socket: outlives no socket use
  zmq::socket_t socket;
  std::string endpoint;
  std::size_t max_bytes = kDefaultMaxMessageBytes;
  std::uint64_t sequence = 0;
  // The bound side is a ROUTER: every frame arrives with the routing id of its connection, and
  // once a peer is admitted only its frames are read and only it is written to.
  bool routed = false;
  std::string admitted;     // routing id of the admitted peer; empty before admission
  std::string last_sender;  // routing id of the last frame read
  std::uint64_t dropped = 0;
  ForeignMessageNote note_foreign;
  // Each peer numbers its messages 1, 2, 3...: once the link is settled (the partner's first
  // message read; the bound side: its peer admitted) every message must follow the last.
  bool sequenced = false;
  std::uint64_t last_sequence = 0;
  // The bound side watches its connections' events: ZeroMQ closes a connection whose message
  // exceeds maxmsgsize without a word, and the admitted peer's close must not read as a hang.
  zmq::socket_t monitor;
  int last_sender_fd = -1, admitted_fd = -1;
  std::optional<std::chrono::steady_clock::time_point> peer_gone_since;

  void watch_connections() {
    const std::string address =
        "inproc://cosim-monitor-" + std::to_string(reinterpret_cast<std::uintptr_t>(this));
    if (zmq_socket_monitor(socket.handle(), address.c_str(), ZMQ_EVENT_DISCONNECTED) != 0) return;
    monitor = zmq::socket_t(context, zmq::socket_type::pair);
    monitor.set(zmq::sockopt::linger, 0);
    monitor.connect(address);
  }

  // True when the admitted peer's connection has been closed since the last call.
  bool admitted_peer_disconnected() {
    if (!monitor) return false;
    bool gone = false;
    while (true) {
      zmq::message_t event, address;
      if (!monitor.recv(event, zmq::recv_flags::dontwait)) break;
      if (event.more()) (void)monitor.recv(address, zmq::recv_flags::dontwait);
      if (event.size() < 6) continue;
      std::uint16_t id = 0;
      std::int32_t value = 0;
      std::memcpy(&id, event.data(), 2);
      std::memcpy(&value, static_cast<const char*>(event.data()) + 2, 4);
      if (id == ZMQ_EVENT_DISCONNECTED && admitted_fd >= 0 && value == admitted_fd) gone = true;
    }
    return gone;
  }

  void configure(zmq::socket_type type, std::size_t max_message_bytes) {
    max_bytes = max_message_bytes;
    socket = zmq::socket_t(context, type);
    routed = type == zmq::socket_type::router;
    // A frame to a connection that is gone is an error, not a silent drop.
    if (routed) socket.set(zmq::sockopt::router_mandatory, true);
    // Long enough to flush a last Error or ShutdownReply, short enough not to hang on a dead peer.
    socket.set(zmq::sockopt::linger, 500);
    // ZeroMQ drops a peer whose frame exceeds this, so an oversized message cannot exhaust
    // memory; decode() repeats the check for transports that do not enforce it.
    socket.set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(max_message_bytes));
  }

  // Reads one whole message. Returns false for a message to be ignored: one from a connection
  // other than the admitted peer (counted and noted), or a ROUTER message of the wrong shape.
  bool read(zmq::message_t& payload) {
    if (!routed) return socket.recv(payload, zmq::recv_flags::dontwait).has_value();
    std::vector<zmq::message_t> frames;
    do {
      zmq::message_t frame;
      if (!socket.recv(frame, zmq::recv_flags::dontwait)) break;
      frames.emplace_back(std::move(frame));
    } while (socket.get(zmq::sockopt::rcvmore));
    if (frames.empty()) return false;
    std::string sender = frames[0].to_string();
    if (!admitted.empty() && sender != admitted) {
      ++dropped;
      // 1st, 10th, 100th...: a flood cannot flood the log
      const bool say = dropped == 1 || dropped == 10 || dropped == 100 || dropped % 1000 == 0;
      if (say && note_foreign) note_foreign(dropped);
      return false;
    }
    if (frames.size() != 2) return false;  // a DEALER peer sends exactly one frame
    last_sender = std::move(sender);
    last_sender_fd = frames[1].get(ZMQ_SRCFD);
    payload = std::move(frames[1]);
    return true;
  }
};

Channel::Channel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Channel::Channel(Channel&&) noexcept = default;
Channel& Channel::operator=(Channel&&) noexcept = default;
Channel::~Channel() {
  if (impl_) {
    if (impl_->monitor) {
      zmq_socket_monitor(impl_->socket.handle(), nullptr, 0);
      impl_->monitor.close();
    }
    impl_->socket.close();
    impl_->authenticator.reset();
  }
}

Channel Channel::bind(const std::string& endpoint, std::size_t max_message_bytes,
                      const std::optional<CurveServerConfig>& curve) {
  auto impl = std::make_unique<Impl>();
  if (curve) {
    impl->authenticator =
        std::make_unique<ZapAuthenticator>(impl->context, curve->allowed_client_public_key);
  }
  impl->configure(zmq::socket_type::router, max_message_bytes);
  if (curve) {
    impl->socket.set(zmq::sockopt::curve_server, true);
    impl->socket.set(zmq::sockopt::curve_secretkey, curve->server.secret_key);
    impl->socket.set(zmq::sockopt::zap_domain, "cosim");
  }
  impl->watch_connections();
  try {
    impl->socket.bind(endpoint);
  } catch (const zmq::error_t& e) {
    throw ProtocolError(v1::Error::CODE_IO,
                        "cannot bind coupling socket '" + endpoint + "': " + e.what());
  }
  impl->endpoint = impl->socket.get(zmq::sockopt::last_endpoint);
  return Channel(std::move(impl));
}

Channel Channel::connect(const std::string& endpoint, std::size_t max_message_bytes,
                         const std::optional<CurveClientConfig>& curve) {
  auto impl = std::make_unique<Impl>();
  impl->configure(zmq::socket_type::dealer, max_message_bytes);
  if (curve) {
    impl->socket.set(zmq::sockopt::curve_serverkey, curve->server_public_key);
    impl->socket.set(zmq::sockopt::curve_publickey, curve->client.public_key);
    impl->socket.set(zmq::sockopt::curve_secretkey, curve->client.secret_key);
  }
  try {
    impl->socket.connect(endpoint);
  } catch (const zmq::error_t& e) {
    throw ProtocolError(v1::Error::CODE_IO,
                        "cannot connect to coupling socket '" + endpoint + "': " + e.what());
  }
  impl->endpoint = endpoint;
  return Channel(std::move(impl));
}

const std::string& Channel::endpoint() const {
  return impl_->endpoint;
}

void Channel::admit_last_sender() {
  impl_->admitted = impl_->last_sender;
  impl_->admitted_fd = impl_->last_sender_fd;
  impl_->sequenced = true;  // from the admitted peer's last message on
}

void Channel::on_foreign_message(ForeignMessageNote note) {
  impl_->note_foreign = std::move(note);
}

std::uint64_t Channel::foreign_messages_dropped() const {
  return impl_->dropped;
}

void Channel::send(v1::Envelope envelope, std::chrono::milliseconds timeout) {
  envelope.set_sequence(++impl_->sequence);
  send_frame(encode(std::move(envelope)), timeout);
}

void Channel::send_raw(const std::string& bytes) {
  send_frame(bytes, std::chrono::milliseconds(0));
}

void Channel::send_frame(const std::string& bytes, std::chrono::milliseconds timeout) {
  auto& socket = impl_->socket;
  socket.set(zmq::sockopt::sndtimeo, static_cast<int>(timeout.count()));
  const std::string& to = impl_->admitted.empty() ? impl_->last_sender : impl_->admitted;
  if (impl_->routed && to.empty()) {
    throw ProtocolError(v1::Error::CODE_IO, "could not send a message on '" + impl_->endpoint +
                                                "': no peer has spoken on it yet");
  }
  std::optional<std::size_t> sent;
  while (true) {
    try {
      if (impl_->routed) socket.send(zmq::buffer(to), zmq::send_flags::sndmore);
      sent = socket.send(zmq::buffer(bytes), zmq::send_flags::none);
      break;
    } catch (const zmq::error_t& e) {
      if (e.num() == EINTR) continue;
      if (e.num() != EHOSTUNREACH) throw;
      break;  // the routed peer's connection is gone
    }
  }
  if (!sent) {
    throw ProtocolError(v1::Error::CODE_IO, "could not send a message on '" + impl_->endpoint +
                                                "' within " + std::to_string(timeout.count()) +
                                                " ms (no peer connected)");
  }
}

std::optional<v1::Envelope> Channel::receive(std::chrono::milliseconds timeout,
                                             const WaitCheck& check) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return std::nullopt;
    const auto slice = std::min<std::chrono::milliseconds>(
        kPollSlice, std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now) +
                        std::chrono::milliseconds(1));
    zmq::pollitem_t item{impl_->socket.handle(), 0, ZMQ_POLLIN, 0};
    try {
      zmq::poll(&item, 1, slice);
    } catch (const zmq::error_t& e) {
      // A signal (Ctrl-C for a checkpoint-and-stop) interrupts the poll; keep waiting.
      if (e.num() != EINTR) throw;
      item.revents = 0;
    }
    if (item.revents & ZMQ_POLLIN) {
      zmq::message_t message;
      if (impl_->read(message)) {
        v1::Envelope envelope = decode(message.data(), message.size(), impl_->max_bytes);
        if (impl_->sequenced && envelope.sequence() != impl_->last_sequence + 1) {
          const std::string text = "message number " + std::to_string(envelope.sequence()) +
                                   " follows number " + std::to_string(impl_->last_sequence) +
                                   ": a message was lost, repeated or reordered";
          impl_->last_sequence = envelope.sequence();
          throw ProtocolError(v1::Error::CODE_BAD_MESSAGE, text);
        }
        impl_->last_sequence = envelope.sequence();
        if (!impl_->routed) impl_->sequenced = true;
        return envelope;
      }
    }
    if (impl_->admitted_peer_disconnected() && !impl_->peer_gone_since) {
      impl_->peer_gone_since = std::chrono::steady_clock::now();
    }
    // The close can be reported before the peer's last messages are delivered (its last reply
    // before it exits): those are read first, for a grace after the close.
    if (impl_->peer_gone_since &&
        std::chrono::steady_clock::now() - *impl_->peer_gone_since > kDisconnectGrace) {
      throw ProtocolError(v1::Error::CODE_IO,
                          "its connection on '" + impl_->endpoint +
                              "' was closed: by the peer, or by ZeroMQ, which closes a "
                              "connection whose message is larger than the limit of " +
                              std::to_string(impl_->max_bytes) +
                              " bytes (coupling.max_message_bytes)");
    }
    if (check) check();
  }
}

}  // namespace cosim::protocol
