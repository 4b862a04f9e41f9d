// Invariants of the coupling data. Every array that crosses the wire is checked on receipt:
// sizes against the id count, finite values, positive diameters and densities, unique ids.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cosim/protocol/codec.hpp"

namespace cosim::protocol {

// Throws ProtocolError(CODE_BAD_MESSAGE) naming the array, the index and the particle id.
void validate_solid_state(const v1::SolidState& state, unsigned dimension);

// The same, where an empty set may leave its dimension unset (a run without solids).
void validate_solid_state_or_none(const v1::SolidState& state, unsigned dimension);

// Checks the forces against the state they answer: same dimension, same ids in the same order.
void validate_solid_forces(const v1::SolidForces& forces, const v1::SolidState& state);
// Checks the forces on their own: the run's dimension, one finite value per id and axis.
void validate_solid_forces(const v1::SolidForces& forces, unsigned dimension);

// The most subcycles one coupling step may ask of a solid: beyond it a step is a fault (a
// partner's stability limit that small stops the run rather than stalling it).
inline constexpr std::uint32_t kMaxSubcycles = 1000000;

// A partner's check of what it is asked to do: time finite, dt positive and finite, subcycles
// 1 to kMaxSubcycles, and the solids or forces it carries as above.
void validate_advance_request(const v1::AdvanceRequest& request, unsigned dimension);

// cosim's check of a reply to AdvanceRequest(step) for the step that ends at end_time: the step
// echoed, the time within 1e-9 relative, compute_seconds finite and not negative, and every
// statistic's name a plain column name (it becomes a header of metrics.csv).
inline constexpr std::size_t kMaxStatNameLength = 64;
void validate_advance_reply(const v1::AdvanceReply& reply, std::uint64_t step, double end_time);

// The solids of a run are fixed: the same ids in the same order at every step.
void validate_same_solids(const v1::SolidState& now, const v1::SolidState& before);

}  // namespace cosim::protocol
