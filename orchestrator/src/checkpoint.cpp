#include "cosim/orchestrator/checkpoint.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cosim/common/hdf5_io.hpp"
#include "cosim/protocol/codec.hpp"

namespace cosim::orchestrator {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "cosim-checkpoint-1";

std::string hexfloat(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%a", v);
  return text;
}

std::string relative(const std::string& path, const std::string& folder) {
  return fs::relative(path, folder).lexically_normal().string();
}

template <typename Field>
std::vector<double> to_vector(const Field& field) {
  return std::vector<double>(field.begin(), field.end());
}

template <typename Field>
void from_vector(const std::vector<double>& values, Field* field) {
  field->Assign(values.begin(), values.end());
}

}  // namespace

std::string write_manifest(const Manifest& m, const std::string& folder,
                           const std::string& file_name) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "protocol_version" << YAML::Value << protocol::kProtocolVersion;
  out << YAML::Key << "step" << YAML::Value << m.step;
  out << YAML::Key << "time" << YAML::Value << hexfloat(m.time);
  out << YAML::Comment("s, C99 hexadecimal float for an exact round trip");
  out << YAML::Key << "scene" << YAML::Value << relative(m.scene_path, folder);
  out << YAML::Key << "scene_checksum" << YAML::Value << m.scene_checksum;
  out << YAML::Key << "partners" << YAML::Value << YAML::BeginMap;
  for (const auto& [role, file] : m.partners) {
    out << YAML::Key << role << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "file" << YAML::Value << relative(file.path, folder);
    out << YAML::Key << "checksum" << YAML::Value << file.checksum;
    out << YAML::Key << "code" << YAML::Value << file.code;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "coupling" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "file" << YAML::Value << relative(m.coupling.path, folder);
  out << YAML::Key << "checksum" << YAML::Value << m.coupling.checksum;
  out << YAML::EndMap;
  out << YAML::EndMap;

  const std::string path = (fs::path(folder) / file_name).string();
  const std::string temp = path + ".tmp";
  {
    std::ofstream file(temp);
    file << out.c_str() << '\n';
    if (!file) throw CheckpointError("cannot write manifest '" + temp + "'");
  }
  fs::rename(temp, path);
  return path;
}

Manifest read_manifest(const std::string& path) {
  const std::string folder = fs::absolute(path).parent_path().string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw CheckpointError("checkpoint manifest '" + path + "' cannot be opened");
  } catch (const YAML::Exception& e) {
    throw CheckpointError("checkpoint manifest '" + path + "' is not valid YAML: " + e.what());
  }
  auto need = [&](const YAML::Node& node, const char* key) {
    if (!node || !node[key]) {
      throw CheckpointError("checkpoint manifest '" + path + "' has no '" + key + "'");
    }
    return node[key];
  };
  Manifest m;
  try {
    if (need(root, "format").as<std::string>() != kFormat) {
      throw CheckpointError("checkpoint manifest '" + path + "' has format '" +
                            root["format"].as<std::string>() + "', expected '" + kFormat + "'");
    }
    m.step = need(root, "step").as<std::uint64_t>();
    const std::string time_text = need(root, "time").as<std::string>();
    char* end = nullptr;
    m.time = std::strtod(time_text.c_str(), &end);
    if (end == time_text.c_str() || *end != '\0' || !std::isfinite(m.time) || m.time < 0.0) {
      throw CheckpointError("checkpoint manifest '" + path + "' has time '" + time_text +
                            "'; expected a finite, non-negative number of seconds");
    }
    m.scene_path =
        (fs::path(folder) / need(root, "scene").as<std::string>()).lexically_normal().string();
    m.scene_checksum = need(root, "scene_checksum").as<std::string>();
    auto file_entry = [&](const YAML::Node& node) {
      CheckpointFile f;
      f.path =
          (fs::path(folder) / need(node, "file").as<std::string>()).lexically_normal().string();
      f.checksum = need(node, "checksum").as<std::string>();
      if (node["code"]) f.code = node["code"].as<std::string>();
      return f;
    };
    for (const auto& entry : need(root, "partners")) {
      m.partners[entry.first.as<std::string>()] = file_entry(entry.second);
    }
    m.coupling = file_entry(need(root, "coupling"));
  } catch (const YAML::Exception& e) {
    throw CheckpointError("checkpoint manifest '" + path + "' is malformed: " + e.what());
  }
  auto verify = [&](const std::string& what, const std::string& file, const std::string& sum) {
    if (!fs::exists(file)) {
      throw CheckpointError("checkpoint manifest '" + path + "' names " + what + " '" + file +
                            "', which does not exist");
    }
    const std::string actual = io::file_checksum(file);
    if (actual != sum) {
      throw CheckpointError(what + " '" + file + "' has checksum " + actual + " but manifest '" +
                            path + "' recorded " + sum +
                            ": the file is corrupt or from "
                            "another checkpoint");
    }
  };
  verify("the scene", m.scene_path, m.scene_checksum);
  for (const auto& [role, f] : m.partners)
    verify("the " + role + " checkpoint", f.path, f.checksum);
  verify("the coupling data", m.coupling.path, m.coupling.checksum);
  return m;
}

std::string write_coupling_data(const std::string& path, const CouplingData& d) {
  io::StateWriter file(path);
  if (d.step) file.attribute("step", static_cast<std::int64_t>(*d.step));
  if (d.time) file.attribute("time", *d.time);
  file.attribute("fluid_max_dt", d.fluid_max_dt);
  file.attribute("solid_max_dt", d.solid_max_dt);
  file.attribute("time_compensation", d.time_compensation);
  file.attribute("dimension", static_cast<std::int64_t>(d.solids.dimension()));
  const auto& s = d.solids;
  file.put("solids/ids", std::vector<std::uint64_t>(s.ids().begin(), s.ids().end()));
  file.put("solids/x", to_vector(s.x()));
  file.put("solids/y", to_vector(s.y()));
  file.put("solids/z", to_vector(s.z()));
  file.put("solids/vx", to_vector(s.vx()));
  file.put("solids/vy", to_vector(s.vy()));
  file.put("solids/vz", to_vector(s.vz()));
  file.put("solids/wx", to_vector(s.wx()));
  file.put("solids/wy", to_vector(s.wy()));
  file.put("solids/wz", to_vector(s.wz()));
  file.put("solids/diameter", to_vector(s.diameter()));
  file.put("solids/density", to_vector(s.density()));
  const auto& f = d.forces;
  file.put("forces/ids", std::vector<std::uint64_t>(f.ids().begin(), f.ids().end()));
  file.put("forces/fx", to_vector(f.fx()));
  file.put("forces/fy", to_vector(f.fy()));
  file.put("forces/fz", to_vector(f.fz()));
  return file.commit();
}

CouplingData read_coupling_data(const std::string& path, const std::string& checksum) {
  io::StateReader file(path, checksum);
  CouplingData d;
  if (file.has_attribute("step")) d.step = static_cast<std::uint64_t>(file.integer("step"));
  if (file.has_attribute("time")) d.time = file.number("time");
  d.fluid_max_dt = file.number("fluid_max_dt");
  d.solid_max_dt = file.number("solid_max_dt");
  d.time_compensation = file.number("time_compensation");
  const auto dimension = static_cast<std::uint32_t>(file.integer("dimension"));
  auto& s = d.solids;
  s.set_dimension(dimension);
  const auto ids = file.u64s("solids/ids");
  s.mutable_ids()->Assign(ids.begin(), ids.end());
  from_vector(file.doubles("solids/x"), s.mutable_x());
  from_vector(file.doubles("solids/y"), s.mutable_y());
  from_vector(file.doubles("solids/z"), s.mutable_z());
  from_vector(file.doubles("solids/vx"), s.mutable_vx());
  from_vector(file.doubles("solids/vy"), s.mutable_vy());
  from_vector(file.doubles("solids/vz"), s.mutable_vz());
  from_vector(file.doubles("solids/wx"), s.mutable_wx());
  from_vector(file.doubles("solids/wy"), s.mutable_wy());
  from_vector(file.doubles("solids/wz"), s.mutable_wz());
  from_vector(file.doubles("solids/diameter"), s.mutable_diameter());
  from_vector(file.doubles("solids/density"), s.mutable_density());
  auto& f = d.forces;
  f.set_dimension(dimension);
  const auto force_ids = file.u64s("forces/ids");
  f.mutable_ids()->Assign(force_ids.begin(), force_ids.end());
  from_vector(file.doubles("forces/fx"), f.mutable_fx());
  from_vector(file.doubles("forces/fy"), f.mutable_fy());
  from_vector(file.doubles("forces/fz"), f.mutable_fz());
  return d;
}

}  // namespace cosim::orchestrator
