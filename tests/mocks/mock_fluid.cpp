// Mock fluid partner: a still fluid that resists each solid with Stokes drag,
//   F = -3 pi rho_f nu d v_s,
// and keeps the opposite impulse as its own momentum (checked by the tests).
#include <vector>

#include "cosim/common/hdf5_io.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "mock_support.hpp"

namespace cosim::mocks {
namespace {

class MockFluid : public protocol::PartnerHandler {
 public:
  explicit MockFluid(MockFaults faults) : faults_(std::move(faults)) {}

  v1::InitReply init(const v1::InitRequest& request) override {
    const auto scene = scene::Scene::parse(
        request.scene_yaml(), request.scene_path(),
        scene::scene_schema(isph::fluid_section_schema(), scene::unchecked_section("solid")));
    dim_ = scene.dimension();
    density_ = scene.root()["fluid"]["density"].as<double>();
    viscosity_ = scene.root()["fluid"]["kinematic_viscosity"].as<double>();
    momentum_.assign(3, 0.0);
    frames_.emplace(request.output_dir(), "fluid", dim_);
    const auto forces = drag(request.solids());
    if (!request.resuming()) write_frame(0, 0.0, request.solids(), forces);
    v1::InitReply reply;
    reply.set_max_stable_dt(faults_.max_dt);
    *reply.mutable_forces() = forces;
    reply.add_active_terms("Stokes drag");
    return reply;
  }

  v1::AdvanceReply advance(const v1::AdvanceRequest& request) override {
    faults_.before_step(request.step());
    auto forces = drag(request.solids());
    for (int i = 0; i < forces.ids_size(); ++i) {
      momentum_[0] -= forces.fx(i) * request.dt();
      momentum_[1] -= forces.fy(i) * request.dt();
      if (dim_ == 3) momentum_[2] -= forces.fz(i) * request.dt();
    }
    if (faults_.nan_at && request.step() == *faults_.nan_at && forces.ids_size() > 0) {
      forces.set_fx(0, std::nan(""));
    }
    const double t_end = request.time() + request.dt();
    if (request.write_frame()) write_frame(request.step() + 1, t_end, request.solids(), forces);
    v1::AdvanceReply reply;
    reply.set_step(request.step());
    reply.set_time(t_end);
    reply.set_max_stable_dt(faults_.max_dt);
    *reply.mutable_forces() = forces;
    auto* stat = reply.add_stats();
    stat->set_name("momentum_x");
    stat->set_value(momentum_[0]);
    stat = reply.add_stats();
    stat->set_name("momentum_y");
    stat->set_value(momentum_[1]);
    faults_.after_step(request.step(), reply);
    return reply;
  }

  v1::CheckpointReply checkpoint(const v1::CheckpointRequest& request) override {
    io::StateWriter file(request.path());
    file.attribute("code", std::string("mock_fluid"));
    file.attribute("frames_written", static_cast<std::int64_t>(frames_->frames_written()));
    file.put("momentum", momentum_);
    v1::CheckpointReply reply;
    reply.set_path(request.path());
    reply.set_checksum(file.commit());
    return reply;
  }

  v1::RestoreReply restore(const v1::RestoreRequest& request) override {
    io::StateReader file(request.path(), request.checksum());
    if (file.text("code") != "mock_fluid") {
      throw protocol::PartnerFailure(
          v1::Error::CODE_IO, "checkpoint '" + request.path() + "' was not written by mock_fluid");
    }
    momentum_ = file.doubles("momentum");
    frames_->resume(static_cast<std::uint64_t>(file.integer("frames_written")));
    v1::RestoreReply reply;
    reply.set_step(request.step());
    reply.set_time(request.time());
    reply.set_max_stable_dt(faults_.max_dt);
    return reply;
  }

 private:
  v1::SolidForces drag(const v1::SolidState& s) const {
    v1::SolidForces f;
    f.set_dimension(s.dimension());
    *f.mutable_ids() = s.ids();
    for (int i = 0; i < s.ids_size(); ++i) {
      const double c = 3.0 * M_PI * density_ * viscosity_ * s.diameter(i);
      f.add_fx(-c * s.vx(i));
      f.add_fy(-c * s.vy(i));
      if (dim_ == 3) f.add_fz(-c * s.vz(i));
    }
    return f;
  }

  void write_frame(std::uint64_t step, double time, const v1::SolidState& s,
                   const v1::SolidForces& f) {
    std::vector<std::uint64_t> ids(s.ids().begin(), s.ids().end());
    std::vector<double> x(s.x().begin(), s.x().end()), y(s.y().begin(), s.y().end()),
        z(s.z().begin(), s.z().end());
    std::vector<double> fx(f.fx().begin(), f.fx().end()), fy(f.fy().begin(), f.fy().end()),
        fz(f.fz().begin(), f.fz().end());
    std::vector<const std::vector<double>*> position{&x, &y}, force{&fx, &fy};
    if (dim_ == 3) {
      position.push_back(&z);
      force.push_back(&fz);
    }
    frames_->write(step, time, ids, position, {{"drag", force}});
  }

  MockFaults faults_;
  int dim_ = 0;
  double density_ = 0, viscosity_ = 0;
  std::vector<double> momentum_;
  std::optional<io::FrameWriter> frames_;
};

}  // namespace
}  // namespace cosim::mocks

int main(int argc, char** argv) {
  auto faults = cosim::mocks::MockFaults::parse(argc, argv);
  cosim::protocol::PartnerIdentity identity;
  identity.role = cosim::v1::ROLE_FLUID;
  identity.code_name = "mock_fluid";
  identity.code_version = "1";
  faults.announce(identity);
  cosim::mocks::MockFluid fluid(faults);
  return cosim::protocol::serve_partner(identity, fluid);
}
