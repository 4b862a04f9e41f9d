// Probes on the wire: the shared description (cosim/common/probes.hpp) to and from its message,
// and cosim's check of the samples a partner returns.
#pragma once

#include <functional>
#include <map>
#include <vector>

#include "cosim/common/probes.hpp"
#include "cosim/protocol/codec.hpp"

namespace cosim::protocol {

inline constexpr const char* kProbesCapability = "probes";

v1::Probe probe_message(const probes::Probe& probe);
// Throws ProtocolError(CODE_BAD_MESSAGE) for a kind the partner does not know or a vector of
// another length than the dimension.
probes::Probe probe_of(const v1::Probe& message, unsigned dimension);

// The samples answer the probes asked, in their order: the same ids, each with its count of
// values (NaN allowed: nothing to measure). Throws ProtocolError(CODE_BAD_MESSAGE) naming the
// probe.
void validate_probe_samples(const google::protobuf::RepeatedPtrField<v1::ProbeSample>& samples,
                            const std::vector<const probes::Probe*>& asked, unsigned dimension);

// A partner's side: the probes Init gave it, sampled when cosim asks.
class PartnerProbes {
 public:
  using Measure = std::function<std::vector<double>(const probes::Probe&)>;

  PartnerProbes() = default;
  // Throws ProtocolError(CODE_BAD_MESSAGE) for a malformed probe or an id given twice.
  PartnerProbes(const google::protobuf::RepeatedPtrField<v1::Probe>& list, unsigned dimension);

  const std::vector<probes::Probe>& all() const { return probes_; }
  // Every probe (the Init reply's samples at t0).
  void sample_all(const Measure& measure,
                  google::protobuf::RepeatedPtrField<v1::ProbeSample>* out) const;
  // The probes of `ids`, in that order; throws ProtocolError(CODE_BAD_MESSAGE) for an id that
  // Init did not give.
  void sample(const google::protobuf::RepeatedField<std::uint32_t>& ids, const Measure& measure,
              google::protobuf::RepeatedPtrField<v1::ProbeSample>* out) const;

 private:
  std::vector<probes::Probe> probes_;
  std::map<std::uint32_t, std::size_t> index_;
};

}  // namespace cosim::protocol
