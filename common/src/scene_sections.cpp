#include "cosim/common/scene_sections.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>

#include "cosim/common/probes.hpp"
#include "cosim/common/scene.hpp"

namespace cosim::scene {

std::vector<Key> partner_keys(const std::string& role) {
  return {
      Key::string("executable")
          .required()
          .meaning("program that takes the " + role +
                   " role: a name looked up beside cosim and then on PATH, or a path relative "
                   "to the scene file. Any code that speaks docs/protocol.md may take it."),
      Key::strings("arguments").fallback("[]").meaning("extra command-line arguments"),
      Key::integer("threads").fallback("0").at_least(0).meaning(
          "OpenMP threads for this partner; 0 lets the partner choose"),
      Key::free("custom").meaning("free-form settings for a foreign partner; cosim passes them on"),
  };
}

Key unchecked_section(const std::string& name) {
  return Key::free(name);
}

Key foreign_partner_section(const std::string& role) {
  return Key::section(role, partner_keys(role))
      .open()
      .meaning("The " + role +
               " partner, a program other than the built-in one: cosim checks "
               "the keys above, the partner the rest at Init.");
}

namespace {

Key time_section() {
  return Key::section(
             "time",
             {
                 Key::number("end").unit("s").above(0).required().meaning("simulated end time"),
                 Key::number("dt").unit("s").above(0).required().meaning(
                     "coupling step: the largest step the orchestrator takes"),
                 Key::boolean("adaptive")
                     .fallback("true")
                     .meaning(
                         "shrink the coupling step to what the partners report as stable; when "
                         "false a partner asking for less than dt stops the run"),
                 Key::number("dt_min").unit("s").above(0).fallback("1e-9").meaning(
                     "the run stops when stability needs a smaller coupling step than this"),
             })
      .required()
      .meaning("Simulated time and the coupling step.")
      .checked([](const YAML::Node& node, const std::string& path, ErrorSink& errors) {
        if (node["dt"].as<double>() > node["end"].as<double>()) {
          errors.add(node["dt"].Mark(), path + ".dt", "is larger than time.end");
        }
        if (node["dt_min"].as<double>() > node["dt"].as<double>()) {
          errors.add(node["dt_min"].Mark(), path + ".dt_min", "is larger than time.dt");
        }
      });
}

Key geometry_section() {
  auto box_check = [](const YAML::Node& node, const std::string& path, ErrorSink& errors) {
    const auto lo = as_vector(node["min"]);
    const auto hi = as_vector(node["max"]);
    for (std::size_t i = 0; i < lo.size() && i < hi.size(); ++i) {
      if (!(hi[i] > lo[i])) {
        errors.add(node["max"].Mark(), path + ".max",
                   "component " + std::to_string(i) + " is not greater than that of min");
      }
    }
  };
  return Key::section(
             "geometry",
             {
                 Key::section("tank",
                              {
                                  Key::vector("min").unit("m").required().meaning("lower corner"),
                                  Key::vector("max").unit("m").required().meaning("upper corner"),
                              })
                     .meaning("Closed rectangular tank: fixed walls on every side of the box.")
                     .checked(box_check),
                 Key::section_list(
                     "planes",
                     {
                         Key::vector("point").unit("m").required().meaning("a point of the plane"),
                         Key::vector("normal").required().meaning(
                             "normal pointing into the domain (normalized by cosim)"),
                     })
                     .fallback("[]")
                     .meaning("extra infinite walls, e.g. an incline")
                     .checked([](const YAML::Node& node, const std::string& path,
                                 ErrorSink& errors) {
                       double norm2 = 0;
                       for (double c : as_vector(node["normal"])) norm2 += c * c;
                       if (norm2 == 0)
                         errors.add(node["normal"].Mark(), path + ".normal", "is the zero vector");
                     }),
                 Key::section(
                     "gate",
                     {
                         Key::vector("min").unit("m").required().meaning("lower corner at t = 0"),
                         Key::vector("max").unit("m").required().meaning("upper corner at t = 0"),
                         Key::vector("velocity")
                             .unit("m/s")
                             .fallback("0")
                             .meaning("constant velocity once moving (the paper pulls it up at "
                                      "0.68 m/s)"),
                         Key::number("start_time")
                             .unit("s")
                             .at_least(0)
                             .fallback("0")
                             .meaning("when the gate starts to move"),
                     })
                     .meaning("A solid box wall that translates at a prescribed velocity: the gate "
                              "holding the column of a dam break.")
                     .checked(box_check),
                 Key::section_list(
                     "boxes",
                     {
                         Key::vector("min").unit("m").required().meaning("lower corner"),
                         Key::vector("max").unit("m").required().meaning("upper corner"),
                     })
                     .fallback("[]")
                     .meaning("fixed solid boxes inside the tank, walls for both solvers: the "
                              "plates of a hopper, a pedestal")
                     .checked(box_check),
             })
      .meaning("Walls shared by both solvers.");
}

Key coupling_section() {
  return Key::section(
             "coupling",
             {
                 Key::choice("scheme", {"serial", "parallel"})
                     .fallback("serial")
                     .meaning("serial: fluid with solids at t_n, then solid with those forces; "
                              "parallel: both at once, the solid using the forces of the "
                              "previous step"),
                 Key::choice("transport", {"ipc", "tcp", "curve"})
                     .fallback("ipc")
                     .meaning("ipc: Unix sockets in the private run folder; tcp: plain TCP, "
                              "loopback only; curve: TCP encrypted and authenticated with "
                              "CURVE keys, required for any non-loopback address"),
                 Key::string("address")
                     .fallback("127.0.0.1")
                     .meaning("interface the orchestrator binds for tcp and curve"),
                 Key::integer("port").fallback("0").at_least(0).at_most(65535).meaning(
                     "first TCP port (fluid; solid takes the next); 0 picks free ports"),
                 Key::number("timeout").unit("s").above(0).fallback("60").meaning(
                     "longest wait for any partner reply; a partner past it is stopped"),
                 Key::integer("subcycles")
                     .fallback("0")
                     .at_least(0)
                     .at_most(1000000)  // protocol::kMaxSubcycles
                     .meaning(
                         "solid steps per coupling step; 0 derives them from the solid's stable "
                         "step"),
                 Key::integer("max_message_bytes")
                     .fallback("2147483648")
                     .above(0)
                     .at_most(4294967296.0)
                     .meaning("largest message accepted; larger ones are refused"),
             })
      .meaning("How the partners are connected and kept in step.")
      .checked([](const YAML::Node& node, const std::string& path, ErrorSink& errors) {
        const std::string address = node["address"].as<std::string>();
        // ZeroMQ binds an interface's IPv4 address; a host name or an IPv6 address would pass
        // here and fail only when the socket is bound.
        in_addr parsed{};
        if (address != "localhost" && inet_pton(AF_INET, address.c_str(), &parsed) != 1) {
          errors.add(node["address"].Mark(), path + ".address",
                     "'" + address +
                         "' is not an IPv4 address; give one (127.0.0.1 for loopback, 0.0.0.0 "
                         "for every interface with curve) or localhost");
          return;
        }
        const bool loopback = address == "localhost" || address.rfind("127.", 0) == 0;
        if (node["transport"].as<std::string>() == "tcp" && !loopback) {
          errors.add(node["address"].Mark(), path + ".address",
                     "'" + address +
                         "' is not a loopback address; plain tcp is only allowed "
                         "on 127.0.0.1, use transport: curve for other interfaces");
        }
      });
}

Key output_section() {
  return Key::section(
             "output",
             {
                 Key::string("directory")
                     .fallback("\"\"")
                     .meaning(
                         "run folder; empty: runs/<scene file name> under the working directory"),
                 Key::number("frame_interval")
                     .unit("s")
                     .at_least(0)
                     .fallback("0")
                     .meaning("simulated time between output frames; 0: first and last frame only"),
                 Key::choice("progress", {"auto", "line", "log", "off"})
                     .fallback("auto")
                     .meaning("progress report: a rewritten line on a terminal (auto picks), "
                              "plain log lines, or none"),
             })
      .meaning("Where results go.");
}

Key checkpoint_section() {
  return Key::section(
             "checkpoint",
             {
                 Key::number("interval")
                     .unit("s")
                     .at_least(0)
                     .fallback("0")
                     .meaning("simulated time between checkpoints; 0: only at the end of the run"),
                 Key::integer("keep").at_least(1).fallback("2").meaning(
                     "number of most recent checkpoints kept on disk"),
             })
      .meaning("Restart files (HDF5 per partner plus a manifest).");
}

}  // namespace

Key scene_schema(Key fluid_section, Key solid_section) {
  fluid_section.name = "fluid";
  solid_section.name = "solid";
  return Key::section("",
                      {
                          Key::integer("dimension")
                              .required()
                              .at_least(2)
                              .at_most(3)
                              .meaning("2 (discs, plane flow) or 3"),
                          Key::vector("gravity").unit("m/s^2").required().meaning(
                              "gravitational acceleration"),
                          time_section(),
                          geometry_section(),
                          std::move(fluid_section),
                          std::move(solid_section),
                          coupling_section(),
                          output_section(),
                          checkpoint_section(),
                          probes::probes_section(),
                      })
      .meaning(
          "A scene describes one whole run. Omit `fluid` and no fluid process starts; "
          "omit `solid` and no solid process starts.")
      .checked([](const YAML::Node& node, const std::string&, ErrorSink& errors) {
        probes::check_probes_against_scene(node, errors);
        if (!node["fluid"] && !node["solid"]) {
          errors.add(node.Mark(), "", "the scene has neither a 'fluid' nor a 'solid' section");
        }
        const YAML::Node fluid = node["fluid"], solid = node["solid"];
        if (!fluid || !solid || !fluid.IsMap() || !solid.IsMap()) return;
        const YAML::Node interaction = fluid["interaction"];
        if (interaction && interaction.IsMap() && interaction["buoyancy"] &&
            interaction["buoyancy"].as<std::string>() != "none" && solid["buoyancy"]) {
          errors.add(solid["buoyancy"].Mark(), "solid.buoyancy",
                     "counts buoyancy twice: fluid.interaction.buoyancy already gives it");
        }
      });
}

}  // namespace cosim::scene
