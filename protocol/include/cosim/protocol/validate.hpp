// Invariants of the coupling data. Every array that crosses the wire is checked on receipt:
// sizes against the id count, finite values, positive diameters and densities, unique ids.
#pragma once

#include "cosim/protocol/codec.hpp"

namespace cosim::protocol {

// Throws ProtocolError(CODE_BAD_MESSAGE) naming the array, the index and the particle id.
void validate_solid_state(const v1::SolidState& state, unsigned dimension);

// Checks the forces against the state they answer: same dimension, same ids in the same order.
void validate_solid_forces(const v1::SolidForces& forces, const v1::SolidState& state);

}  // namespace cosim::protocol
