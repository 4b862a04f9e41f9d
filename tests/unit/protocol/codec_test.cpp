#include <gtest/gtest.h>

#include "cosim/protocol/codec.hpp"

using namespace cosim::protocol;

namespace {

v1::Envelope sample_advance() {
  v1::Envelope e;
  auto* a = e.mutable_advance();
  a->set_step(7);
  a->set_time(0.125);
  a->set_dt(1e-4);
  a->set_subcycles(3);
  auto* s = a->mutable_solids();
  s->set_dimension(2);
  for (int i = 0; i < 5; ++i) {
    s->add_ids(100 + i);
    s->add_x(0.1 * i);
    s->add_y(-0.2 * i);
    s->add_vx(1.0);
    s->add_vy(2.0);
    s->add_wz(0.5);
    s->add_diameter(2.7e-3);
    s->add_density(2500);
  }
  return e;
}

}  // namespace

TEST(Codec, RoundTripKeepsEveryField) {
  const v1::Envelope original = sample_advance();
  const std::string bytes = encode(original);
  const v1::Envelope decoded = decode(bytes.data(), bytes.size());
  EXPECT_EQ(decoded.protocol_version(), kProtocolVersion);
  EXPECT_EQ(decoded.advance().step(), 7u);
  EXPECT_EQ(decoded.advance().solids().ids(4), 104u);
  EXPECT_DOUBLE_EQ(decoded.advance().solids().y(3), -0.6000000000000001);
  v1::Envelope stamped = original;
  stamped.set_protocol_version(kProtocolVersion);
  EXPECT_EQ(decoded.SerializeAsString(), stamped.SerializeAsString());
}

TEST(Codec, RoundTripEveryBody) {
  for (int field = v1::Envelope::kHello; field <= v1::Envelope::kError; ++field) {
    v1::Envelope e;
    const auto* descriptor = v1::Envelope::descriptor()->FindFieldByNumber(field);
    ASSERT_NE(descriptor, nullptr);
    e.GetReflection()->MutableMessage(&e, descriptor);
    const std::string bytes = encode(e);
    const auto decoded = decode(bytes.data(), bytes.size());
    EXPECT_EQ(body_name(decoded), descriptor->name());
  }
}

TEST(Codec, RejectsTruncatedMessage) {
  const std::string bytes = encode(sample_advance());
  for (std::size_t cut : {bytes.size() - 1, bytes.size() / 2, std::size_t{3}}) {
    try {
      decode(bytes.data(), cut);
      // A prefix can happen to parse; it must then still fail the version or body check.
      ADD_FAILURE() << "truncated to " << cut << " bytes was accepted";
    } catch (const ProtocolError& e) {
      EXPECT_EQ(e.code(), v1::Error::CODE_BAD_MESSAGE) << e.what();
    }
  }
}

TEST(Codec, RejectsGarbage) {
  const std::string garbage = "\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff this is not protobuf";
  EXPECT_THROW(decode(garbage.data(), garbage.size()), ProtocolError);
}

TEST(Codec, RejectsEmptyMessage) {
  try {
    decode("", 0);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
  }
}

TEST(Codec, RejectsOversizedMessage) {
  const std::string bytes = encode(sample_advance());
  try {
    decode(bytes.data(), bytes.size(), bytes.size() - 1);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), v1::Error::CODE_BAD_MESSAGE);
    EXPECT_NE(std::string(e.what()).find("exceeds the limit"), std::string::npos);
  }
}

TEST(Codec, RejectsOtherProtocolVersion) {
  v1::Envelope e = sample_advance();
  e.set_protocol_version(kProtocolVersion + 1);
  const std::string bytes = e.SerializeAsString();
  try {
    decode(bytes.data(), bytes.size());
    FAIL();
  } catch (const ProtocolError& err) {
    EXPECT_EQ(err.code(), v1::Error::CODE_VERSION_MISMATCH);
  }
}

TEST(Codec, RejectsEnvelopeWithoutBody) {
  v1::Envelope e;
  e.set_protocol_version(kProtocolVersion);
  const std::string bytes = e.SerializeAsString();
  EXPECT_THROW(decode(bytes.data(), bytes.size()), ProtocolError);
}
