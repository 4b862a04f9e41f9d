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
              Key::integer("id")
                  .at_least(0)
                  .at_most(9007199254740992.0)  // 2^53: every id up to it is exact
                  .required()
                  .meaning("global particle id, unique"),
              Key::vector("position").unit("m").required().meaning("centre"),
              Key::vector("velocity").unit("m/s").fallback("0").meaning("initial velocity"),
              Key::number("diameter").unit("m").above(0).required().meaning("diameter d_s"),
              Key::number("density").unit("kg/m^3").above(0).required().meaning(
                  "material density rho_s"),
          })
          .fallback("[]")
          .meaning("individually placed particles"));
  keys.push_back(
      Key::section_list(
          "fill",
          {
              Key::vector("min").unit("m").required().meaning("lower corner of the region"),
              Key::vector("max").unit("m").required().meaning("upper corner of the region"),
              Key::choice("arrangement", {"lattice", "random"})
                  .fallback("lattice")
                  .meaning("lattice: square/cubic lattice; random: random sequential addition "
                           "without overlap (a loose random packing)"),
              Key::number("diameter")
                  .unit("m")
                  .above(0)
                  .required()
                  .meaning("diameter (the smallest, when diameter_max is set)"),
              Key::number("diameter_max")
                  .unit("m")
                  .at_least(0)
                  .fallback("0")
                  .meaning("polydisperse: diameters uniform in [diameter, diameter_max]; 0: "
                           "monodisperse"),
              Key::number("density").unit("kg/m^3").above(0).required().meaning("material density"),
              Key::number("spacing").at_least(1).fallback("1.0").meaning(
                  "lattice pitch in largest diameters"),
              Key::integer("count").at_least(0).fallback("0").meaning(
                  "random: number of particles (the region may hold fewer: an error says so)"),
              Key::integer("seed")
                  .at_least(0)
                  .at_most(9007199254740992.0)  // 2^53
                  .fallback("1")
                  .meaning("random generator seed"),
              Key::vector("velocity").unit("m/s").fallback("0").meaning("initial velocity"),
              Key::number("velocity_jitter")
                  .unit("m/s")
                  .at_least(0)
                  .fallback("0")
                  .meaning("adds a random U(-jitter, jitter) to each velocity component"),
              Key::boolean("fixed").fallback("false").meaning(
                  "kinematic particles: forces do not move them, they keep the region's "
                  "`velocity` (zero: a rough base of glued beads; nonzero: a bed moved through "
                  "the fluid); they touch the others as walls of infinite mass, and neither "
                  "each other nor the walls"),
          })
          .fallback("[]")
          .meaning("regions filled with particles; ids follow the largest id of `particles`"));
  keys.push_back(
      Key::section(
          "contact",
          {
              Key::number("stiffness")
                  .unit("N/m")
                  .above(0)
                  .required()
                  .meaning("normal spring stiffness k_n"),
              Key::number("restitution")
                  .above(0)
                  .at_most(1)
                  .required()
                  .meaning("coefficient of restitution e of a normal impact (Eq. 32, exact)"),
              Key::number("tangential_stiffness_ratio")
                  .above(0)
                  .fallback("0.2857142857142857")
                  .meaning("k_t / k_n (2/7 makes normal and tangential periods match)"),
              Key::number("friction")
                  .at_least(0)
                  .fallback("0")
                  .meaning("Coulomb friction coefficient mu; 0 switches tangential forces off"),
              Key::number("rolling_friction")
                  .at_least(0)
                  .fallback("0")
                  .meaning("rolling resistance coefficient mu_r (constant torque); 0: off"),
          })
          .meaning("Contacts between particles and with walls. Without this section "
                   "particles pass through each other and through the walls."));
  keys.push_back(
      Key::boolean("rotation")
          .fallback("true")
          .meaning("integrate angular velocities (torques from friction and rolling resistance)"));
  keys.push_back(Key::choice("integrator", {"velocity_verlet", "symplectic_euler"})
                     .fallback("velocity_verlet")
                     .meaning("time integration of the particle motion"));
  keys.push_back(Key::number("steps_per_contact")
                     .at_least(1)
                     .fallback("20")
                     .meaning("the stable step is the contact time divided by this"));
  keys.push_back(
      Key::number("max_initial_overlap")
          .at_least(0)
          .fallback("0.01")
          .meaning("largest initial overlap allowed, as a fraction of the smaller diameter"));
  keys.push_back(
      Key::section("buoyancy",
                   {
                       Key::number("fluid_density")
                           .unit("kg/m^3")
                           .above(0)
                           .fallback("1000")
                           .meaning("density of the still fluid"),
                       Key::number("surface_height")
                           .unit("m")
                           .required()
                           .meaning("height of its flat free surface, measured against gravity"),
                   })
          .meaning("Archimedes buoyancy of Eq. 26 in a still fluid for scenes without "
                   "a fluid partner; the immersed part of a bead at the surface is a "
                   "spherical cap."));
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
