#pragma once
// Writes sampled states as CSV or JSON, row by row (a run may have 10⁷ samples).
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "physics/invariants.hpp"
#include "physics/observable_registry.hpp"
#include "physics/state.hpp"

namespace toptrace::app {

enum class SampleFormat { Csv, Json };

// The default CSV header, exactly; the JSON "columns" hold the same names.
inline constexpr const char* kSampleColumns = physics::kDefaultSampleColumns.data();

// What the JSON form records about the run (CSV has only the header line).
struct SampleRunInfo {
  std::string scene;  // path of the scene file
  std::string title;
  std::string motion;                // "custom", "sleeping", ...
  std::string integrator;            // "adaptive", ...
  double dt = 0;                     // s
  double duration = 0;               // s
  std::vector<std::string> columns;  // the header, names of physics::observable_specs(); empty:
                                     // kSampleColumns
};

// CSV: the header line, then one line per sample, numbers as %.17g (round-trip exact).
// JSON: {"scene", "title", "motion", "integrator", "dt", "duration", "columns": [..],
//        "rows": [[..], ..], "drift": {"energy_rel", "k_dot_m_abs", "K_norm_abs",
//        "orthogonality", "omega3_abs", "omega3_invariant"}}; non-finite numbers are written as
//        null.
class SampleWriter {
 public:
  SampleWriter(std::ostream& out, SampleFormat format, const SampleRunInfo& info);
  // One row: a value per column, in column order.
  void add(std::span<const double> row);
  // A row of the default columns (kSampleColumns).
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
