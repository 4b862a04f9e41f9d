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

// Once the bound side admits a peer, a second connection is neither read nor written to: its
// frames are dropped and counted, and replies go to the admitted peer only.
TEST(Transport, OnlyTheAdmittedPeerIsHeard) {
  auto server = Channel::bind("tcp://127.0.0.1:*", kDefaultMaxMessageBytes);
  std::uint64_t noted = 0;
  server.on_foreign_message([&](std::uint64_t dropped) { noted = dropped; });
  auto partner = Channel::connect(server.endpoint(), kDefaultMaxMessageBytes);
  partner.send(hello());
  ASSERT_TRUE(server.receive(5s));
  server.admit_last_sender();
  auto intruder = Channel::connect(server.endpoint(), kDefaultMaxMessageBytes);
  for (int i = 0; i < 10; ++i) intruder.send(hello());
  EXPECT_FALSE(server.receive(500ms)) << "a frame of the second connection was read";
  EXPECT_EQ(server.foreign_messages_dropped(), 10u);
  EXPECT_EQ(noted, 10u);
  v1::Envelope answer;
  answer.mutable_welcome()->set_orchestrator_version("test");
  server.send(answer);
  EXPECT_TRUE(partner.receive(5s));
  EXPECT_FALSE(intruder.receive(300ms)) << "the second connection was written to";
  partner.send(hello());
  EXPECT_TRUE(server.receive(5s));
}

TEST(Transport, BoundSideCannotSpeakFirst) {
  auto server = Channel::bind("tcp://127.0.0.1:*", kDefaultMaxMessageBytes);
  EXPECT_THROW(server.send(hello(), 100ms), ProtocolError);
}

// docs/protocol.md: nothing is silently accepted, the envelope's sequence included.
TEST(Transport, AMessageOutOfSequenceIsRefused) {
  auto server = Channel::bind("tcp://127.0.0.1:*", kDefaultMaxMessageBytes);
  auto client = Channel::connect(server.endpoint(), kDefaultMaxMessageBytes);
  client.send(hello());  // sequence 1
  ASSERT_TRUE(server.receive(5s));
  server.admit_last_sender();
  client.send(hello());  // 2
  ASSERT_TRUE(server.receive(5s));
  v1::Envelope skipped = hello();
  skipped.set_protocol_version(kProtocolVersion);
  skipped.set_sequence(5);
  client.send_raw(encode(skipped));
  try {
    server.receive(5s);
    FAIL() << "a message numbered 5 after 2 was accepted";
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("message number 5 follows number 2"), std::string::npos)
        << e.what();
  }
}
