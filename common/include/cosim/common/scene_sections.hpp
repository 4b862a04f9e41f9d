// The parts of the scene schema that belong to the run as a whole (time, geometry, coupling,
// output, checkpoint) and the keys every partner section shares. The fluid and solid sections
// are supplied by their solvers, so that each solver owns the description of its own keys.
#pragma once

#include "cosim/common/scene_schema.hpp"

namespace cosim::scene {

// executable, arguments, threads: how cosim starts the partner of a section.
std::vector<Key> partner_keys(const std::string& role);

// A section whose keys beyond the partner keys are not known here (the other solver's section,
// as seen by one solver).
Key unchecked_section(const std::string& name);

// The section of a partner that is not one of ours: the partner keys checked, every other key
// passed on unread for the partner to validate at Init.
Key foreign_partner_section(const std::string& role);

Key scene_schema(Key fluid_section, Key solid_section);

}  // namespace cosim::scene
