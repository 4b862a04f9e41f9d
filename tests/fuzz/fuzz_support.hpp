// Shared by the fuzzers: a seeded generator of messages near valid ones (every field of a real
// AdvanceRequest/Reply, then mutated: bytes flipped, cut, spliced, varints rewritten) and the
// regression corpus under tests/fuzz/corpus/ (each file one input that a partner must refuse).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cosim/protocol/codec.hpp"

namespace cosim::fuzz {

namespace v1 = ::cosim::v1;

class MessageSource {
 public:
  explicit MessageSource(std::uint64_t seed) : random_(seed) {}

  // A random body of any type, with arrays of random (often inconsistent) sizes and values
  // drawn from the awkward ones (0, -0, NaN, inf, huge, tiny, negative).
  v1::Envelope envelope(unsigned dimension) {
    v1::Envelope e;
    e.set_protocol_version(pick(8) == 0 ? static_cast<std::uint32_t>(random_()) : 1u);
    e.set_sequence(pick(4) == 0 ? random_() : sequence_++);
    switch (pick(8)) {
      case 0: {
        auto* a = e.mutable_advance();
        a->set_step(pick(4) == 0 ? random_() : pick(100));
        a->set_time(number());
        a->set_dt(number());
        a->set_subcycles(pick(3) == 0 ? static_cast<std::uint32_t>(random_()) : pick(5));
        a->set_write_frame(pick(2) == 0);
        solids(a->mutable_solids(), dimension);
        forces(a->mutable_forces(), dimension);
        break;
      }
      case 1: {
        auto* r = e.mutable_advance_reply();
        r->set_step(pick(100));
        r->set_time(number());
        r->set_max_stable_dt(number());
        r->set_compute_seconds(number());
        forces(r->mutable_forces(), dimension);
        solids(r->mutable_solids(), dimension);
        for (int i = 0, n = pick(4); i < n; ++i) {
          auto* s = r->add_stats();
          s->set_name(text());
          s->set_value(number());
        }
        break;
      }
      case 2:
        e.mutable_init()->set_scene_yaml(text());
        e.mutable_init()->set_output_dir(path());
        solids(e.mutable_init()->mutable_solids(), dimension);
        break;
      case 3: {
        auto* c = e.mutable_checkpoint();
        c->set_step(pick(100));
        c->set_time(number());
        c->set_path(path());
        break;
      }
      case 4: {
        auto* r = e.mutable_restore();
        r->set_path(path());
        r->set_checksum(text());
        r->set_step(random_());
        r->set_time(number());
        break;
      }
      case 5:
        e.mutable_hello()->set_session_token(text());
        e.mutable_hello()->set_protocol_version(pick(3));
        e.mutable_hello()->set_role(static_cast<v1::Role>(pick(4)));
        break;
      case 6:
        e.mutable_error()->set_code(static_cast<v1::Error::Code>(pick(10)));
        e.mutable_error()->set_text(text());
        break;
      default:
        break;  // no body
    }
    return e;
  }

  // The bytes of an envelope, mutated one way or another (or left whole).
  std::string frame(unsigned dimension) {
    std::string bytes = envelope(dimension).SerializeAsString();
    switch (pick(6)) {
      case 0:
        for (int i = 0, n = 1 + pick(8); i < n && !bytes.empty(); ++i) {
          bytes[pick(bytes.size())] ^= static_cast<char>(1 << pick(8));
        }
        break;
      case 1:
        if (!bytes.empty()) bytes.resize(pick(bytes.size()));
        break;
      case 2:
        bytes = spliced(bytes, raw(1 + pick(16)));
        break;
      case 3:
        bytes = raw(pick(64));
        break;
      case 4:  // a length or varint field set to its largest value
        bytes = spliced(bytes, std::string("\xff\xff\xff\xff\x0f", 5));
        break;
      default:
        break;
    }
    return bytes;
  }

  std::uint64_t pick(std::uint64_t n) { return n == 0 ? 0 : random_() % n; }

 private:
  std::string spliced(const std::string& bytes, const std::string& piece) {
    const std::size_t at = bytes.empty() ? 0 : pick(bytes.size());
    return bytes.substr(0, at) + piece + bytes.substr(at);
  }
  double number() {
    static const double awkward[] = {0.0,
                                     -0.0,
                                     std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(),
                                     1e308,
                                     -1e308,
                                     1e-308,
                                     4.9e-324,
                                     -1.0,
                                     1e-3,
                                     1.0};
    if (pick(3) == 0) return std::uniform_real_distribution<double>(-1.0, 1.0)(random_);
    return awkward[pick(std::size(awkward))];
  }
  std::string raw(std::size_t n) {
    std::string s(n, '\0');
    for (auto& c : s) c = static_cast<char>(random_());
    return s;
  }
  std::string text() { return pick(4) == 0 ? raw(pick(40)) : std::string("scene.yaml"); }
  // A file name in the partner's working folder (the fuzzer's own temporary one): never a
  // path that leads elsewhere, whatever bytes it holds.
  std::string path() {
    std::string name = "fuzz_" + raw(pick(12));
    for (auto& c : name) {
      if (c == '/' || c == '\0') c = '_';
    }
    return name;
  }
  void solids(v1::SolidState* s, unsigned dimension) {
    s->set_dimension(pick(6) == 0 ? pick(5) : dimension);
    const int n = pick(6);
    for (int i = 0; i < n; ++i) s->add_ids(pick(4) == 0 ? pick(3) : i);
    for (auto* a : {s->mutable_x(), s->mutable_y(), s->mutable_z(), s->mutable_vx(),
                    s->mutable_vy(), s->mutable_vz(), s->mutable_wx(), s->mutable_wy(),
                    s->mutable_wz(), s->mutable_diameter(), s->mutable_density()}) {
      const int m = pick(5) == 0 ? pick(8) : n;
      for (int i = 0; i < m; ++i) a->Add(number());
    }
  }
  void forces(v1::SolidForces* f, unsigned dimension) {
    f->set_dimension(pick(6) == 0 ? pick(5) : dimension);
    const int n = pick(6);
    for (int i = 0; i < n; ++i) f->add_ids(i);
    for (auto* a : {f->mutable_fx(), f->mutable_fy(), f->mutable_fz()}) {
      const int m = pick(5) == 0 ? pick(8) : n;
      for (int i = 0; i < m; ++i) a->Add(number());
    }
  }

  std::mt19937_64 random_;
  std::uint64_t sequence_ = 1;
};

// Every file of the regression corpus, whole.
inline std::vector<std::string> corpus(const std::string& folder) {
  std::vector<std::string> inputs;
  if (!std::filesystem::is_directory(folder)) return inputs;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::ifstream in(entry.path(), std::ios::binary);
    inputs.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return inputs;
}

}  // namespace cosim::fuzz
