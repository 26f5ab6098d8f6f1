#include "app/sample_writer.hpp"

#include <fmt/format.h>

#include <array>
#include <iterator>
#include <nlohmann/json.hpp>
#include <vector>

#include "physics/drift_json.hpp"

namespace toptrace::app {
namespace {

constexpr std::size_t kFlushBytes = 1 << 20;

using Json = nlohmann::ordered_json;  // keys in the order written

std::vector<std::string> default_columns() {
  std::vector<std::string> names;
  const std::string_view all = kSampleColumns;
  for (std::size_t start = 0; start <= all.size();) {
    const std::size_t comma = std::min(all.find(',', start), all.size());
    names.emplace_back(all.substr(start, comma - start));
    start = comma + 1;
  }
  return names;
}

std::string csv_header(const std::vector<std::string>& names) {
  std::string line;
  for (const std::string& n : names) (line += line.empty() ? "" : ",") += n;
  return line;
}

// The values of one sample in column order.
std::array<double, 15> row_of(double t, const physics::State& s, const physics::Invariants& inv) {
  std::array<double, 15> row{};
  row[0] = t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) row[static_cast<std::size_t>(1 + 3 * i + j)] = s.R(i, j);
  for (int i = 0; i < 3; ++i) row[static_cast<std::size_t>(10 + i)] = s.omega[i];
  row[13] = inv.energy;
  row[14] = inv.k_dot_m;
  return row;
}

}  // namespace

SampleWriter::SampleWriter(std::ostream& out, SampleFormat format, const SampleRunInfo& info)
    : out_(out), format_(format) {
  const std::vector<std::string> names = info.columns.empty() ? default_columns() : info.columns;
  if (format_ == SampleFormat::Csv) {
    buffer_ = csv_header(names) + "\n";
    return;
  }
  // The object up to its "rows" array, which add() streams: a run may hold 10⁷ samples.
  const Json head = {{"scene", info.scene},   {"title", info.title},
                     {"motion", info.motion}, {"integrator", info.integrator},
                     {"dt", info.dt},         {"duration", info.duration},
                     {"columns", names}};
  buffer_ = head.dump(2);
  buffer_.erase(buffer_.find_last_of('}'));  // reopen the object: "rows" and "drift" follow
  while (!buffer_.empty() && buffer_.back() == '\n') buffer_.pop_back();
  buffer_ += ",\n  \"rows\": [";
}

void SampleWriter::add(double t, const physics::State& s, const physics::Invariants& inv) {
  add(row_of(t, s, inv));
}

void SampleWriter::add(std::span<const double> row) {
  if (format_ == SampleFormat::Json) {
    buffer_ += first_row_ ? "\n    " : ",\n    ";
    buffer_ += Json(std::vector<double>(row.begin(), row.end())).dump();  // non-finite: null
  } else {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) buffer_ += ',';
      fmt::format_to(std::back_inserter(buffer_), "{:.17g}", row[i]);
    }
    buffer_ += '\n';
  }
  first_row_ = false;
  flush_if_full();
}

void SampleWriter::finish(const physics::InvariantDrift& drift) {
  if (format_ == SampleFormat::Json) {
    buffer_ += "\n  ],\n  \"drift\": " + physics::drift_json(drift).dump() + "\n}\n";
  }
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
  out_.flush();
}

void SampleWriter::flush_if_full() {
  if (buffer_.size() < kFlushBytes) return;
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
}

}  // namespace toptrace::app
