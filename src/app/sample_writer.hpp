#pragma once
// Writes sampled states as CSV or JSON, row by row (a run may have 10⁷ samples).
#include <ostream>
#include <string>

#include "physics/invariants.hpp"
#include "physics/state.hpp"

namespace toptrace::app {

enum class SampleFormat { Csv, Json };

// What the JSON form records about the run (CSV has only the header line).
struct SampleRunInfo {
  std::string scene;  // path of the scene file
  std::string title;
  std::string motion;      // "custom", "sleeping", ...
  std::string integrator;  // "adaptive", ...
  double dt = 0;           // s
  double duration = 0;     // s
};

// The CSV header, exactly; the JSON "columns" hold the same names.
inline constexpr const char* kSampleColumns =
    "t,R11,R12,R13,R21,R22,R23,R31,R32,R33,Omega1,Omega2,Omega3,energy,k_dot_m";

// CSV: the header line, then one line per sample, numbers as %.17g (round-trip exact).
// JSON: {"scene", "title", "motion", "integrator", "dt", "duration", "columns": [..],
//        "rows": [[..], ..], "drift": {"energy_rel", "k_dot_m_abs", "K_norm_abs",
//        "orthogonality", "omega3_abs"}}; non-finite numbers are written as null.
class SampleWriter {
 public:
  SampleWriter(std::ostream& out, SampleFormat format, const SampleRunInfo& info);
  void add(double t, const physics::State& s, const physics::Invariants& inv);
  // Ends the document (JSON: writes the drift); flushes.
  void finish(const physics::InvariantDrift& drift);

 private:
  void flush_if_full();

  std::ostream& out_;
  SampleFormat format_;
  std::string buffer_;
  bool first_row_ = true;
};

}  // namespace toptrace::app
