#pragma once
// What every benchmark under bench/ shares: a count of heap allocations (the timed loop
// must leave it unchanged), wall and process CPU time, and the machine's load average
// (other work may share the cores; the reports print it beside the grind times).
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace plunge::bench {

using Clock = std::chrono::steady_clock;

// Every operator new and every malloc/calloc/realloc of the Plunge code so far (the
// executable links with --wrap=malloc,calloc,realloc: plunge_bench() in CMakeLists.txt).
long long allocations();
double seconds_since(Clock::time_point t0);
// CPU time of the process, all threads: with the wall time it shows the cores' share the
// run had.
double process_cpu_seconds();
std::string load_average();  // "1 5 15" minute averages from /proc/loadavg
// FNV-1a hash of the bytes of a state (printed beside the bitwise comparison).
std::uint64_t fnv1a(const std::vector<double>& v);
std::string isa();  // the vector instruction set compiled for

// The final states of every repetition and thread count compared byte for byte with the first
// one (results must not depend on the thread count); a difference is printed when found.
class SameState {
 public:
  void check(const std::vector<double>& state);
  bool identical() const { return identical_; }
  std::uint64_t hash() const { return hash_; }  // of the first state
  std::size_t size() const { return reference_.size(); }

 private:
  std::vector<double> reference_;
  std::uint64_t hash_ = 0;
  bool identical_ = true;
};

}  // namespace plunge::bench
