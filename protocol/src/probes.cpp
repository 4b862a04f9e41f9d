#include "cosim/protocol/probes.hpp"

#include <string>

namespace cosim::protocol {

namespace {

[[noreturn]] void reject(const std::string& text) {
  throw ProtocolError(v1::Error::CODE_BAD_MESSAGE, text);
}

}  // namespace

v1::Probe probe_message(const probes::Probe& probe) {
  v1::Probe message;
  message.set_id(probe.id);
  message.set_kind(probes::kind_name(probe.kind));
  message.mutable_position()->Assign(probe.position.begin(), probe.position.end());
  message.mutable_direction()->Assign(probe.direction.begin(), probe.direction.end());
  message.set_target(probe.target);
  message.set_diameter(probe.diameter);
  return message;
}

probes::Probe probe_of(const v1::Probe& message, unsigned dimension) {
  probes::Probe probe;
  probe.id = message.id();
  probe.name = "probe " + std::to_string(message.id());
  const std::optional<probes::Kind> kind = probes::kind_from_name(message.kind());
  if (!kind)
    reject("Probe " + std::to_string(message.id()) + " has unknown kind '" + message.kind() + "'");
  probe.kind = *kind;
  auto vector = [&](const google::protobuf::RepeatedField<double>& field, const char* what) {
    if (!field.empty() && field.size() != static_cast<int>(dimension)) {
      reject("Probe " + std::to_string(message.id()) + "." + what + " has " +
             std::to_string(field.size()) + " components in a " + std::to_string(dimension) +
             "D run");
    }
    return std::vector<double>(field.begin(), field.end());
  };
  probe.position = vector(message.position(), "position");
  probe.direction = vector(message.direction(), "direction");
  probe.target = message.target();
  probe.diameter = message.diameter();
  if (!(probe.diameter >= 0.0) || (probe.diameter > 0.0 && probe.direction.empty()))
    reject("Probe " + std::to_string(message.id()) + " has diameter " +
           std::to_string(probe.diameter) + " without the normal of its wall face");
  return probe;
}

void validate_probe_samples(const google::protobuf::RepeatedPtrField<v1::ProbeSample>& samples,
                            const std::vector<const probes::Probe*>& asked, unsigned dimension) {
  if (samples.size() != static_cast<int>(asked.size())) {
    reject("the reply has " + std::to_string(samples.size()) + " probe samples for the " +
           std::to_string(asked.size()) + " probes asked");
  }
  for (std::size_t k = 0; k < asked.size(); ++k) {
    const v1::ProbeSample& sample = samples[static_cast<int>(k)];
    const probes::Probe& probe = *asked[k];
    if (sample.id() != probe.id) {
      reject("probe sample " + std::to_string(k) + " is for probe id " +
             std::to_string(sample.id()) + ", expected id " + std::to_string(probe.id) + " ('" +
             probe.name + "')");
    }
    const std::size_t count = probes::value_count(probe.kind, static_cast<int>(dimension));
    if (static_cast<std::size_t>(sample.values_size()) != count) {
      reject("probe '" + probe.name + "' (" + probes::kind_name(probe.kind) + ") has " +
             std::to_string(sample.values_size()) + " values, expected " + std::to_string(count));
    }
  }
}

PartnerProbes::PartnerProbes(const google::protobuf::RepeatedPtrField<v1::Probe>& list,
                             unsigned dimension) {
  for (const v1::Probe& message : list) {
    if (!index_.emplace(message.id(), probes_.size()).second)
      reject("InitRequest.probes gives probe id " + std::to_string(message.id()) + " twice");
    probes_.push_back(probe_of(message, dimension));
  }
}

namespace {

void add_sample(const probes::Probe& probe, const PartnerProbes::Measure& measure,
                google::protobuf::RepeatedPtrField<v1::ProbeSample>* out) {
  v1::ProbeSample* sample = out->Add();
  sample->set_id(probe.id);
  for (double value : measure(probe)) sample->add_values(value);
}

}  // namespace

void PartnerProbes::sample_all(const Measure& measure,
                               google::protobuf::RepeatedPtrField<v1::ProbeSample>* out) const {
  for (const auto& probe : probes_) add_sample(probe, measure, out);
}

void PartnerProbes::sample(const google::protobuf::RepeatedField<std::uint32_t>& ids,
                           const Measure& measure,
                           google::protobuf::RepeatedPtrField<v1::ProbeSample>* out) const {
  for (std::uint32_t id : ids) {
    const auto it = index_.find(id);
    if (it == index_.end())
      reject("AdvanceRequest.sample_probes names probe id " + std::to_string(id) +
             ", which Init did not give");
    add_sample(probes_[it->second], measure, out);
  }
}

}  // namespace cosim::protocol
