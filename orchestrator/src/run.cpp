#include "cosim/orchestrator/run.hpp"

#include <google/protobuf/util/message_differencer.h>
#include <signal.h>
#include <sys/stat.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "cosim/common/hdf5_io.hpp"
#include "cosim/common/scene.hpp"
#include "cosim/common/scene_sections.hpp"
#include "cosim/dem/scene_schema.hpp"
#include "cosim/isph/scene_schema.hpp"
#include "cosim/orchestrator/checkpoint.hpp"
#include "cosim/orchestrator/partner_link.hpp"
#include "cosim/orchestrator/probe_recorder.hpp"
#include "cosim/orchestrator/reporting.hpp"
#include "cosim/orchestrator/run_folder.hpp"
#include "cosim/protocol/probes.hpp"
#include "cosim/protocol/validate.hpp"

namespace cosim::orchestrator {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

scene::Key full_scene_schema() {
  return scene::scene_schema(isph::fluid_section_schema(), dem::solid_section_schema());
}

scene::Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return scene::Scene::load(path, full_scene_schema());  // throws, naming the file
  std::ostringstream text;
  text << in.rdbuf();
  return scene::Scene::parse(text.str(), path, scene_schema_for(text.str()));
}

scene::Key scene_schema_for(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return full_scene_schema();  // the parser reports what is wrong with the text
  }
  auto built_in = [&](const char* role, const char* name) {
    const YAML::Node section = root.IsMap() ? root[role] : YAML::Node();
    const YAML::Node executable = section.IsMap() ? section["executable"] : YAML::Node();
    return !executable.IsScalar() || fs::path(executable.Scalar()).filename() == name;
  };
  return scene::scene_schema(built_in("fluid", "isph") ? isph::fluid_section_schema()
                                                       : scene::foreign_partner_section("fluid"),
                             built_in("solid", "dem") ? dem::solid_section_schema()
                                                      : scene::foreign_partner_section("solid"));
}

namespace {

// In the run folder: the folder of the scene the run was started with (one line).
constexpr const char* kSceneFolderFile = "scene_folder";

// Set from the signal handler: the loop finishes the step, checkpoints and stops; a wait on a
// partner that does not answer ends (PartnerLink::watch_signals).
std::atomic<int> pending_signal{0};
std::atomic<int> stop_signals{0};
extern "C" void on_stop_signal(int signal_number) {
  pending_signal = signal_number;
  stop_signals.fetch_add(1);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string random_hex(std::size_t bytes) {
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  std::string raw(bytes, '\0');
  if (!urandom.read(raw.data(), static_cast<std::streamsize>(bytes))) {
    throw std::runtime_error("cannot read /dev/urandom for the session token");
  }
  static const char* digits = "0123456789abcdef";
  std::string hex;
  for (unsigned char c : raw) {
    hex += digits[c >> 4];
    hex += digits[c & 15];
  }
  return hex;
}

// Private folder for the ipc sockets and key files: mode 0700, removed when the run ends.
// It lives under $XDG_RUNTIME_DIR or /tmp because Unix socket paths are limited to 107 bytes.
class PrivateFolder {
 public:
  PrivateFolder() {
    const char* base = std::getenv("XDG_RUNTIME_DIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/cosim-XXXXXX";
    if (!mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a private folder " + pattern);
    path_ = pattern;
    chmod(path_.c_str(), S_IRWXU);
  }
  ~PrivateFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

v1::SolidForces zero_forces(const v1::SolidState& solids) {
  v1::SolidForces forces;
  forces.set_dimension(solids.dimension());
  *forces.mutable_ids() = solids.ids();
  forces.mutable_fx()->Resize(solids.ids_size(), 0.0);
  forces.mutable_fy()->Resize(solids.ids_size(), 0.0);
  if (solids.dimension() == 3) forces.mutable_fz()->Resize(solids.ids_size(), 0.0);
  return forces;
}

std::string join(const google::protobuf::RepeatedPtrField<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "(none reported)" : text;
}

class Coupler {
 public:
  // scene_dir: where relative executables are found (the original scene's folder).
  Coupler(scene::Scene scene, std::string run_dir, std::string scene_dir)
      : scene_(std::move(scene)),
        scene_dir_(std::move(scene_dir)),
        run_dir_(std::move(run_dir)),
        frames_dir_(run_dir_ + "/frames"),
        checkpoints_dir_(run_dir_ + "/checkpoints"),
        token_(random_hex(16)),
        probes_(scene_) {
    const auto& root = scene_.root();
    t_end_ = root["time"]["end"].as<double>();
    dt_max_ = root["time"]["dt"].as<double>();
    dt_min_ = root["time"]["dt_min"].as<double>();
    adaptive_ = root["time"]["adaptive"].as<bool>();
    const auto& coupling = root["coupling"];
    parallel_ = coupling["scheme"].as<std::string>() == "parallel";
    timeout_ =
        std::chrono::milliseconds(static_cast<long>(coupling["timeout"].as<double>() * 1000.0));
    fixed_subcycles_ = coupling["subcycles"].as<std::uint32_t>();
    max_message_bytes_ = coupling["max_message_bytes"].as<std::size_t>();
    frame_interval_ = root["output"]["frame_interval"].as<double>();
    checkpoint_interval_ = root["checkpoint"]["interval"].as<double>();
    checkpoint_keep_ = root["checkpoint"]["keep"].as<std::size_t>();
    fs::create_directories(frames_dir_);
    fs::create_directories(checkpoints_dir_);
  }

  ~Coupler() { abort_partners("the orchestrator is stopping"); }

  // Each checkpoint adds the files written so far to the folder's record.
  void record_files_into(RunFolder* folder) { folder_ = folder; }

  void start_partners() {
    for (const char* role : {"solid", "fluid"}) {
      if (scene_.has(role))
        start_partner(role);
      else
        spdlog::info("no '{}' section in the scene: no {} process is started", role, role);
    }
    if (fluid_ && solid_) {
      fluid_->watch_also(&*solid_);
      solid_->watch_also(&*fluid_);
    }
    for (auto* link : links()) link->handshake(token_);
    for (auto* link : links()) {
      spdlog::info("{} connected: protocol v{}, version '{}'", link->describe(),
                   protocol::kProtocolVersion, link->code_version());
    }
  }

  // resuming: a Restore follows, and the partners are told so (they write no t0 frame).
  void initialize(bool resuming) {
    const std::string scene_text = scene_.text();
    if (solid_) {
      auto request = init_request("solid");
      request.mutable_init()->set_resuming(resuming);
      const auto reply = solid_->request(std::move(request), v1::Envelope::kInitReply, "Init");
      solids_ = reply.init_reply().solids();
      checked(*solid_, [&] {
        protocol::validate_solid_state(solids_, static_cast<unsigned>(scene_.dimension()));
      });
      solid_dt_ = solid_->checked_stable_dt(reply.init_reply().max_stable_dt());
      solid_start_samples_ = reply.init_reply().probes();
      checked(*solid_, [&] {
        protocol::validate_probe_samples(solid_start_samples_, probes_.for_solid(), dimension());
      });
      spdlog::info("solid: {} particles; active terms: {}", reply.init_reply().particle_count(),
                   join(reply.init_reply().active_terms()));
    } else {
      solids_.set_dimension(static_cast<std::uint32_t>(scene_.dimension()));
    }
    if (fluid_) {
      auto request = init_request("fluid");
      request.mutable_init()->set_resuming(resuming);
      *request.mutable_init()->mutable_solids() = solids_;
      const auto reply = fluid_->request(std::move(request), v1::Envelope::kInitReply, "Init");
      forces_ = reply.init_reply().forces();
      checked(*fluid_, [&] { protocol::validate_solid_forces(forces_, solids_); });
      fluid_dt_ = fluid_->checked_stable_dt(reply.init_reply().max_stable_dt());
      fluid_start_samples_ = reply.init_reply().probes();
      checked(*fluid_, [&] {
        protocol::validate_probe_samples(fluid_start_samples_, probes_.for_fluid(), dimension());
      });
      spdlog::info("fluid: {} particles; active terms: {}", reply.init_reply().particle_count(),
                   join(reply.init_reply().active_terms()));
    } else {
      forces_ = zero_forces(solids_);
    }
  }

  void restore(const Manifest& manifest) {
    for (const char* role : {"fluid", "solid"}) {
      if (scene_.has(role) != (manifest.partners.count(role) > 0)) {
        throw CheckpointError(std::string("the checkpoint ") +
                              (scene_.has(role) ? "lacks" : "has") + " a " + role +
                              " file but the scene " + (scene_.has(role) ? "has" : "has no") +
                              " '" + role + "' section");
      }
    }
    const CouplingData data =
        read_coupling_data(manifest.coupling.path, manifest.coupling.checksum);
    // The manifest is a text file anyone can edit: its step and time must be those of the
    // files it names (cosim's own coupling data exactly, each partner's to 1e-9).
    if ((data.step && *data.step != manifest.step) || (data.time && *data.time != manifest.time)) {
      throw CheckpointError(fmt::format(
          "the manifest says step {} at t = {} s, but its coupling data '{}' were written at step "
          "{} at t = {} s: the manifest was edited or belongs to another checkpoint",
          manifest.step, manifest.time, manifest.coupling.path,
          data.step ? std::to_string(*data.step) : "?", data.time ? *data.time : manifest.time));
    }
    for (auto* link : links()) {
      const auto& file = manifest.partners.at(protocol::role_name(link->role()));
      v1::Envelope request;
      auto* r = request.mutable_restore();
      r->set_path(file.path);
      r->set_checksum(file.checksum);
      r->set_step(manifest.step);
      r->set_time(manifest.time);
      const auto reply = link->request(std::move(request), v1::Envelope::kRestoreReply, "Restore");
      const auto& restored = reply.restore_reply();
      if (restored.step() != manifest.step || !(std::abs(restored.time() - manifest.time) <=
                                                1e-9 * std::max(1.0, std::abs(manifest.time)))) {
        throw CheckpointError(fmt::format(
            "{} restored '{}' to step {} at t = {} s, but the manifest says step {} at t = {} s: "
            "the file belongs to another checkpoint",
            link->describe(), file.path, restored.step(), restored.time(), manifest.step,
            manifest.time));
      }
      link->checked_stable_dt(restored.max_stable_dt());
      if (link->role() == v1::ROLE_SOLID && !google::protobuf::util::MessageDifferencer::Equals(
                                                reply.restore_reply().solids(), data.solids)) {
        throw CheckpointError("the solid state restored by " + link->describe() + " from '" +
                              file.path + "' differs from the coupling data in '" +
                              manifest.coupling.path + "'");
      }
    }
    // Checkpoints after this one belong to the part of the run that is being redone; they are
    // deleted once the resumed run has written a checkpoint of its own, so that a resumed run
    // that stops at once loses none.
    for (const auto& entry : fs::directory_iterator(checkpoints_dir_)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_directory() && name.size() == 14 && name.rfind("step_", 0) == 0 &&
          name.find_first_not_of("0123456789", 5) == std::string::npos &&
          std::stoull(name.substr(5)) > manifest.step) {
        superseded_.push_back(entry.path().string());
      }
    }
    solids_ = data.solids;
    forces_ = data.forces;
    fluid_dt_ = data.fluid_max_dt;
    solid_dt_ = data.solid_max_dt;
    step_ = manifest.step;
    time_ = manifest.time;
    time_compensation_ = data.time_compensation;
    restored_ = true;
    spdlog::info("restored step {} at t = {} s from the checkpoint", step_, time_);
  }

  // Returns true when the scene's end time was reached.
  bool run(std::optional<std::uint64_t> stop_at_step) {
    MetricsCsv metrics(run_dir_ + "/metrics.csv", step_);
    if (!probes_.empty()) {
      probes_.open(run_dir_ + "/probes.csv", restored_, step_);
      probes_.schedule_from(time_);
      if (!restored_) {
        probes_.record(step_, time_, probes_.all(), fluid_ ? &fluid_start_samples_ : nullptr,
                       solid_ ? &solid_start_samples_ : nullptr, solids_);
      }
    }
    Progress progress(Progress::mode_from(scene_.root()["output"]["progress"].as<std::string>()),
                      time_, t_end_);
    next_frame_ = next_multiple(frame_interval_);
    next_checkpoint_ = next_multiple(checkpoint_interval_);
    bool stopped_early = false;
    while (!finished()) {
      if (stop_at_step && step_ >= *stop_at_step) {
        spdlog::info("stopping after step {} as asked (--stop-at-step)", step_);
        stopped_early = true;
        break;
      }
      take_step(metrics);
      progress.update(step_, time_);
      if (checkpoint_interval_ > 0 && time_ >= next_checkpoint_ - 1e-9 * dt_max_ && !finished()) {
        checkpoint();
        next_checkpoint_ = next_multiple(checkpoint_interval_);
      }
      if (pending_signal) {
        progress.finish();
        spdlog::warn("signal {} received: writing a checkpoint at step {} and stopping",
                     pending_signal.load(), step_);
        stopped_early = true;
        break;
      }
    }
    progress.update(step_, time_, true);
    progress.finish();
    checkpoint();
    return !stopped_early;
  }

  void shutdown(const std::string& reason) {
    for (auto* link : links()) link->shutdown(reason);
    fluid_.reset();
    solid_.reset();
  }

  void abort_partners(const std::string& reason) {
    for (auto* link : links()) link->abort(reason);
    fluid_.reset();
    solid_.reset();
  }

  std::uint64_t step() const { return step_; }
  double time() const { return time_; }

 private:
  void start_partner(const std::string& role) {
    const auto& section = scene_.root()[role];
    const std::string program =
        resolve_executable(section["executable"].as<std::string>(), scene_dir_);
    std::vector<std::string> arguments;
    for (const auto& a : section["arguments"]) arguments.push_back(a.as<std::string>());

    const auto& coupling = scene_.root()["coupling"];
    const std::string transport = coupling["transport"].as<std::string>();
    std::string bind_address;
    std::optional<protocol::CurveServerConfig> server;
    std::map<std::string, std::string> env;
    if (transport == "ipc") {
      bind_address = "ipc://" + private_.path() + "/" + role + ".sock";
    } else {
      const int base_port = coupling["port"].as<int>();
      const int port = base_port == 0 ? 0 : base_port + (role == "solid" ? 1 : 0);
      std::string address = coupling["address"].as<std::string>();
      if (address == "localhost") address = "127.0.0.1";  // ZeroMQ binds addresses, not names
      bind_address =
          "tcp://" + address + ":" + (port == 0 ? std::string("*") : std::to_string(port));
      if (transport == "curve") {
        server = protocol::CurveServerConfig{protocol::generate_curve_keypair(), ""};
        const auto client = protocol::generate_curve_keypair();
        server->allowed_client_public_key = client.public_key;
        const std::string keyfile = private_.path() + "/" + role + ".keys";
        {
          std::ofstream keys(keyfile);
          keys << server->server.public_key << '\n'
               << client.public_key << '\n'
               << client.secret_key << '\n';
        }
        chmod(keyfile.c_str(), S_IRUSR | S_IWUSR);
        env["COSIM_CURVE_KEYFILE"] = keyfile;
      }
    }
    protocol::Channel channel = protocol::Channel::bind(bind_address, max_message_bytes_, server);
    std::string connect_address = channel.endpoint();
    // A wildcard bind is reached through loopback by a local partner.
    if (auto pos = connect_address.find("0.0.0.0"); pos != std::string::npos) {
      connect_address.replace(pos, 7, "127.0.0.1");
    }
    env["COSIM_ROLE"] = role;
    env["COSIM_ENDPOINT"] = connect_address;
    env["COSIM_SESSION_TOKEN"] = token_;
    env["COSIM_TIMEOUT_S"] = std::to_string(timeout_.count() / 1000.0);
    env["COSIM_MAX_MESSAGE_BYTES"] = std::to_string(max_message_bytes_);
    if (const int threads = section["threads"].as<int>(); threads > 0) {
      env["OMP_NUM_THREADS"] = std::to_string(threads);
    }
    PartnerProcess process = PartnerProcess::start(program, arguments, env);
    spdlog::info("started {} partner {} (pid {}) on {}", role, program, process.pid(),
                 connect_address);
    auto& slot = role == "fluid" ? fluid_ : solid_;
    slot.emplace(role == "fluid" ? v1::ROLE_FLUID : v1::ROLE_SOLID, program, std::move(channel),
                 std::move(process), timeout_);
    slot->watch_signals(&stop_signals);
  }

  v1::Envelope init_request(const std::string& role) const {
    v1::Envelope envelope;
    auto* init = envelope.mutable_init();
    init->set_scene_path(fs::absolute(scene_.path()).string());
    init->set_scene_yaml(scene_.text());
    init->set_output_dir(fs::absolute(frames_dir_).string());
    init->set_threads(scene_.root()[role]["threads"].as<std::uint32_t>());
    const PartnerLink& link = role == "fluid" ? *fluid_ : *solid_;
    const auto& measured = role == "fluid" ? probes_.for_fluid() : probes_.for_solid();
    if (!measured.empty() && !link.offers(protocol::kProbesCapability)) {
      throw std::runtime_error(fmt::format(
          "the scene's probe '{}' needs the {} partner to measure it, and {} does not announce "
          "the '{}' capability (docs/protocol.md, \"Probes\"); remove the probe or use a {} "
          "partner that measures probes",
          measured.front()->name, role, link.describe(), protocol::kProbesCapability, role));
    }
    for (const auto* probe : measured) *init->add_probes() = protocol::probe_message(*probe);
    return envelope;
  }

  unsigned dimension() const { return static_cast<unsigned>(scene_.dimension()); }

  std::vector<PartnerLink*> links() {
    std::vector<PartnerLink*> out;
    if (fluid_) out.push_back(&*fluid_);
    if (solid_) out.push_back(&*solid_);
    return out;
  }

  bool finished() const { return time_ >= t_end_ - 1e-9 * dt_max_; }

  double next_multiple(double interval) const {
    if (interval <= 0) return std::numeric_limits<double>::infinity();
    return (std::floor(time_ / interval + 1e-9) + 1.0) * interval;
  }

  double choose_dt() const {
    double dt = dt_max_;
    if (fluid_dt_ < dt * (1.0 - 1e-12)) {
      if (!adaptive_) {
        throw std::runtime_error(fmt::format(
            "the fluid partner needs a step of at most {:.6g} s for stability but time.dt is "
            "{:.6g} s and time.adaptive is false",
            fluid_dt_, dt_max_));
      }
      dt = fluid_dt_;
    }
    if (dt < dt_min_) {
      throw std::runtime_error(fmt::format(
          "the fluid partner needs a step of {:.6g} s, below time.dt_min = {:.6g} s: the run is "
          "stopped rather than continued on a collapsing step",
          dt, dt_min_));
    }
    // Never end on a sliver of a step: a solver whose source terms scale with 1/dt^2 (the
    // density relaxation of ISPH) would see a pressure spike. Two steps of at least dt/2 instead.
    const double remaining = t_end_ - time_;
    if (remaining <= dt * (1.0 + 1e-9)) return remaining;
    if (remaining < (2.0 - 1e-6) * dt) return 0.5 * remaining;
    return dt;
  }

  std::uint32_t choose_subcycles(double dt) {
    if (fixed_subcycles_ > 0) return fixed_subcycles_;
    if (!std::isfinite(solid_dt_)) return 1;  // positive: checked_stable_dt
    const double needed = std::max(1.0, std::ceil(dt / solid_dt_ * (1.0 - 1e-12)));
    if (needed > protocol::kMaxSubcycles) {
      solid_->invalid_data(fmt::format(
          "max_stable_dt is {:.6g} s: {:.6g} subcycles of the coupling step {:.6g} s, above the "
          "{} a step may have",
          solid_dt_, needed, dt, protocol::kMaxSubcycles));
    }
    return static_cast<std::uint32_t>(needed);
  }

  // Runs a check of a partner's data; a ProtocolError becomes a fault that names the partner.
  template <typename Check>
  static void checked(PartnerLink& link, Check&& check) {
    try {
      check();
    } catch (const protocol::ProtocolError& e) {
      link.invalid_data(e.what());
    }
  }

  // Says when the step adapts to the partners' stability limits: the first time the fluid's
  // limit cuts time.dt, each time the cut changes by a factor of two, and when it ends; the
  // same for the DEM subcycles.
  void report_adaptation(double dt, std::uint32_t subcycles) {
    const bool cut = fluid_dt_ < dt_max_ * (1.0 - 1e-12);
    if (cut && (logged_dt_ == 0.0 || dt < 0.5 * logged_dt_ || dt > 2.0 * logged_dt_)) {
      spdlog::info(
          "step {} (t = {:.6g} s): coupling step reduced to {:.4g} s (time.dt {:.4g} s) by the "
          "fluid's stability limit (CFL, viscous, gravity or drag relaxation)",
          step_, time_, dt, dt_max_);
      logged_dt_ = dt;
    } else if (!cut && logged_dt_ > 0.0) {
      spdlog::info("step {} (t = {:.6g} s): coupling step back to time.dt = {:.4g} s", step_, time_,
                   dt_max_);
      logged_dt_ = 0.0;
    }
    if (solid_ && fixed_subcycles_ == 0 && subcycles > 1 &&
        (logged_subcycles_ == 0 || subcycles >= 2 * logged_subcycles_ ||
         2 * subcycles <= logged_subcycles_)) {
      spdlog::info(
          "step {} (t = {:.6g} s): {} DEM substeps per coupling step (solid stable step "
          "{:.4g} s)",
          step_, time_, subcycles, solid_dt_);
      logged_subcycles_ = subcycles;
    }
  }

  void take_step(MetricsCsv& metrics) {
    const auto step_start = Clock::now();
    const double dt = choose_dt();
    const std::uint32_t subcycles = choose_subcycles(dt);
    report_adaptation(dt, subcycles);
    const bool last = time_ + dt >= t_end_ - 1e-9 * dt_max_;
    const bool frame = last || time_ + dt >= next_frame_ - 1e-9 * dt;
    v1::Envelope request;
    auto* a = request.mutable_advance();
    a->set_step(step_);
    a->set_time(time_);
    a->set_dt(dt);
    a->set_subcycles(subcycles);
    a->set_write_frame(frame);
    const ProbeRecorder::Due due = probes_.due(time_, dt);

    StepTimings timings;
    std::optional<v1::AdvanceReply> fluid_reply, solid_reply;
    auto fluid_request = [&] {
      v1::Envelope r = request;
      *r.mutable_advance()->mutable_solids() = solids_;
      for (const auto* probe : due.fluid) r.mutable_advance()->add_sample_probes(probe->id);
      fluid_->send(std::move(r));
    };
    auto fluid_answer = [&] {
      fluid_reply = fluid_->await(v1::Envelope::kAdvanceReply, "Advance").advance_reply();
      checked(*fluid_, [&] {
        protocol::validate_advance_reply(*fluid_reply, step_, time_ + dt);
        protocol::validate_solid_forces(fluid_reply->forces(), solids_);
        protocol::validate_probe_samples(fluid_reply->probes(), due.fluid, dimension());
      });
    };
    auto solid_request = [&](const v1::SolidForces& forces) {
      v1::Envelope r = request;
      *r.mutable_advance()->mutable_forces() = forces;
      for (const auto* probe : due.solid) r.mutable_advance()->add_sample_probes(probe->id);
      solid_->send(std::move(r));
    };
    auto solid_answer = [&] {
      solid_reply = solid_->await(v1::Envelope::kAdvanceReply, "Advance").advance_reply();
      checked(*solid_, [&] {
        protocol::validate_advance_reply(*solid_reply, step_, time_ + dt);
        protocol::validate_solid_state(solid_reply->solids(),
                                       static_cast<unsigned>(scene_.dimension()));
        protocol::validate_same_solids(solid_reply->solids(), solids_);
        protocol::validate_probe_samples(solid_reply->probes(), due.solid, dimension());
      });
    };
    if (parallel_) {
      // Both at once; the solid uses the forces of the previous step.
      if (fluid_) fluid_request();
      if (solid_) solid_request(forces_);
      if (fluid_) fluid_answer();
      if (solid_) solid_answer();
    } else {
      if (fluid_) {
        fluid_request();
        fluid_answer();
      }
      if (solid_) {
        solid_request(fluid_ ? fluid_reply->forces() : forces_);
        solid_answer();
      }
    }
    if (fluid_reply) {
      forces_ = fluid_reply->forces();
      fluid_dt_ = fluid_->checked_stable_dt(fluid_reply->max_stable_dt());
      timings.fluid = fluid_reply->compute_seconds();
    }
    if (solid_reply) {
      solids_ = solid_reply->solids();
      solid_dt_ = solid_->checked_stable_dt(solid_reply->max_stable_dt());
      timings.solid = solid_reply->compute_seconds();
      if (!fluid_) forces_ = zero_forces(solids_);
    }
    timings.step = seconds_since(step_start);
    const double computing =
        parallel_ ? std::max(timings.fluid, timings.solid) : timings.fluid + timings.solid;
    timings.exchange = std::max(0.0, timings.step - computing);
    metrics.row(step_, time_ + dt, dt, subcycles, timings,
                fluid_reply ? &fluid_reply->stats() : nullptr,
                solid_reply ? &solid_reply->stats() : nullptr);
    if (due.any()) {
      probes_.record(step_ + 1, time_ + dt, due, fluid_reply ? &fluid_reply->probes() : nullptr,
                     solid_reply ? &solid_reply->probes() : nullptr, solids_);
    }
    for (auto* link : links()) link->set_last_completed(step_, true);
    // Compensated (Kahan) sum: 10^6 steps of 1e-4 s end at 100 s, not 99.99999999x s.
    const double increment = dt - time_compensation_;
    const double sum = time_ + increment;
    time_compensation_ = (sum - time_) - increment;
    time_ = sum;
    ++step_;
    if (frame && frame_interval_ > 0) next_frame_ = next_multiple(frame_interval_);
  }

  void checkpoint() {
    char name[32];
    std::snprintf(name, sizeof name, "step_%09llu", static_cast<unsigned long long>(step_));
    const std::string folder = checkpoints_dir_ + "/" + name;
    fs::create_directories(folder);
    Manifest manifest;
    manifest.step = step_;
    manifest.time = time_;
    manifest.scene_path = fs::absolute(run_dir_ + "/scene.yaml").string();
    manifest.scene_checksum = io::file_checksum(manifest.scene_path);
    for (auto* link : links()) {
      const std::string role = protocol::role_name(link->role());
      v1::Envelope request;
      request.mutable_checkpoint()->set_step(step_);
      request.mutable_checkpoint()->set_time(time_);
      request.mutable_checkpoint()->set_path(fs::absolute(folder + "/" + role + ".h5").string());
      link->send(std::move(request));
    }
    for (auto* link : links()) {
      const auto reply =
          link->await(v1::Envelope::kCheckpointReply, "Checkpoint").checkpoint_reply();
      const std::string actual =
          fs::exists(reply.path()) ? io::file_checksum(reply.path()) : "missing";
      if (actual != reply.checksum()) {
        throw PartnerFault(link->describe() + " reported checkpoint '" + reply.path() +
                           "' with checksum " + reply.checksum() + " but the file has " + actual);
      }
      manifest.partners[protocol::role_name(link->role())] = {reply.path(), reply.checksum(),
                                                              link->code_name()};
    }
    CouplingData data;
    data.step = step_;
    data.time = time_;
    data.fluid_max_dt = fluid_dt_;
    data.solid_max_dt = solid_dt_;
    data.time_compensation = time_compensation_;
    data.solids = solids_;
    data.forces = forces_;
    manifest.coupling.path = fs::absolute(folder + "/coupling.h5").string();
    manifest.coupling.checksum = write_coupling_data(manifest.coupling.path, data);
    write_manifest(manifest, folder);
    // latest.yaml is written last: it only ever names a complete checkpoint.
    write_manifest(manifest, checkpoints_dir_, "latest.yaml");
    for (const auto& old : superseded_) {
      if (fs::path(old) != fs::path(folder)) fs::remove_all(old);
    }
    superseded_.clear();
    if (folder_) folder_->record_new_files();
    spdlog::info("checkpoint at step {} (t = {} s): {}/manifest.yaml", step_, time_, folder);
    prune_checkpoints();
  }

  void prune_checkpoints() {
    std::vector<fs::path> folders;
    for (const auto& entry : fs::directory_iterator(checkpoints_dir_)) {
      if (entry.is_directory() && entry.path().filename().string().rfind("step_", 0) == 0) {
        folders.push_back(entry.path());
      }
    }
    std::sort(folders.begin(), folders.end());
    while (folders.size() > checkpoint_keep_) {
      fs::remove_all(folders.front());
      folders.erase(folders.begin());
    }
  }

  scene::Scene scene_;
  std::string scene_dir_;
  std::string run_dir_, frames_dir_, checkpoints_dir_;
  std::string token_;
  ProbeRecorder probes_;
  Samples fluid_start_samples_, solid_start_samples_;  // the probes at t = 0, from Init
  bool restored_ = false;
  PrivateFolder private_;
  std::optional<PartnerLink> fluid_, solid_;
  RunFolder* folder_ = nullptr;
  std::vector<std::string> superseded_;  // checkpoints after the one restored
  v1::SolidState solids_;
  v1::SolidForces forces_;
  double fluid_dt_ = std::numeric_limits<double>::infinity();
  double solid_dt_ = std::numeric_limits<double>::infinity();
  std::uint64_t step_ = 0;
  double time_ = 0.0;
  double time_compensation_ = 0.0;  // s, Kahan summation error of time_
  double t_end_ = 0, dt_max_ = 0, dt_min_ = 0;
  bool adaptive_ = true;
  bool parallel_ = false;
  std::chrono::milliseconds timeout_{60000};
  std::uint32_t fixed_subcycles_ = 0;
  double logged_dt_ = 0.0;  // s, the reduced step last reported (0: time.dt in use)
  std::uint32_t logged_subcycles_ = 0;
  std::size_t max_message_bytes_ = protocol::kDefaultMaxMessageBytes;
  double frame_interval_ = 0, checkpoint_interval_ = 0;
  std::size_t checkpoint_keep_ = 2;
  double next_frame_ = 0, next_checkpoint_ = 0;
};

void setup_logging(const std::string& log_path) {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  std::vector<spdlog::sink_ptr> sinks{console};
  if (!log_path.empty()) {
    sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_path, false));
  }
  auto logger = std::make_shared<spdlog::logger>("cosim", sinks.begin(), sinks.end());
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace

namespace {
int run_unguarded(const RunOptions& options);
}  // namespace

int run(const RunOptions& options) {
  try {
    return run_unguarded(options);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kRunFailed;
  }
}

namespace {

int run_unguarded(const RunOptions& options) {
  setup_logging("");
  std::string scene_path = options.scene_path;
  std::optional<Manifest> manifest;
  try {
    if (options.restart_manifest) {
      manifest = read_manifest(*options.restart_manifest);
      scene_path = manifest->scene_path;
    }
  } catch (const CheckpointError& e) {
    spdlog::error("restart refused: {}", e.what());
    return kRunBadCheckpoint;
  } catch (const io::IoError& e) {
    spdlog::error("restart refused: {}", e.what());
    return kRunBadCheckpoint;
  }

  std::optional<scene::Scene> scene;
  try {
    scene.emplace(load_scene(scene_path));
  } catch (const scene::SceneError& e) {
    for (const auto& issue : e.issues()) spdlog::error("{}", issue.format());
    spdlog::error("the scene was refused ({} problem{}); no partner was started", e.issues().size(),
                  e.issues().size() == 1 ? "" : "s");
    return kRunBadScene;
  }

  // A relative executable is found from the folder of the scene the run was started with; a
  // resumed run reads that folder from its run folder (its scene is the run's own copy).
  std::string scene_dir = fs::absolute(scene_path).parent_path().string();
  if (manifest) {
    std::ifstream origin(fs::path(scene_path).parent_path() / kSceneFolderFile);
    if (std::string recorded; origin && std::getline(origin, recorded) && !recorded.empty()) {
      scene_dir = recorded;
    }
  }
  // A partner that cannot be found is a scene error: report it before anything starts.
  {
    scene::ErrorSink errors(scene_path);
    for (const char* role : {"fluid", "solid"}) {
      if (!scene->has(role)) continue;
      const YAML::Node executable = scene->root()[role]["executable"];
      try {
        resolve_executable(executable.as<std::string>(), scene_dir);
      } catch (const std::exception& e) {
        errors.add(executable.Mark(), std::string(role) + ".executable", e.what());
      }
    }
    if (!errors.empty()) {
      for (const auto& issue : errors.issues()) spdlog::error("{}", issue.format());
      spdlog::error("the scene was refused; no partner was started");
      return kRunBadScene;
    }
  }

  std::string run_dir;
  if (manifest) {
    run_dir = fs::path(scene_path).parent_path().string();
  } else {
    run_dir =
        options.output_directory.value_or(scene->root()["output"]["directory"].as<std::string>());
    if (run_dir.empty()) run_dir = "runs/" + fs::path(scene_path).stem().string();
  }
  if (const std::string why = RunFolder::path_problem(run_dir); !why.empty()) {
    spdlog::error("run folder '{}' {}; choose another with --output", run_dir, why);
    return kRunBadScene;
  }
  RunFolder folder(run_dir);
  if (!manifest) {
    if (!folder.prepare_fresh_run(scene_path, options.overwrite)) return kRunBadScene;
  }
  folder.take_snapshot();
  // Whatever ends the run, the files it wrote are on the record (at each checkpoint too).
  struct RecordOnExit {
    RunFolder& folder;
    ~RecordOnExit() { folder.record_new_files(); }
  } record_on_exit{folder};
  if (!manifest) {
    fs::create_directories(run_dir);
    // The run keeps its own copy: a restart must see the scene the run started with.
    if (fs::absolute(scene_path) != fs::absolute(run_dir + "/scene.yaml")) {
      fs::copy_file(scene_path, run_dir + "/scene.yaml", fs::copy_options::overwrite_existing);
    }
    std::ofstream(fs::path(run_dir) / kSceneFolderFile) << scene_dir << '\n';
  }
  setup_logging(run_dir + "/cosim.log");
  spdlog::info("cosim {}: scene {} ({}D), run folder {}", COSIM_VERSION, scene_path,
               scene->dimension(), run_dir);
  {
    std::ofstream settings(run_dir + "/settings.yaml");
    settings << "# Every setting of this run; '# default' marks what the scene left out.\n"
             << scene->settings_yaml();
    spdlog::info("every setting, defaults marked: {}/settings.yaml", run_dir);
  }

  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  signal(SIGPIPE, SIG_IGN);

  std::optional<Coupler> coupler;
  try {
    coupler.emplace(std::move(*scene), run_dir, scene_dir);
    coupler->record_files_into(&folder);
    coupler->start_partners();
    coupler->initialize(manifest.has_value());
    if (manifest) coupler->restore(*manifest);
    const bool complete = coupler->run(options.stop_at_step);
    coupler->shutdown(complete ? "end of run" : "stopped");
    if (pending_signal) return kRunInterrupted;
    spdlog::info("{} after step {} at t = {} s", complete ? "run complete" : "run stopped",
                 coupler->step(), coupler->time());
    return kRunDone;
  } catch (const RunInterrupted& e) {
    spdlog::warn("signal {} received: {}", pending_signal.load(), e.what());
    if (coupler) coupler->abort_partners(e.what());
    folder.say_last_checkpoint();
    return kRunInterrupted;
  } catch (const PartnerFault& e) {
    spdlog::error("{}", e.what());
    if (coupler) coupler->abort_partners(e.what());
    folder.say_last_checkpoint();
    return kRunPartnerFault;
  } catch (const CheckpointError& e) {
    spdlog::error("restart refused: {}", e.what());
    return kRunBadCheckpoint;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    if (coupler) coupler->abort_partners(e.what());
    return kRunFailed;
  }
}

}  // namespace

int print_settings(const std::string& scene_path) {
  try {
    std::cout << load_scene(scene_path).settings_yaml();
    return kRunDone;
  } catch (const scene::SceneError& e) {
    for (const auto& issue : e.issues()) std::cerr << issue.format() << '\n';
    return kRunBadScene;
  }
}

}  // namespace cosim::orchestrator
