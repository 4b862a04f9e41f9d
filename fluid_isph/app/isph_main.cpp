// isph: the ISPH fluid solver as a coupling partner. This file is the adapter between protocol
// messages and the fluid library; the library knows nothing of the protocol.
#include <omp.h>

#include <chrono>
#include <memory>

#include "cosim/common/hdf5_io.hpp"
#include "cosim/common/scene_sections.hpp"
#include "cosim/isph/probes.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "cosim/isph/scene_setup.hpp"
#include "cosim/protocol/probes.hpp"
#include "cosim/protocol/session_partner.hpp"
#include "cosim/protocol/validate.hpp"

namespace cosim::isph {
namespace {

namespace v1 = ::cosim::v1;
using protocol::PartnerFailure;

template <int D>
SolidSample<D> sample_of(const v1::SolidState& state) {
  SolidSample<D> sample;
  const int n = state.ids_size();
  sample.id.assign(state.ids().begin(), state.ids().end());
  sample.diameter.assign(state.diameter().begin(), state.diameter().end());
  sample.density.assign(state.density().begin(), state.density().end());
  if (sample.density.size() != static_cast<std::size_t>(n)) sample.density.assign(n, 0.0);
  for (int k = 0; k < n; ++k) {
    Vec<D> x, v;
    x(0) = state.x(k);
    x(1) = state.y(k);
    v(0) = state.vx(k);
    v(1) = state.vy(k);
    if constexpr (D == 3) {
      x(2) = state.z(k);
      v(2) = state.vz(k);
    }
    sample.position.push_back(x);
    sample.velocity.push_back(v);
  }
  return sample;
}

// The fluid force on each solid, in the order of the solid state it answers.
template <int D>
v1::SolidForces forces_of(const v1::SolidState& solids, const IsphSolver<D>& solver) {
  v1::SolidForces forces;
  forces.set_dimension(D);
  forces.mutable_ids()->Assign(solids.ids().begin(), solids.ids().end());
  const auto& f = solver.exchange().force;
  for (int k = 0; k < solids.ids_size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const bool known = i < f.size();
    forces.add_fx(known ? f[i](0) : 0.0);
    forces.add_fy(known ? f[i](1) : 0.0);
    if constexpr (D == 3) forces.add_fz(known ? f[i](2) : 0.0);
  }
  return forces;
}

template <int D>
class SessionD : public protocol::PartnerSession {
 public:
  SessionD(const scene::Scene& scene, const v1::SolidState& solids)
      : solver_(build_solver<D>(scene, sample_of<D>(solids))) {}

  v1::InitReply init(const v1::InitRequest& request) override {
    const std::string& output_dir = request.output_dir();
    const v1::SolidState& solids = request.solids();
    take_solids(solids);
    std::optional<RelaxationResult> relaxed;
    if (solver_.couples_solids() && solids.ids_size() > 0) {
      try {
        relaxed = solver_.relax_initial_state();
      } catch (const IsphError& e) {
        throw PartnerFailure(v1::Error::CODE_NUMERICAL,
                             std::string("initial relaxation: ") + e.what());
      }
      solver_.refresh_exchange();
    }
    probes_ = protocol::PartnerProbes(request.probes(), D);
    for (const auto& probe : probes_.all()) {
      if (!probes::measured_by_fluid(probe))
        throw PartnerFailure(v1::Error::CODE_BAD_SCENE,
                             "isph does not measure " + probes::kind_name(probe.kind) + " probes");
    }
    track_probed_walls(solver_, probes_.all());
    output_dir_ = output_dir;
    frames_.emplace(output_dir, "fluid", D);
    if (!request.resuming()) write_frame(0);  // else the frames come back with the checkpoint
    v1::InitReply reply;
    reply.set_max_stable_dt(solver_.stable_dt());
    reply.set_particle_count(solver_.particles().fluid_count);
    *reply.mutable_forces() = forces_of<D>(solids, solver_);
    for (const auto& term : solver_.active_terms()) reply.add_active_terms(term);
    probes_.sample_all(measure(), reply.mutable_probes());
    if (relaxed) {
      reply.add_active_terms(
          "initial particle relaxation around the solids: " + std::to_string(relaxed->iterations) +
          " iterations, density error " + std::to_string(100.0 * relaxed->mean_density_error) +
          " % mean, " + std::to_string(100.0 * relaxed->density_error) + " % largest");
    }
    return reply;
  }

  v1::AdvanceReply advance(const v1::AdvanceRequest& request) override {
    protocol::validate_advance_request(request, D);
    take_solids(request.solids());
    const auto start = std::chrono::steady_clock::now();
    const IsphPhaseSeconds before = solver_.phase_seconds();
    const TermTimes terms_before = solver_.term_times();
    try {
      solver_.step(request.dt());
    } catch (const IsphError& e) {
      throw PartnerFailure(v1::Error::CODE_NUMERICAL, std::string(e.what()) + dump(request.step()));
    }
    if (request.write_frame()) write_frame(request.step() + 1);
    v1::AdvanceReply reply;
    reply.set_step(request.step());
    reply.set_time(request.time() + request.dt());
    reply.set_max_stable_dt(solver_.stable_dt());
    *reply.mutable_forces() = forces_of<D>(request.solids(), solver_);
    const auto probes_start = std::chrono::steady_clock::now();
    probes_.sample(request.sample_probes(), measure(), reply.mutable_probes());
    const double probe_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - probes_start).count();
    const IsphStepStats& st = solver_.last_stats();
    const IsphPhaseSeconds& after = solver_.phase_seconds();
    auto stat = [&](const char* name, double value) { protocol::add_stat(reply, name, value); };
    stat("ppe_iterations", st.ppe_iterations);
    stat("ppe_residual", st.ppe_residual);
    stat("ppe_unknowns", static_cast<double>(st.unknowns));
    stat("surface_particles", static_cast<double>(st.surface_particles));
    stat("density_error_mean", st.density_error_mean);
    stat("density_error_max", st.density_error_max);
    stat("max_speed", st.max_speed);
    // N (N/m in 2D): the fluid's force on the walls
    protocol::add_vector_stat(reply, "wall_force", st.wall_force.data(), D);
    protocol::add_vector_stat(reply, "moving_wall_force", st.moving_wall_force.data(), D);
    stat("seconds_neighbours", after.neighbours - before.neighbours);
    stat("seconds_ppe_assembly", after.assembly - before.assembly);
    stat("seconds_ppe_solve", after.solve - before.solve);
    stat("seconds_other", after.other - before.other);
    if (!probes_.all().empty()) stat("seconds_probes", probe_seconds);
    // Time per physical term this step (only the terms the scene names appear).
    for (const auto& term : solver_.term_times().entries()) {
      protocol::add_stat(reply, ("term_seconds." + term.name).c_str(),
                         term.seconds - terms_before.seconds(term.name));
    }
    reply.set_compute_seconds(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return reply;
  }

  std::string checkpoint(const std::string& path) override {
    solver_.forget_preconditioner();  // the resumed run starts without it too
    return io::write_checkpoint(path, "isph", frames_->frames_written(),
                                [&](io::StateWriter& file) { solver_.write_state(file); });
  }

  v1::RestoreReply restore(const v1::RestoreRequest& request) override {
    try {
      frames_->resume(
          io::read_checkpoint(request.path(), request.checksum(), "isph",
                              [&](const io::StateReader& file) { solver_.read_state(file); }));
    } catch (const std::runtime_error& e) {  // IoError or the solver's own refusal
      throw PartnerFailure(v1::Error::CODE_IO, e.what());
    }
    v1::RestoreReply reply;
    reply.set_step(request.step());
    reply.set_time(solver_.time());  // the file's own time: cosim checks it against the manifest
    reply.set_max_stable_dt(solver_.stable_dt());
    return reply;
  }

 private:
  protocol::PartnerProbes::Measure measure() const {
    return [this](const probes::Probe& probe) { return measure_probe(solver_, probe); };
  }

  void take_solids(const v1::SolidState& solids) {
    try {
      solver_.set_solids(sample_of<D>(solids));
    } catch (const IsphError& e) {
      throw PartnerFailure(v1::Error::CODE_BAD_SCENE, e.what());
    }
  }

  // On a numerical failure the state is kept for inspection rather than lost.
  std::string dump(std::uint64_t step) {
    const std::string path = output_dir_ + "/failure_fluid_step_" + std::to_string(step) + ".h5";
    try {
      io::StateWriter file(path);
      file.attribute("code", std::string("isph"));
      solver_.write_state(file);
      file.commit();
      return "; state dumped to " + path;
    } catch (const std::exception& e) {
      return std::string("; the state dump failed too: ") + e.what();
    }
  }

  void write_frame(std::uint64_t step) {
    const auto& p = solver_.particles();
    const std::size_t n = p.size();
    std::vector<double> x[3], v[3], surface(n), boundary(n);
    for (int a = 0; a < D; ++a) {
      x[a].resize(n);
      v[a].resize(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < D; ++a) {
        x[a][i] = p.position[i](a);
        v[a][i] = p.velocity[i](a);
      }
      surface[i] = p.free_surface[i];
      boundary[i] = p.is_fluid(i) ? 0.0 : 1.0;
    }
    std::vector<const std::vector<double>*> position, velocity;
    for (int a = 0; a < D; ++a) {
      position.push_back(&x[a]);
      velocity.push_back(&v[a]);
    }
    frames_->write(step, solver_.time(), p.id, position,
                   {{"velocity", velocity},
                    {"pressure", {&p.pressure}},
                    {"density", {&p.density}},
                    {"porosity", {&p.porosity}},
                    {"free_surface", {&surface}},
                    {"boundary", {&boundary}}});
  }

  IsphSolver<D> solver_;
  protocol::PartnerProbes probes_;
  std::string output_dir_;
  std::optional<io::FrameWriter> frames_;
};

// Builds the solver for the dimension the scene asks for.
std::unique_ptr<protocol::PartnerSession> make_session(const v1::InitRequest& request) {
  if (request.threads() > 0) omp_set_num_threads(static_cast<int>(request.threads()));
  try {
    const auto scene = scene::Scene::parse(
        request.scene_yaml(), request.scene_path(),
        scene::scene_schema(fluid_section_schema(), scene::unchecked_section("solid")));
    protocol::validate_solid_state_or_none(request.solids(),
                                           static_cast<unsigned>(scene.dimension()));
    if (scene.dimension() == 2) return std::make_unique<SessionD<2>>(scene, request.solids());
    return std::make_unique<SessionD<3>>(scene, request.solids());
  } catch (const scene::SceneError& e) {
    throw PartnerFailure(v1::Error::CODE_BAD_SCENE, e.what());
  } catch (const IsphError& e) {
    throw PartnerFailure(v1::Error::CODE_BAD_SCENE, e.what());
  }
}

}  // namespace
}  // namespace cosim::isph

int main() {
  cosim::protocol::PartnerIdentity identity;
  identity.role = cosim::v1::ROLE_FLUID;
  identity.code_name = "isph";
  identity.code_version = "0.1.0";
  identity.capabilities = {"checkpoint", "moving-walls", "porous-zones", "solid-coupling",
                           cosim::protocol::kProbesCapability};
  cosim::protocol::SessionPartner partner(cosim::isph::make_session);
  return cosim::protocol::serve_partner(identity, partner);
}
