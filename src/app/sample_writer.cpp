#include "app/sample_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

namespace toptrace::app {
namespace {

constexpr std::size_t kFlushBytes = 1 << 20;

void append_number(std::string& out, double x, SampleFormat format) {
  if (format == SampleFormat::Json && !std::isfinite(x)) {
    out += "null";  // JSON has no NaN or infinity
    return;
  }
  fmt::format_to(std::back_inserter(out), "{:.17g}", x);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<int>(c));
        else
          out += c;
    }
  }
  return out + "\"";
}

}  // namespace

SampleWriter::SampleWriter(std::ostream& out, SampleFormat format, const SampleRunInfo& info)
    : out_(out), format_(format) {
  if (format_ == SampleFormat::Csv) {
    buffer_ = std::string(kSampleColumns) + "\n";
    return;
  }
  buffer_ = "{\n  \"scene\": " + json_string(info.scene) +
            ",\n  \"title\": " + json_string(info.title) +
            ",\n  \"motion\": " + json_string(info.motion) +
            ",\n  \"integrator\": " + json_string(info.integrator) + ",\n  \"dt\": ";
  append_number(buffer_, info.dt, format_);
  buffer_ += ",\n  \"duration\": ";
  append_number(buffer_, info.duration, format_);
  buffer_ += ",\n  \"columns\": [";
  const std::string columns = kSampleColumns;
  std::size_t start = 0;
  while (start <= columns.size()) {
    const std::size_t comma = std::min(columns.find(',', start), columns.size());
    if (start > 0) buffer_ += ", ";
    buffer_ += json_string(columns.substr(start, comma - start));
    start = comma + 1;
  }
  buffer_ += "],\n  \"rows\": [";
}

void SampleWriter::add(double t, const physics::State& s, const physics::Invariants& inv) {
  const bool json = format_ == SampleFormat::Json;
  if (json) buffer_ += first_row_ ? "\n    [" : ",\n    [";
  first_row_ = false;
  const char* separator = json ? ", " : ",";
  append_number(buffer_, t, format_);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      buffer_ += separator;
      append_number(buffer_, s.R(i, j), format_);
    }
  for (int i = 0; i < 3; ++i) {
    buffer_ += separator;
    append_number(buffer_, s.omega[i], format_);
  }
  buffer_ += separator;
  append_number(buffer_, inv.energy, format_);
  buffer_ += separator;
  append_number(buffer_, inv.k_dot_m, format_);
  buffer_ += json ? "]" : "\n";
  flush_if_full();
}

void SampleWriter::finish(const physics::InvariantDrift& drift) {
  if (format_ == SampleFormat::Json) {
    buffer_ += "\n  ],\n  \"drift\": {\"energy_rel\": ";
    append_number(buffer_, drift.energy_rel, format_);
    buffer_ += ", \"k_dot_m_abs\": ";
    append_number(buffer_, drift.k_dot_m_abs, format_);
    buffer_ += ", \"K_norm_abs\": ";
    append_number(buffer_, drift.K_norm_abs, format_);
    buffer_ += ", \"orthogonality\": ";
    append_number(buffer_, drift.orthogonality, format_);
    buffer_ += ", \"omega3_abs\": ";
    append_number(buffer_, drift.omega3_abs, format_);
    buffer_ += "}\n}\n";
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
