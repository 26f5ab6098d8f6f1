#include "util/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace toptrace {
namespace {

constexpr auto kRedrawInterval = std::chrono::milliseconds(100);  // Terminal
constexpr auto kLineInterval = std::chrono::seconds(5);           // Lines

double seconds_between(Progress::Clock::time_point a, Progress::Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

}  // namespace

Progress::Progress(std::int64_t total, std::string label, Mode mode, std::FILE* stream)
    : total_(std::max<std::int64_t>(total, 0)),
      label_(std::move(label)),
      mode_(mode),
      stream_(stream),
      start_(Clock::now()),
      last_print_(start_) {
  if (mode_ == Mode::Auto) mode_ = ::isatty(::fileno(stream_)) ? Mode::Terminal : Mode::Lines;
}

std::string Progress::format_line(const std::string& label, std::int64_t done, std::int64_t total,
                                  double seconds) {
  const double percent = total > 0 ? 100.0 * static_cast<double>(done) / total : 100.0;
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
  std::string eta = "--:--";
  if (rate > 0 && done < total) eta = clock_text(static_cast<double>(total - done) / rate);
  if (done >= total) eta = "0:00";
  char text[160];
  std::snprintf(text, sizeof text, "%3.0f%%  %lld/%lld  %.1f fps  ETA %s", std::floor(percent),
                static_cast<long long>(done), static_cast<long long>(total), rate, eta.c_str());
  return label + "  " + text;
}

std::string Progress::format_bar(const std::string& label, std::int64_t done, std::int64_t total,
                                 double seconds, int width) {
  const double fraction = total > 0 ? std::clamp(static_cast<double>(done) / total, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(fraction * width);
  // The label goes before the bar: "render [###---]  50%  ..."
  std::string text = label;
  text.append(" [").append(filled, '#').append(width - filled, '-').append("]");
  return text.append(format_line(label, done, total, seconds).substr(label.size()));
}

void Progress::update(std::int64_t done, Clock::time_point now) {
  last_done_ = done;
  if (mode_ == Mode::Quiet || finished_) return;
  const double seconds = seconds_between(start_, now);
  if (mode_ == Mode::Terminal) {
    if (now - last_print_ < kRedrawInterval && done < total_) return;
    // \r back to column 0, \033[K clears what a longer previous line left.
    std::fprintf(stream_, "\r%s\033[K", format_bar(label_, done, total_, seconds, 30).c_str());
    std::fflush(stream_);
    last_print_ = now;
    return;
  }
  const int decile = total_ > 0 ? static_cast<int>(10 * done / total_) : 10;
  if (decile <= last_decile_ && now - last_print_ < kLineInterval) return;
  if (done >= total_) return;  // finish() prints the last line
  std::fprintf(stream_, "%s\n", format_line(label_, done, total_, seconds).c_str());
  std::fflush(stream_);
  last_decile_ = std::max(decile, last_decile_);
  last_print_ = now;
}

void Progress::finish(Clock::time_point now) {
  if (mode_ == Mode::Quiet || finished_) return;
  finished_ = true;
  const double seconds = seconds_between(start_, now);
  const double rate = seconds > 0 ? static_cast<double>(last_done_) / seconds : 0.0;
  char text[96];
  std::snprintf(text, sizeof text, "  %lld/%lld in %.1f s, %.1f fps",
                static_cast<long long>(last_done_), static_cast<long long>(total_), seconds, rate);
  const std::string line = label_ + (last_done_ >= total_ ? " done" : " stopped") + text;
  std::fprintf(stream_, mode_ == Mode::Terminal ? "\r%s\033[K\n" : "%s\n", line.c_str());
  std::fflush(stream_);
}

}  // namespace toptrace
