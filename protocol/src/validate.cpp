#include "cosim/protocol/validate.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <unordered_set>

namespace cosim::protocol {
namespace {

[[noreturn]] void reject(const std::string& text) {
  throw ProtocolError(v1::Error::CODE_BAD_MESSAGE, text);
}

template <typename Array>
void check_size(const char* message, const char* name, const Array& array, int expected) {
  if (array.size() != expected) {
    reject(std::string(message) + "." + name + " has " + std::to_string(array.size()) +
           " entries, expected " + std::to_string(expected) + " (one per id)");
  }
}

template <typename Array>
void check_finite(const char* message, const char* name, const Array& array,
                  const google::protobuf::RepeatedField<std::uint64_t>& ids) {
  for (int i = 0; i < array.size(); ++i) {
    if (!std::isfinite(array[i])) {
      reject(std::string(message) + "." + name + "[" + std::to_string(i) + "] of particle id " +
             std::to_string(ids[i]) + " is " + std::to_string(array[i]));
    }
  }
}

void check_dimension(const char* message, unsigned got, unsigned expected) {
  if (got != expected) {
    reject(std::string(message) + ".dimension is " + std::to_string(got) + ", the run is " +
           std::to_string(expected) + "D");
  }
}

}  // namespace

void validate_solid_state(const v1::SolidState& s, unsigned dimension) {
  constexpr const char* kName = "SolidState";
  check_dimension(kName, s.dimension(), dimension);
  const int n = s.ids_size();
  const int n3 = dimension == 3 ? n : 0;
  check_size(kName, "x", s.x(), n);
  check_size(kName, "y", s.y(), n);
  check_size(kName, "z", s.z(), n3);
  check_size(kName, "vx", s.vx(), n);
  check_size(kName, "vy", s.vy(), n);
  check_size(kName, "vz", s.vz(), n3);
  check_size(kName, "wx", s.wx(), n3);
  check_size(kName, "wy", s.wy(), n3);
  check_size(kName, "wz", s.wz(), n);
  check_size(kName, "diameter", s.diameter(), n);
  check_size(kName, "density", s.density(), n);
  check_finite(kName, "x", s.x(), s.ids());
  check_finite(kName, "y", s.y(), s.ids());
  check_finite(kName, "z", s.z(), s.ids());
  check_finite(kName, "vx", s.vx(), s.ids());
  check_finite(kName, "vy", s.vy(), s.ids());
  check_finite(kName, "vz", s.vz(), s.ids());
  check_finite(kName, "wx", s.wx(), s.ids());
  check_finite(kName, "wy", s.wy(), s.ids());
  check_finite(kName, "wz", s.wz(), s.ids());
  for (int i = 0; i < n; ++i) {
    if (!(s.diameter(i) > 0.0) || !std::isfinite(s.diameter(i))) {
      reject("SolidState.diameter of particle id " + std::to_string(s.ids(i)) + " is " +
             std::to_string(s.diameter(i)) + " m; it must be positive and finite");
    }
    if (!(s.density(i) > 0.0) || !std::isfinite(s.density(i))) {
      reject("SolidState.density of particle id " + std::to_string(s.ids(i)) + " is " +
             std::to_string(s.density(i)) + " kg/m^3; it must be positive and finite");
    }
  }
  std::unordered_set<std::uint64_t> seen;
  seen.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (!seen.insert(s.ids(i)).second) {
      reject("SolidState.ids holds particle id " + std::to_string(s.ids(i)) + " twice");
    }
  }
}

void validate_solid_state_or_none(const v1::SolidState& s, unsigned dimension) {
  validate_solid_state(s, s.ids_size() == 0 && s.dimension() == 0 ? 0 : dimension);
}

void validate_solid_forces(const v1::SolidForces& f, const v1::SolidState& state) {
  constexpr const char* kName = "SolidForces";
  check_dimension(kName, f.dimension(), state.dimension());
  const int n = state.ids_size();
  check_size(kName, "ids", f.ids(), n);
  for (int i = 0; i < n; ++i) {
    if (f.ids(i) != state.ids(i)) {
      reject("SolidForces.ids[" + std::to_string(i) + "] is particle id " +
             std::to_string(f.ids(i)) + " but the solid state has id " +
             std::to_string(state.ids(i)) + " there (forces must follow the state's order)");
    }
  }
  validate_solid_forces(f, state.dimension());
}

void validate_solid_forces(const v1::SolidForces& f, unsigned dimension) {
  constexpr const char* kName = "SolidForces";
  check_dimension(kName, f.dimension(), dimension);
  const int n = f.ids_size();
  check_size(kName, "fx", f.fx(), n);
  check_size(kName, "fy", f.fy(), n);
  check_size(kName, "fz", f.fz(), dimension == 3 ? n : 0);
  check_finite(kName, "fx", f.fx(), f.ids());
  check_finite(kName, "fy", f.fy(), f.ids());
  check_finite(kName, "fz", f.fz(), f.ids());
}

void validate_advance_request(const v1::AdvanceRequest& r, unsigned dimension) {
  if (!std::isfinite(r.time())) reject("AdvanceRequest.time is " + std::to_string(r.time()));
  if (!(r.dt() > 0.0) || !std::isfinite(r.dt())) {
    reject("AdvanceRequest.dt is " + std::to_string(r.dt()) + " s; it must be positive and finite");
  }
  if (r.subcycles() < 1 || r.subcycles() > kMaxSubcycles) {
    reject("AdvanceRequest.subcycles is " + std::to_string(r.subcycles()) + "; it must be 1 to " +
           std::to_string(kMaxSubcycles));
  }
  validate_solid_state_or_none(r.solids(), dimension);
  const auto& f = r.forces();  // an empty set may leave its dimension unset
  validate_solid_forces(f, f.ids_size() == 0 && f.dimension() == 0 ? 0 : dimension);
}

void validate_advance_reply(const v1::AdvanceReply& r, std::uint64_t step, double end_time) {
  if (r.step() != step) {
    reject("AdvanceReply.step is " + std::to_string(r.step()) + ", the request was step " +
           std::to_string(step));
  }
  if (!(std::abs(r.time() - end_time) <= 1e-9 * std::max(1.0, std::abs(end_time)))) {
    reject("AdvanceReply.time is " + std::to_string(r.time()) + " s, the step ends at " +
           std::to_string(end_time) + " s");
  }
  if (!(r.compute_seconds() >= 0.0) || !std::isfinite(r.compute_seconds())) {
    reject("AdvanceReply.compute_seconds is " + std::to_string(r.compute_seconds()) +
           "; it must be finite and not negative");
  }
  for (int i = 0; i < r.stats_size(); ++i) {
    const std::string& name = r.stats(i).name();
    const bool plain = !name.empty() && name.size() <= kMaxStatNameLength &&
                       std::all_of(name.begin(), name.end(), [](char c) {
                         return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
                       });
    if (!plain) {
      std::string shown;
      for (char c : name.substr(0, kMaxStatNameLength)) {
        shown += std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c) : std::string("?");
      }
      reject("AdvanceReply.stats[" + std::to_string(i) + "].name '" + shown +
             "' is not a column name: letters, digits, '_' and '.', at most " +
             std::to_string(kMaxStatNameLength) + " characters");
    }
  }
}

void validate_same_solids(const v1::SolidState& now, const v1::SolidState& before) {
  if (now.ids_size() != before.ids_size()) {
    reject("SolidState holds " + std::to_string(now.ids_size()) + " particles, the step before " +
           std::to_string(before.ids_size()) + ": the solids of a run are fixed");
  }
  for (int i = 0; i < now.ids_size(); ++i) {
    if (now.ids(i) != before.ids(i)) {
      reject("SolidState.ids[" + std::to_string(i) + "] is particle id " +
             std::to_string(now.ids(i)) + ", the step before id " + std::to_string(before.ids(i)) +
             ": the solids of a run and their order are fixed");
    }
  }
}

}  // namespace cosim::protocol
