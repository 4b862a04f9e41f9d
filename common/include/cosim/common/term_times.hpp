// Calls and wall time of each physical term a solver evaluates: reported per step in
// metrics.csv, and read by the tests that prove a term the scene leaves out is never run.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cosim {

class TermTimes {
 public:
  struct Entry {
    std::string name;
    std::uint64_t calls = 0;  // evaluations of the term (one per step and term)
    double seconds = 0.0;     // wall time spent in it
  };

  // Runs `work` as one evaluation of `term`.
  template <typename Work>
  void time(std::string_view term, Work&& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    Entry& e = entry(term);
    ++e.calls;
    e.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  // Adds `calls` evaluations of `term` that were done inside a fused loop, where timing each
  // term apart would cost more than the term (the DEM's per-contact terms).
  void count(std::string_view term, std::uint64_t calls) {
    if (calls > 0) entry(term).calls += calls;
  }

  std::uint64_t calls(std::string_view term) const {
    for (const auto& e : entries_)
      if (e.name == term) return e.calls;
    return 0;
  }
  double seconds(std::string_view term) const {
    for (const auto& e : entries_)
      if (e.name == term) return e.seconds;
    return 0.0;
  }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  Entry& entry(std::string_view term) {
    for (auto& e : entries_)
      if (e.name == term) return e;
    entries_.push_back({std::string(term)});
    return entries_.back();
  }

  std::vector<Entry> entries_;  // a handful of terms: a linear search is the fastest lookup
};

}  // namespace cosim
