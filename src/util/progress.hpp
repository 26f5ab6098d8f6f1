#pragma once
// Progress of a long job on stderr: on a terminal a bar redrawn in place
//   render [##########----------]  50%  300/600  61.2 fps  ETA 0:05
// elsewhere (logs, CI) a plain line every 10 % or 5 s, and nothing at all when quiet.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace toptrace {

class Progress {
 public:
  enum class Mode { Auto, Terminal, Lines, Quiet };
  using Clock = std::chrono::steady_clock;

  // `total` units of work (frames), `label` starts every line. Auto picks Terminal when
  // `stream` is a terminal (isatty), else Lines.
  Progress(std::int64_t total, std::string label, Mode mode = Mode::Auto,
           std::FILE* stream = stderr);
  Progress(std::int64_t total, std::string label, bool quiet)
      : Progress(total, std::move(label), quiet ? Mode::Quiet : Mode::Auto) {}

  // `done` units are complete. Cheap to call per frame: prints only when due.
  void update(std::int64_t done) { update(done, Clock::now()); }
  void update(std::int64_t done, Clock::time_point now);  // explicit clock, for tests
  // Prints the final state and ends the line: "render done  600/600 in 9.8 s, 61.2 fps", or
  // "render stopped  120/600 ..." when the last update() was short of the total.
  void finish() { finish(Clock::now()); }
  void finish(Clock::time_point now);

  Mode mode() const { return mode_; }

  // The text of one report, without line control: "render  50%  300/600  61.2 fps  ETA 0:05".
  static std::string format_line(const std::string& label, std::int64_t done, std::int64_t total,
                                 double seconds);
  // The terminal form with a bar of `width` cells.
  static std::string format_bar(const std::string& label, std::int64_t done, std::int64_t total,
                                double seconds, int width);

 private:
  std::int64_t total_;
  std::string label_;
  Mode mode_;
  std::FILE* stream_;
  Clock::time_point start_;
  Clock::time_point last_print_;
  std::int64_t last_done_ = 0;
  int last_decile_ = 0;  // Lines: the 10 % step last printed
  bool finished_ = false;
};

}  // namespace toptrace
