// Mock solid partner: free spheres under gravity and the fluid's force, no contacts.
// Symplectic Euler with `subcycles` sub-steps of the coupling step, the force held constant:
//   v += h (g + F/m),  x += h v.
#include <vector>

#include "cosim/common/hdf5_io.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "mock_support.hpp"

namespace cosim::mocks {
namespace {

class MockSolid : public protocol::PartnerHandler {
 public:
  explicit MockSolid(MockFaults faults) : faults_(std::move(faults)) {}

  v1::InitReply init(const v1::InitRequest& request) override {
    const auto scene = scene::Scene::parse(
        request.scene_yaml(), request.scene_path(),
        scene::scene_schema(scene::unchecked_section("fluid"), dem::solid_section_schema()));
    dim_ = scene.dimension();
    gravity_ = scene::as_vector(scene.root()["gravity"]);
    for (const auto& p : scene.root()["solid"]["particles"]) {
      ids_.push_back(p["id"].as<std::uint64_t>());
      const auto x = scene::as_vector(p["position"]);
      const auto v = scene::as_vector(p["velocity"]);
      for (int c = 0; c < dim_; ++c) {
        x_[c].push_back(x[c]);
        v_[c].push_back(v[c]);
      }
      diameter_.push_back(p["diameter"].as<double>());
      density_.push_back(p["density"].as<double>());
    }
    frames_.emplace(request.output_dir(), "solid", dim_);
    if (!request.resuming()) write_frame(0, 0.0);
    v1::InitReply reply;
    reply.set_max_stable_dt(faults_.max_dt);
    reply.set_particle_count(ids_.size());
    *reply.mutable_solids() = state();
    reply.add_active_terms("gravity");
    reply.add_active_terms("external force (from the fluid)");
    return reply;
  }

  v1::AdvanceReply advance(const v1::AdvanceRequest& request) override {
    faults_.before_step(request.step());
    const auto& f = request.forces();
    const std::size_t n = ids_.size();
    const double h = request.dt() / request.subcycles();
    for (std::size_t i = 0; i < n; ++i) {
      const double m = density_[i] * sphere_volume(diameter_[i]);
      const double force[3] = {f.fx(static_cast<int>(i)), f.fy(static_cast<int>(i)),
                               dim_ == 3 ? f.fz(static_cast<int>(i)) : 0.0};
      for (std::uint32_t k = 0; k < request.subcycles(); ++k) {
        for (int c = 0; c < dim_; ++c) {
          v_[c][i] += h * (gravity_[c] + force[c] / m);
          x_[c][i] += h * v_[c][i];
        }
      }
    }
    if (faults_.nan_at && request.step() == *faults_.nan_at && n > 0) v_[0][0] = std::nan("");
    const double t_end = request.time() + request.dt();
    if (request.write_frame()) write_frame(request.step() + 1, t_end);
    v1::AdvanceReply reply;
    reply.set_step(request.step());
    reply.set_time(t_end);
    reply.set_max_stable_dt(faults_.max_dt);
    *reply.mutable_solids() = state();
    auto* stat = reply.add_stats();
    stat->set_name("substeps");
    stat->set_value(request.subcycles());
    return reply;
  }

  v1::CheckpointReply checkpoint(const v1::CheckpointRequest& request) override {
    io::StateWriter file(request.path());
    file.attribute("code", std::string("mock_solid"));
    file.attribute("frames_written", static_cast<std::int64_t>(frames_->frames_written()));
    file.put("ids", ids_);
    const char* names[3] = {"x", "y", "z"};
    const char* vnames[3] = {"vx", "vy", "vz"};
    for (int c = 0; c < dim_; ++c) {
      file.put(names[c], x_[c]);
      file.put(vnames[c], v_[c]);
    }
    file.put("diameter", diameter_);
    file.put("density", density_);
    v1::CheckpointReply reply;
    reply.set_path(request.path());
    reply.set_checksum(file.commit());
    return reply;
  }

  v1::RestoreReply restore(const v1::RestoreRequest& request) override {
    io::StateReader file(request.path(), request.checksum());
    if (file.text("code") != "mock_solid") {
      throw protocol::PartnerFailure(
          v1::Error::CODE_IO, "checkpoint '" + request.path() + "' was not written by mock_solid");
    }
    ids_ = file.u64s("ids");
    const char* names[3] = {"x", "y", "z"};
    const char* vnames[3] = {"vx", "vy", "vz"};
    for (int c = 0; c < dim_; ++c) {
      x_[c] = file.doubles(names[c]);
      v_[c] = file.doubles(vnames[c]);
    }
    diameter_ = file.doubles("diameter");
    density_ = file.doubles("density");
    frames_->resume(static_cast<std::uint64_t>(file.integer("frames_written")));
    v1::RestoreReply reply;
    reply.set_step(request.step());
    reply.set_time(request.time());
    reply.set_max_stable_dt(faults_.max_dt);
    *reply.mutable_solids() = state();
    return reply;
  }

 private:
  v1::SolidState state() const {
    v1::SolidState s;
    s.set_dimension(static_cast<std::uint32_t>(dim_));
    s.mutable_ids()->Assign(ids_.begin(), ids_.end());
    s.mutable_x()->Assign(x_[0].begin(), x_[0].end());
    s.mutable_y()->Assign(x_[1].begin(), x_[1].end());
    s.mutable_vx()->Assign(v_[0].begin(), v_[0].end());
    s.mutable_vy()->Assign(v_[1].begin(), v_[1].end());
    const int n = static_cast<int>(ids_.size());
    if (dim_ == 3) {
      s.mutable_z()->Assign(x_[2].begin(), x_[2].end());
      s.mutable_vz()->Assign(v_[2].begin(), v_[2].end());
      s.mutable_wx()->Resize(n, 0.0);
      s.mutable_wy()->Resize(n, 0.0);
    }
    s.mutable_wz()->Resize(n, 0.0);
    s.mutable_diameter()->Assign(diameter_.begin(), diameter_.end());
    s.mutable_density()->Assign(density_.begin(), density_.end());
    return s;
  }

  void write_frame(std::uint64_t step, double time) {
    std::vector<const std::vector<double>*> position, velocity;
    for (int c = 0; c < dim_; ++c) {
      position.push_back(&x_[c]);
      velocity.push_back(&v_[c]);
    }
    frames_->write(step, time, ids_, position,
                   {{"velocity", velocity}, {"diameter", {&diameter_}}});
  }

  MockFaults faults_;
  int dim_ = 0;
  std::vector<double> gravity_;
  std::vector<std::uint64_t> ids_;
  std::vector<double> x_[3], v_[3];
  std::vector<double> diameter_, density_;
  std::optional<io::FrameWriter> frames_;
};

}  // namespace
}  // namespace cosim::mocks

int main(int argc, char** argv) {
  auto faults = cosim::mocks::MockFaults::parse(argc, argv);
  cosim::protocol::PartnerIdentity identity;
  identity.role = cosim::v1::ROLE_SOLID;
  identity.code_name = "mock_solid";
  identity.code_version = "1";
  faults.announce(identity);
  cosim::mocks::MockSolid solid(faults);
  return cosim::protocol::serve_partner(identity, solid);
}
