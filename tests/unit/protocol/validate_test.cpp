#include <gtest/gtest.h>

#include <cmath>

#include "cosim/protocol/validate.hpp"

using namespace cosim::protocol;

namespace {

v1::SolidState state3(int n) {
  v1::SolidState s;
  s.set_dimension(3);
  for (int i = 0; i < n; ++i) {
    s.add_ids(10 + i);
    for (auto* a : {s.mutable_x(), s.mutable_y(), s.mutable_z(), s.mutable_vx(), s.mutable_vy(),
                    s.mutable_vz(), s.mutable_wx(), s.mutable_wy(), s.mutable_wz()}) {
      a->Add(0.01 * i);
    }
    s.add_diameter(0.0027);
    s.add_density(2500);
  }
  return s;
}

// The text of the refusal `check` throws, empty when it accepts.
template <typename Check>
std::string refusal(Check&& check) {
  try {
    check();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), v1::Error::CODE_BAD_MESSAGE);
    return e.what();
  }
  return "";
}

std::string rejection(const v1::SolidState& s, unsigned dim) {
  return refusal([&] { validate_solid_state(s, dim); });
}

}  // namespace

TEST(Validate, AcceptsConsistentState) {
  EXPECT_EQ(rejection(state3(4), 3), "");
}

TEST(Validate, RejectsWrongDimension) {
  EXPECT_NE(rejection(state3(2), 2).find("dimension"), std::string::npos);
}

TEST(Validate, RejectsShortArray) {
  auto s = state3(4);
  s.mutable_vy()->RemoveLast();
  const auto text = rejection(s, 3);
  EXPECT_NE(text.find("SolidState.vy has 3 entries, expected 4"), std::string::npos) << text;
}

TEST(Validate, RejectsNaNNamingParticle) {
  auto s = state3(4);
  s.set_x(2, std::nan(""));
  const auto text = rejection(s, 3);
  EXPECT_NE(text.find("particle id 12"), std::string::npos) << text;
}

TEST(Validate, RejectsNegativeDiameter) {
  auto s = state3(3);
  s.set_diameter(1, -1e-3);
  const auto text = rejection(s, 3);
  EXPECT_NE(text.find("diameter of particle id 11"), std::string::npos) << text;
}

TEST(Validate, RejectsDuplicateIds) {
  auto s = state3(3);
  s.set_ids(2, 10);
  EXPECT_NE(rejection(s, 3).find("id 10 twice"), std::string::npos);
}

TEST(Validate, TwoDimensionalStateHasNoZ) {
  v1::SolidState s;
  s.set_dimension(2);
  s.add_ids(1);
  s.add_x(0);
  s.add_y(0);
  s.add_vx(0);
  s.add_vy(0);
  s.add_wz(0);
  s.add_diameter(1);
  s.add_density(1);
  EXPECT_EQ(rejection(s, 2), "");
  s.add_z(0);
  EXPECT_NE(rejection(s, 2).find("SolidState.z"), std::string::npos);
}

TEST(Validate, ForcesMustFollowStateOrder) {
  const auto s = state3(3);
  v1::SolidForces f;
  f.set_dimension(3);
  for (int i : {0, 2, 1}) {
    f.add_ids(s.ids(i));
    f.add_fx(0);
    f.add_fy(0);
    f.add_fz(0);
  }
  try {
    validate_solid_forces(f, s);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("ids[1] is particle id 12"), std::string::npos)
        << e.what();
  }
}

namespace {

v1::AdvanceRequest advance_request() {
  v1::AdvanceRequest r;
  r.set_step(3);
  r.set_time(0.003);
  r.set_dt(0.001);
  r.set_subcycles(4);
  *r.mutable_solids() = state3(2);
  return r;
}

std::string advance_rejection(const v1::AdvanceRequest& r) {
  return refusal([&] { validate_advance_request(r, 3); });
}

}  // namespace

TEST(Validate, AdvanceRequestAcceptsAConsistentStep) {
  EXPECT_EQ(advance_rejection(advance_request()), "");
  v1::AdvanceRequest none = advance_request();
  none.clear_solids();  // a run without solids sends none
  EXPECT_EQ(advance_rejection(none), "");
}

TEST(Validate, AdvanceRequestRefusesAStepThatCannotBeTaken) {
  for (const double dt : {0.0, -1e-3, std::nan(""), double(INFINITY)}) {
    v1::AdvanceRequest r = advance_request();
    r.set_dt(dt);
    EXPECT_NE(advance_rejection(r).find("AdvanceRequest.dt is"), std::string::npos) << dt;
  }
  v1::AdvanceRequest r = advance_request();
  r.set_time(std::nan(""));
  EXPECT_NE(advance_rejection(r).find("AdvanceRequest.time"), std::string::npos);
  for (const std::uint32_t subcycles : {0u, kMaxSubcycles + 1, 4294967295u}) {
    r = advance_request();
    r.set_subcycles(subcycles);
    EXPECT_NE(advance_rejection(r).find("AdvanceRequest.subcycles is"), std::string::npos)
        << subcycles;
  }
}

// Arrays shorter than the ids would be read past their end by a partner that trusted them.
TEST(Validate, AdvanceRequestRefusesArraysShorterThanTheIds) {
  v1::AdvanceRequest r = advance_request();
  r.mutable_solids()->mutable_x()->RemoveLast();
  EXPECT_NE(advance_rejection(r).find("SolidState.x has 1 entries, expected 2"), std::string::npos)
      << advance_rejection(r);
  r = advance_request();
  r.clear_solids();
  auto* f = r.mutable_forces();
  f->set_dimension(3);
  f->add_ids(10);
  f->add_ids(11);
  f->add_fx(0.0);
  f->add_fx(0.0);
  f->add_fy(0.0);  // fy and fz one short
  f->add_fz(0.0);
  EXPECT_NE(advance_rejection(r).find("SolidForces.fy has 1 entries"), std::string::npos)
      << advance_rejection(r);
  f->add_fy(0.0);
  f->add_fz(std::nan(""));
  EXPECT_NE(advance_rejection(r).find("SolidForces.fz[1] of particle id 11 is nan"),
            std::string::npos)
      << advance_rejection(r);
}

namespace {

v1::AdvanceReply advance_reply() {
  v1::AdvanceReply r;
  r.set_step(7);
  r.set_time(0.008);
  r.set_compute_seconds(0.01);
  auto* stat = r.add_stats();
  stat->set_name("term_seconds.viscosity");
  stat->set_value(1.0);
  return r;
}

std::string reply_rejection(const v1::AdvanceReply& r) {
  return refusal([&] { validate_advance_reply(r, 7, 0.008); });
}

}  // namespace

TEST(Validate, AdvanceReplyMustAnswerItsStep) {
  EXPECT_EQ(reply_rejection(advance_reply()), "");
  v1::AdvanceReply r = advance_reply();
  r.set_step(8);
  EXPECT_NE(reply_rejection(r).find("AdvanceReply.step is 8, the request was step 7"),
            std::string::npos);
  for (const double t : {0.009, std::nan("")}) {
    r = advance_reply();
    r.set_time(t);
    EXPECT_NE(reply_rejection(r).find("AdvanceReply.time is"), std::string::npos) << t;
  }
  r = advance_reply();
  r.set_compute_seconds(std::nan(""));
  EXPECT_NE(reply_rejection(r).find("compute_seconds"), std::string::npos);
}

// A statistic's name becomes a column of metrics.csv: a comma or a newline would break it.
TEST(Validate, AdvanceReplyStatisticNamesAreColumnNames) {
  for (const char* bad : {"a,b", "line\nbreak", "", "quote\"d"}) {
    v1::AdvanceReply r = advance_reply();
    r.add_stats()->set_name(bad);
    EXPECT_NE(reply_rejection(r).find("is not a column name"), std::string::npos) << bad;
  }
  v1::AdvanceReply r = advance_reply();
  r.add_stats()->set_name(std::string(65, 'x'));
  EXPECT_NE(reply_rejection(r).find("is not a column name"), std::string::npos);
}

TEST(Validate, TheSolidsOfARunAreFixed) {
  const v1::SolidState before = state3(3);
  EXPECT_NO_THROW(validate_same_solids(state3(3), before));
  EXPECT_THROW(validate_same_solids(state3(2), before), ProtocolError);
  EXPECT_THROW(validate_same_solids(state3(0), before), ProtocolError);
  v1::SolidState swapped = state3(3);
  swapped.set_ids(0, 11);
  swapped.set_ids(1, 10);
  try {
    validate_same_solids(swapped, before);
    FAIL() << "a reordered state was accepted";
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("ids[0] is particle id 11, the step before id 10"),
              std::string::npos)
        << e.what();
  }
}
