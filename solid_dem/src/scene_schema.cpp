#include "cosim/dem/scene_schema.hpp"

#include <map>

#include "cosim/common/scene_sections.hpp"

namespace cosim::dem {

scene::Key solid_section_schema() {
  using scene::Key;
  std::vector<Key> keys = scene::partner_keys("solid");
  keys.push_back(
      Key::section_list(
          "particles",
          {
              Key::integer("id").at_least(0).required().meaning("global particle id, unique"),
              Key::vector("position").unit("m").required().meaning("centre"),
              Key::vector("velocity").unit("m/s").fallback("0").meaning("initial velocity"),
              Key::number("diameter").unit("m").above(0).required().meaning("diameter d_s"),
              Key::number("density").unit("kg/m^3").above(0).required().meaning(
                  "material density rho_s"),
          })
          .fallback("[]")
          .meaning("individually placed particles"));
  return Key::section("solid", std::move(keys))
      .meaning("The solid (DEM) partner. Omit the section and no solid process starts.")
      .checked([](const YAML::Node& node, const std::string& path, scene::ErrorSink& errors) {
        std::map<long long, std::size_t> seen;
        const YAML::Node particles = node["particles"];
        for (std::size_t i = 0; i < particles.size(); ++i) {
          const long long id = particles[i]["id"].as<long long>();
          if (auto [it, fresh] = seen.emplace(id, i); !fresh) {
            errors.add(particles[i]["id"].Mark(), path + ".particles[" + std::to_string(i) + "].id",
                       "particle id " + std::to_string(id) + " is already used by particles[" +
                           std::to_string(it->second) + "]");
          }
        }
      });
}

}  // namespace cosim::dem
