#include "cosim/common/probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include "cosim/common/scene.hpp"

namespace cosim::probes {

namespace {

const std::vector<std::string> kKindNames = {"water_level", "pressure", "velocity",
                                             "force",       "front",    "bed_height"};

bool is_line(Kind kind) {
  return kind == Kind::WaterLevel || kind == Kind::BedHeight;
}

std::vector<double> normalized(std::vector<double> v) {
  double norm = 0.0;
  for (double c : v) norm += c * c;
  norm = std::sqrt(norm);
  for (double& c : v) c /= norm;
  return v;
}

// Which keys a probe of each kind takes beside name, kind and interval.
struct KindKeys {
  bool position = false, direction = false, wall = false, of = false;
};

KindKeys keys_of(Kind kind) {
  switch (kind) {
    case Kind::WaterLevel:
    case Kind::Pressure:
    case Kind::Velocity:
    case Kind::BedHeight:
      return {true, false, false, false};
    case Kind::Force:
      return {false, false, true, false};
    case Kind::Front:
      return {false, true, false, true};
  }
  return {};
}

void check_probe(const YAML::Node& node, const std::string& path, scene::ErrorSink& errors) {
  const std::string kind_text = node["kind"].as<std::string>();
  const Kind kind = *kind_from_name(kind_text);  // the schema's choice of kKindNames
  const KindKeys wanted = keys_of(kind);
  auto demand = [&](const char* key, bool needed, const std::string& why) {
    if (needed && !node[key]) {
      errors.add(node.Mark(), path + "." + key, "is required for a " + kind_text + " probe" + why);
    } else if (!needed && node[key]) {
      errors.add(node[key].Mark(), path + "." + key,
                 "does not apply to a " + kind_text + " probe; leave it out");
    }
  };
  demand("position", wanted.position,
         is_line(kind) ? " (the foot of its vertical line)" : " (the point it measures at)");
  demand("direction", wanted.direction, " (the direction the front advances in)");
  demand("wall", wanted.wall, " (gate, walls, tank.x_min ... or boxes.N)");
  if (node["wall"]) {
    try {
      force_target(node["wall"].as<std::string>());
    } catch (const std::invalid_argument& e) {
      errors.add(node["wall"].Mark(), path + ".wall", e.what());
    }
  }
  demand("of", wanted.of, " (fluid or beads)");
  if (node["diameter"] && kind != Kind::Pressure) {
    errors.add(node["diameter"].Mark(), path + ".diameter",
               "does not apply to a " + kind_text + " probe; only a pressure sensor has one");
  }
  if (node["direction"]) {
    double norm2 = 0.0;
    for (double c : scene::as_vector(node["direction"])) norm2 += c * c;
    if (norm2 == 0.0) errors.add(node["direction"].Mark(), path + ".direction", "is zero");
  }
  const std::string name = node["name"].as<std::string>();
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  if (!plain) {
    errors.add(node["name"].Mark(), path + ".name",
               "'" + name + "' is not a column name: use letters, digits, '_' and '-'");
  }
}

}  // namespace

ForceTarget force_target(const std::string& on) {
  ForceTarget target;
  if (on == "gate") {
    target.kind = ForceTarget::Kind::Gate;
  } else if (on == "walls") {
    target.kind = ForceTarget::Kind::Walls;
  } else if (on.size() == 10 && on.rfind("tank.", 0) == 0 && std::string("xyz").find(on[5]) < 3 &&
             (on.substr(6) == "_min" || on.substr(6) == "_max")) {
    target.kind = ForceTarget::Kind::TankFace;
    target.axis = static_cast<int>(std::string("xyz").find(on[5]));
    target.max = on.substr(6) == "_max";
  } else if (on.rfind("boxes.", 0) == 0 && on.size() > 6 && on.size() < 12 &&
             std::all_of(on.begin() + 6, on.end(),
                         [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    target.kind = ForceTarget::Kind::Box;
    target.box = std::stoi(on.substr(6));
  } else {
    throw std::invalid_argument("'" + on +
                                "' is no wall: give gate, walls, tank.x_min ... tank.z_max or "
                                "boxes.N (N: the box's place in geometry.boxes, from 0)");
  }
  return target;
}

std::optional<Kind> kind_from_name(const std::string& name) {
  const auto it = std::find(kKindNames.begin(), kKindNames.end(), name);
  if (it == kKindNames.end()) return std::nullopt;
  return static_cast<Kind>(it - kKindNames.begin());
}

std::string kind_name(Kind kind) {
  return kKindNames[static_cast<std::size_t>(kind)];
}

std::size_t value_count(Kind kind, int dimension) {
  return kind == Kind::Velocity || kind == Kind::Force ? static_cast<std::size_t>(dimension) : 1;
}

bool measured_by_fluid(const Probe& probe) {
  switch (probe.kind) {
    case Kind::WaterLevel:
    case Kind::Pressure:
    case Kind::Velocity:
    case Kind::Force:
      return true;
    case Kind::Front:
      return probe.target == "fluid";
    case Kind::BedHeight:
      return false;
  }
  return false;
}

bool measured_by_solid(const Probe& probe) {
  return probe.kind == Kind::Force;
}

bool measured_from_solid_state(const Probe& probe) {
  return probe.kind == Kind::BedHeight || (probe.kind == Kind::Front && probe.target == "beads");
}

scene::Key probes_section() {
  using scene::Key;
  return Key::section_list(
             "probes",
             {
                 Key::string("name").required().meaning(
                     "the probe's column in probes.csv (letters, digits, '_', '-'); unique"),
                 Key::choice("kind", kKindNames)
                     .required()
                     .meaning("water_level: the free surface's height above `position` on the "
                              "vertical line up from it (fluid); pressure, velocity: at `position` "
                              "(fluid); force: the fluid's and the beads' force on a `wall`; "
                              "front: the furthest extent of the fluid or the beads (`of`) "
                              "along `direction`; bed_height: the top of the beads above "
                              "`position`. docs/probes.md says how each is measured"),
                 Key::vector("position")
                     .unit("m")
                     .meaning("the point (pressure, velocity) or the foot of the vertical line "
                              "(water_level, bed_height)"),
                 Key::vector("direction").meaning("front: the direction it advances in"),
                 Key::number("diameter")
                     .unit("m")
                     .above(0)
                     .meaning("pressure: a sensor this wide on the face of a wall (the tank or a "
                              "box) at `position`, reading the mean pressure over it; without "
                              "it, the pressure at the point"),
                 Key::string("wall").meaning(
                     "force: the wall: gate, walls (every wall together, the gate included), a "
                     "face of the tank (tank.x_min, tank.x_max, tank.y_min ... tank.z_max) or "
                     "one of the scene's boxes (boxes.0 for geometry.boxes[0], boxes.1, ...)"),
                 Key::choice("of", {"fluid", "beads"}).meaning("front: whose front"),
                 Key::number("interval")
                     .unit("s")
                     .at_least(0)
                     .fallback("0")
                     .meaning("simulated time between samples; 0: every coupling step"),
             })
      .fallback("[]")
      .meaning(
          "Measurements written to probes.csv in the run folder, each on its own schedule: "
          "gauges, sensors and fronts as experiments report them.")
      .checked(check_probe);
}

namespace {

// The wall a force probe names must be in the scene.
void check_force_target(const YAML::Node& on, const std::string& path, const YAML::Node& root,
                        scene::ErrorSink& errors) {
  const ForceTarget target = force_target(on.as<std::string>());
  const YAML::Node geometry = root["geometry"];
  const int dimension = root["dimension"].as<int>();
  switch (target.kind) {
    case ForceTarget::Kind::Gate:
      if (!(geometry && geometry["gate"]))
        errors.add(on.Mark(), path, "the scene has no geometry.gate");
      break;
    case ForceTarget::Kind::TankFace:
      if (!(geometry && geometry["tank"])) {
        errors.add(on.Mark(), path, "the scene has no geometry.tank");
      } else if (target.axis >= dimension) {
        errors.add(on.Mark(), path, "a " + std::to_string(dimension) + "D tank has no z faces");
      }
      break;
    case ForceTarget::Kind::Box: {
      const std::size_t boxes = geometry && geometry["boxes"] ? geometry["boxes"].size() : 0;
      if (static_cast<std::size_t>(target.box) >= boxes) {
        errors.add(
            on.Mark(), path,
            "the scene has " + std::to_string(boxes) + " geometry.boxes; the first is boxes.0");
      }
      break;
    }
    case ForceTarget::Kind::Walls:
      break;
  }
}

}  // namespace

void check_probes_against_scene(const YAML::Node& root, scene::ErrorSink& errors) {
  const YAML::Node list = root["probes"];
  if (!list || !list.IsSequence()) return;
  std::set<std::string> names;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node node = list[k];
    if (!node.IsMap() || !node["name"] || !node["kind"]) continue;
    const std::optional<Kind> kind_of = kind_from_name(node["kind"].as<std::string>());
    if (!kind_of) continue;
    const std::string path = "probes[" + std::to_string(k) + "]";
    const std::string name = node["name"].as<std::string>();
    if (!names.insert(name).second) {
      errors.add(node["name"].Mark(), path + ".name", "'" + name + "' names two probes");
    }
    Probe probe;
    probe.kind = *kind_of;
    if (node["of"]) probe.target = node["of"].as<std::string>();
    if (node["wall"]) probe.target = node["wall"].as<std::string>();
    const std::string kind = node["kind"].as<std::string>();
    if (measured_by_fluid(probe) && !measured_by_solid(probe) && !root["fluid"]) {
      errors.add(node.Mark(), path,
                 "a " + kind +
                     " probe measures the fluid, and the scene has "
                     "no 'fluid' section");
    }
    if (measured_from_solid_state(probe) && !root["solid"]) {
      errors.add(node.Mark(), path,
                 "a " + kind + " probe measures the beads, and the scene has no 'solid' section");
    }
    if (probe.kind == Kind::Force) check_force_target(node["wall"], path + ".wall", root, errors);
    if (node["diameter"] && node["position"] &&
        face_normal_at(root, scene::as_vector(node["position"])).empty()) {
      errors.add(node["position"].Mark(), path + ".position",
                 "a sensor with a diameter sits on the face of a wall, and this point is on none "
                 "(a tank face or a face of geometry.boxes)");
    }
    if (is_line(probe.kind)) {
      double g2 = 0.0;
      for (double c : scene::as_vector(root["gravity"])) g2 += c * c;
      if (g2 == 0.0) {
        errors.add(node.Mark(), path,
                   "a " + kind + " probe measures along the vertical, and gravity is zero");
      }
    }
  }
}

std::vector<double> face_normal_at(const YAML::Node& root, const std::vector<double>& point) {
  const YAML::Node geometry = root["geometry"];
  if (!geometry) return {};
  const std::size_t d = point.size();
  // The face of the box [lo, hi] that the point lies on, seen from outside (outward true) or
  // from inside: the normal towards the fluid.
  auto on_box = [&](const std::vector<double>& lo, const std::vector<double>& hi,
                    bool outward) -> std::vector<double> {
    double size = 0.0;
    for (std::size_t a = 0; a < d; ++a) size = std::max(size, hi[a] - lo[a]);
    const double tolerance = 1e-9 * size;
    for (std::size_t a = 0; a < d; ++a) {
      for (int side = 0; side < 2; ++side) {
        const double plane = side ? hi[a] : lo[a];
        if (std::abs(point[a] - plane) > tolerance) continue;
        bool within = true;
        for (std::size_t b = 0; b < d; ++b)
          if (b != a && (point[b] < lo[b] - tolerance || point[b] > hi[b] + tolerance))
            within = false;
        if (!within) continue;
        std::vector<double> normal(d, 0.0);
        normal[a] = (side ? 1.0 : -1.0) * (outward ? 1.0 : -1.0);
        return normal;
      }
    }
    return {};
  };
  if (const YAML::Node tank = geometry["tank"]) {
    auto n = on_box(scene::as_vector(tank["min"]), scene::as_vector(tank["max"]), false);
    if (!n.empty()) return n;
  }
  for (const auto& box : geometry["boxes"]) {
    auto n = on_box(scene::as_vector(box["min"]), scene::as_vector(box["max"]), true);
    if (!n.empty()) return n;
  }
  return {};
}

std::vector<Probe> probes_of(const YAML::Node& root) {
  std::vector<Probe> probes;
  const YAML::Node list = root["probes"];
  if (!list) return probes;
  std::vector<double> up = scene::as_vector(root["gravity"]);
  for (double& c : up) c = -c;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node node = list[k];
    Probe probe;
    probe.id = static_cast<std::uint32_t>(k);
    probe.name = node["name"].as<std::string>();
    probe.kind = *kind_from_name(node["kind"].as<std::string>());
    if (node["position"]) probe.position = scene::as_vector(node["position"]);
    if (node["direction"]) probe.direction = normalized(scene::as_vector(node["direction"]));
    if (is_line(probe.kind)) probe.direction = normalized(up);
    if (node["wall"]) probe.target = node["wall"].as<std::string>();
    if (node["of"]) probe.target = node["of"].as<std::string>();
    probe.interval = node["interval"].as<double>();
    if (node["diameter"]) {  // a sensor on a wall's face: its normal, into the fluid
      probe.diameter = node["diameter"].as<double>();
      probe.direction = face_normal_at(root, probe.position);
    }
    probes.push_back(std::move(probe));
  }
  return probes;
}

double bead_front(const Beads& beads, const std::vector<double>& direction) {
  const std::size_t n = beads.diameter.size();
  const int d = beads.dimension;
  auto along = [&](std::size_t k) {
    double s = 0.0;
    for (int a = 0; a < d; ++a)
      s += beads.coordinate[a][k] * direction[static_cast<std::size_t>(a)];
    return s;
  };
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> reach(n);
  for (std::size_t k = 0; k < n; ++k) reach[k] = along(k);
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return reach[i] > reach[j] || (reach[i] == reach[j] && i < j);
  });
  for (std::size_t i : order) {
    const double limit = 1.5 * beads.diameter[i];
    int close = 0;
    for (std::size_t j = 0; j < n && close < 2; ++j) {
      if (j == i) continue;
      double r2 = 0.0;
      for (int a = 0; a < d; ++a) {
        const double dx = beads.coordinate[a][j] - beads.coordinate[a][i];
        r2 += dx * dx;
      }
      if (r2 < limit * limit) ++close;
    }
    if (close >= 2) return reach[i] + 0.5 * beads.diameter[i];
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double bed_height(const Beads& beads, const std::vector<double>& foot,
                  const std::vector<double>& up) {
  double top = 0.0;
  const int d = beads.dimension;
  for (std::size_t k = 0; k < beads.diameter.size(); ++k) {
    double height = 0.0, r2 = 0.0;  // along the line, and the square of the centre's distance
    for (int a = 0; a < d; ++a) {
      const double dx = beads.coordinate[a][k] - foot[static_cast<std::size_t>(a)];
      height += dx * up[static_cast<std::size_t>(a)];
      r2 += dx * dx;
    }
    const double radius = 0.5 * beads.diameter[k];
    const double off_line2 = r2 - height * height;
    if (off_line2 >= radius * radius) continue;
    top = std::max(top, height + std::sqrt(radius * radius - off_line2));
  }
  return top;
}

}  // namespace cosim::probes
