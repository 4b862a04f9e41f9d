// Probes: what a scene asks to be measured during a run (scene section `probes`, written to
// probes.csv by cosim). This file holds the description every component shares, the schema of
// the section and the measurements cosim makes itself from the solid state it is sent (the beads'
// front and the bed height); the fluid's probes are evaluated by the fluid partner
// (fluid_isph/src/probes.cpp), the beads' share of a force by the solid partner.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/common/scene_schema.hpp"

namespace cosim::probes {

enum class Kind { WaterLevel, Pressure, Velocity, Force, Front, BedHeight };

struct Probe {
  std::uint32_t id = 0;  // its place in the scene's list
  std::string name;
  Kind kind = Kind::Pressure;
  std::vector<double> position;   // m: the point, or the foot of a vertical line
  std::vector<double> direction;  // unit: the front's direction; up (against gravity) for lines
  std::string target;             // force: its `wall` (ForceTarget); front: "fluid" or "beads"
  double interval = 0.0;          // s between samples; 0: every coupling step
  double diameter = 0.0;          // m: a pressure sensor's width on a wall face (direction: its
                                  // normal, into the fluid); 0: a point
};

std::string kind_name(Kind kind);
// The kind of that name ("water_level", ...); none for another name.
std::optional<Kind> kind_from_name(const std::string& name);

// What a force probe's `wall` names: the gate, every wall together, a face of the tank
// ("tank.x_min" ... "tank.z_max") or one of the scene's boxes ("boxes.N" for geometry.boxes[N]).
struct ForceTarget {
  enum class Kind { Gate, Walls, TankFace, Box };
  Kind kind = Kind::Walls;
  int axis = 0;      // TankFace: 0 x, 1 y, 2 z
  bool max = false;  // TankFace: the face at the tank's max along the axis
  int box = 0;       // Box: its index in geometry.boxes
};
// Throws std::invalid_argument for a name that is none of these.
ForceTarget force_target(const std::string& wall);

// Numbers one sample of the probe holds: a vector for velocity and force, else one.
std::size_t value_count(Kind kind, int dimension);

// Who measures it: the fluid partner, the solid partner, cosim from the solid state. A force
// is measured by both partners, each for its own share.
bool measured_by_fluid(const Probe& probe);
bool measured_by_solid(const Probe& probe);
bool measured_from_solid_state(const Probe& probe);

// The section's schema (one entry of the top level of the scene).
scene::Key probes_section();
// What the section cannot check alone: unique names, and the sections and gravity its probes
// need.
void check_probes_against_scene(const YAML::Node& root, scene::ErrorSink& errors);

// The unit normal, into the fluid, of the wall face (a tank face or a face of a box in
// geometry.boxes) that `point` lies on; empty when it lies on none.
std::vector<double> face_normal_at(const YAML::Node& root, const std::vector<double>& point);

// The probes of a validated scene, in its order, their directions normalized.
std::vector<Probe> probes_of(const YAML::Node& root);

// Beads as the solid state gives them (m): coordinate[a][k] is bead k's centre along axis a.
struct Beads {
  int dimension = 2;
  std::vector<double> coordinate[3];
  std::vector<double> diameter;
};

// The beads' front: the furthest leading edge (centre plus radius along the direction) of a bead
// with at least two others within 1.5 of its diameters, so that beads thrown ahead of the flow
// do not count; NaN without such a bead.
double bead_front(const Beads& beads, const std::vector<double>& direction);
// The bed height: how far above the foot the line up from it leaves the highest bead it
// crosses; 0 where it crosses none.
double bed_height(const Beads& beads, const std::vector<double>& foot,
                  const std::vector<double>& up);

}  // namespace cosim::probes
