// dem: the DEM solver as a coupling partner. This file is the adapter between protocol messages
// and the DEM library; the library knows nothing of the protocol.
#include <omp.h>

#include <chrono>
#include <memory>

#include "cosim/common/hdf5_io.hpp"
#include "cosim/common/scene_sections.hpp"
#include "cosim/dem/probes.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/dem/scene_setup.hpp"
#include "cosim/protocol/probes.hpp"
#include "cosim/protocol/session_partner.hpp"
#include "cosim/protocol/validate.hpp"

namespace cosim::dem {
namespace {

namespace v1 = ::cosim::v1;
using protocol::PartnerFailure;

template <int D>
class SessionD : public protocol::PartnerSession {
 public:
  explicit SessionD(const scene::Scene& scene) : solver_(build_solver<D>(scene)) {}

  v1::InitReply init(const v1::InitRequest& request) override {
    const std::string& output_dir = request.output_dir();
    probes_ = protocol::PartnerProbes(request.probes(), D);
    for (const auto& probe : probes_.all()) {
      if (!probes::measured_by_solid(probe))
        throw PartnerFailure(v1::Error::CODE_BAD_SCENE,
                             "dem does not measure " + probes::kind_name(probe.kind) + " probes");
    }
    try {
      track_probed_walls(solver_, probes_.all());
    } catch (const std::invalid_argument& e) {
      throw PartnerFailure(v1::Error::CODE_BAD_SCENE, e.what());
    }
    frames_.emplace(output_dir, "solid", D);
    if (!request.resuming()) write_frame(0);  // else the frames come back with the checkpoint
    v1::InitReply reply;
    reply.set_max_stable_dt(solver_.stable_dt());
    reply.set_particle_count(solver_.particles().size());
    *reply.mutable_solids() = state();
    for (const auto& term : solver_.active_terms()) reply.add_active_terms(term);
    probes_.sample_all(measure(), reply.mutable_probes());
    return reply;
  }

  v1::AdvanceReply advance(const v1::AdvanceRequest& request) override {
    protocol::validate_advance_request(request, D);
    const auto start = std::chrono::steady_clock::now();
    auto& p = solver_.particles();
    const auto& f = request.forces();
    if (static_cast<std::size_t>(f.ids_size()) != p.size()) {
      throw PartnerFailure(v1::Error::CODE_BAD_MESSAGE,
                           "forces for " + std::to_string(f.ids_size()) +
                               " particles, the DEM has " + std::to_string(p.size()));
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int k = static_cast<int>(i);
      if (f.ids(k) != p.id[i]) {
        throw PartnerFailure(v1::Error::CODE_BAD_MESSAGE,
                             "forces[" + std::to_string(i) + "] are for particle id " +
                                 std::to_string(f.ids(k)) + ", expected id " +
                                 std::to_string(p.id[i]));
      }
      p.external_force[i](0) = f.fx(k);
      p.external_force[i](1) = f.fy(k);
      if constexpr (D == 3) p.external_force[i](2) = f.fz(k);
    }
    const PhaseSeconds before = solver_.phase_seconds();
    const TermTimes terms_before = solver_.term_evaluations();
    try {
      solver_.advance(request.dt(), request.subcycles());
    } catch (const DemError& e) {
      throw PartnerFailure(v1::Error::CODE_NUMERICAL, e.what());
    }
    if (request.write_frame()) write_frame(request.step() + 1);
    v1::AdvanceReply reply;
    reply.set_step(request.step());
    reply.set_time(request.time() + request.dt());
    reply.set_max_stable_dt(solver_.stable_dt());
    *reply.mutable_solids() = state();
    probes_.sample(request.sample_probes(), measure(), reply.mutable_probes());
    const PhaseSeconds& after = solver_.phase_seconds();
    const ContactSummary contacts = solver_.contact_summary();
    const EnergySummary energy = solver_.energy();
    auto stat = [&](const char* name, double value) { protocol::add_stat(reply, name, value); };
    stat("substeps", request.subcycles());
    stat("contacts", static_cast<double>(contacts.particle_contacts));
    stat("wall_contacts", static_cast<double>(contacts.wall_contacts));
    stat("max_overlap_ratio", contacts.max_overlap_ratio);
    // N: the particles' force on the walls
    protocol::add_vector_stat(reply, "wall_force", solver_.wall_force().data(), D);
    protocol::add_vector_stat(reply, "moving_wall_force", solver_.moving_wall_force().data(), D);
    stat("kinetic_energy", energy.kinetic + energy.rotational);
    stat("total_energy", energy.total());
    stat("seconds_neighbours", after.neighbours - before.neighbours);
    stat("seconds_contacts", after.contacts - before.contacts);
    stat("seconds_integration", after.integration - before.integration);
    // Evaluations of each term this step (contacts, particles or wall checks; only the terms
    // the scene switches on appear).
    for (const auto& term : solver_.enabled_terms()) {
      const auto calls = solver_.term_evaluations().calls(term) - terms_before.calls(term);
      protocol::add_stat(reply, ("term_evaluations." + term).c_str(), static_cast<double>(calls));
    }
    reply.set_compute_seconds(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return reply;
  }

  std::string checkpoint(const std::string& path) override {
    return io::write_checkpoint(path, "dem", frames_->frames_written(),
                                [&](io::StateWriter& file) { solver_.write_state(file); });
  }

  v1::RestoreReply restore(const v1::RestoreRequest& request) override {
    try {
      frames_->resume(
          io::read_checkpoint(request.path(), request.checksum(), "dem",
                              [&](const io::StateReader& file) { solver_.read_state(file); }));
    } catch (const std::runtime_error& e) {  // IoError or the solver's own refusal
      throw PartnerFailure(v1::Error::CODE_IO, e.what());
    }
    v1::RestoreReply reply;
    reply.set_step(request.step());
    reply.set_time(solver_.time());  // the file's own time: cosim checks it against the manifest
    reply.set_max_stable_dt(solver_.stable_dt());
    *reply.mutable_solids() = state();
    return reply;
  }

 private:
  protocol::PartnerProbes::Measure measure() const {
    return [this](const probes::Probe& probe) { return measure_probe(solver_, probe); };
  }

  v1::SolidState state() const {
    const auto& p = solver_.particles();
    v1::SolidState s;
    s.set_dimension(D);
    s.mutable_ids()->Assign(p.id.begin(), p.id.end());
    for (std::size_t i = 0; i < p.size(); ++i) {
      s.add_x(p.position[i](0));
      s.add_y(p.position[i](1));
      s.add_vx(p.velocity[i](0));
      s.add_vy(p.velocity[i](1));
      if constexpr (D == 3) {
        s.add_z(p.position[i](2));
        s.add_vz(p.velocity[i](2));
        s.add_wx(p.angular_velocity[i](0));
        s.add_wy(p.angular_velocity[i](1));
        s.add_wz(p.angular_velocity[i](2));
      } else {
        s.add_wz(p.angular_velocity[i](0));
      }
      s.add_diameter(2.0 * p.radius[i]);
      s.add_density(p.density[i]);
    }
    return s;
  }

  void write_frame(std::uint64_t step) {
    const auto& p = solver_.particles();
    const std::size_t n = p.size();
    std::vector<double> x[3], v[3], w[3], diameter(n), fixed(n);
    constexpr int S = D == 2 ? 1 : 3;
    for (int a = 0; a < 3; ++a) {
      x[a].resize(n);
      v[a].resize(n);
      w[a].resize(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < D; ++a) {
        x[a][i] = p.position[i](a);
        v[a][i] = p.velocity[i](a);
      }
      for (int a = 0; a < S; ++a) w[a][i] = p.angular_velocity[i](a);
      diameter[i] = 2.0 * p.radius[i];
      fixed[i] = p.fixed[i];
    }
    std::vector<const std::vector<double>*> position, velocity, spin;
    for (int a = 0; a < D; ++a) {
      position.push_back(&x[a]);
      velocity.push_back(&v[a]);
    }
    for (int a = 0; a < S; ++a) spin.push_back(&w[a]);
    frames_->write(step, solver_.time(), p.id, position,
                   {{"velocity", velocity},
                    {"angular_velocity", spin},
                    {"diameter", {&diameter}},
                    {"fixed", {&fixed}}});
  }

  DemSolver<D> solver_;
  protocol::PartnerProbes probes_;
  std::optional<io::FrameWriter> frames_;
};

// Builds the solver for the dimension the scene asks for.
std::unique_ptr<protocol::PartnerSession> make_session(const v1::InitRequest& request) {
  if (request.threads() > 0) omp_set_num_threads(static_cast<int>(request.threads()));
  try {
    const auto scene = scene::Scene::parse(
        request.scene_yaml(), request.scene_path(),
        scene::scene_schema(scene::unchecked_section("fluid"), solid_section_schema()));
    if (scene.dimension() == 2) return std::make_unique<SessionD<2>>(scene);
    return std::make_unique<SessionD<3>>(scene);
  } catch (const scene::SceneError& e) {
    throw PartnerFailure(v1::Error::CODE_BAD_SCENE, e.what());
  } catch (const DemError& e) {
    throw PartnerFailure(v1::Error::CODE_BAD_SCENE, e.what());
  }
}

}  // namespace
}  // namespace cosim::dem

int main() {
  cosim::protocol::PartnerIdentity identity;
  identity.role = cosim::v1::ROLE_SOLID;
  identity.code_name = "dem";
  identity.code_version = "0.1.0";
  identity.capabilities = {"subcycling", "moving-walls", "checkpoint",
                           cosim::protocol::kProbesCapability};
  cosim::protocol::SessionPartner partner(cosim::dem::make_session);
  return cosim::protocol::serve_partner(identity, partner);
}
