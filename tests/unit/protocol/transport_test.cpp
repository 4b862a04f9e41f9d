#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "cosim/protocol/transport.hpp"

using namespace cosim::protocol;
using namespace std::chrono_literals;

namespace {

v1::Envelope hello() {
  v1::Envelope e;
  e.mutable_hello()->set_code_name("test");
  return e;
}

}  // namespace

TEST(Transport, TcpLoopbackRoundTrip) {
  auto server = Channel::bind("tcp://127.0.0.1:*", kDefaultMaxMessageBytes);
  auto client = Channel::connect(server.endpoint(), kDefaultMaxMessageBytes);
  client.send(hello());
  auto got = server.receive(5s);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->hello().code_name(), "test");
  EXPECT_EQ(got->sequence(), 1u);
  server.send(hello());
  ASSERT_TRUE(client.receive(5s));
}

TEST(Transport, ReceiveTimesOut) {
  auto server = Channel::bind("tcp://127.0.0.1:*", kDefaultMaxMessageBytes);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(server.receive(200ms));
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, 200ms);
  EXPECT_LT(waited, 2s);
}

TEST(Transport, WaitCheckCanAbandonTheWait) {
  auto server = Channel::bind("tcp://127.0.0.1:*", kDefaultMaxMessageBytes);
  int calls = 0;
  EXPECT_THROW(server.receive(10s,
                              [&] {
                                if (++calls == 3) throw std::runtime_error("partner died");
                              }),
               std::runtime_error);
  EXPECT_EQ(calls, 3);
}

TEST(Transport, MalformedFrameRaisesProtocolError) {
  auto server = Channel::bind("tcp://127.0.0.1:*", kDefaultMaxMessageBytes);
  auto client = Channel::connect(server.endpoint(), kDefaultMaxMessageBytes);
  client.send(hello());  // establishes the connection
  ASSERT_TRUE(server.receive(5s));
  client.send_raw("not a protobuf \xff\xff\xff");
  EXPECT_THROW(server.receive(5s), ProtocolError);
  client.send(hello());  // the channel keeps working afterwards
  EXPECT_TRUE(server.receive(5s));
}

TEST(Transport, OversizedFrameIsNeverDelivered) {
  auto server = Channel::bind("tcp://127.0.0.1:*", 1024);
  auto client = Channel::connect(server.endpoint(), kDefaultMaxMessageBytes);
  v1::Envelope big;
  big.mutable_hello()->set_code_name(std::string(4096, 'x'));
  client.send(big);
  EXPECT_FALSE(server.receive(500ms));
}

TEST(Transport, CurveAdmitsOnlyTheAuthorisedClient) {
  const auto server_keys = generate_curve_keypair();
  const auto good = generate_curve_keypair();
  const auto intruder = generate_curve_keypair();
  auto server = Channel::bind("tcp://127.0.0.1:*", kDefaultMaxMessageBytes,
                              CurveServerConfig{server_keys, good.public_key});
  auto rogue = Channel::connect(server.endpoint(), kDefaultMaxMessageBytes,
                                CurveClientConfig{server_keys.public_key, intruder});
  rogue.send(hello());
  EXPECT_FALSE(server.receive(500ms)) << "a client with an unknown key got through";
  auto plain = Channel::connect(server.endpoint(), kDefaultMaxMessageBytes);
  plain.send(hello());
  EXPECT_FALSE(server.receive(500ms)) << "a plain client got through a CURVE socket";
  auto client = Channel::connect(server.endpoint(), kDefaultMaxMessageBytes,
                                 CurveClientConfig{server_keys.public_key, good});
  client.send(hello());
  auto got = server.receive(5s);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->hello().code_name(), "test");
}
