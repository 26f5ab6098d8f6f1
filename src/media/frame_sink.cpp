#include "media/frame_sink.hpp"

#include <cstdio>

#include "util/error.hpp"

namespace toptrace::media {

Mp4Sink::Mp4Sink(const std::filesystem::path& path, const Mp4Options& options)
    : writer_(path, options), fps_(options.fps) {}

void Mp4Sink::write(Image frame) {
  writer_.write(frame);
  spare_ = std::move(frame);
}
void Mp4Sink::write_borrowed(const Image& frame) {
  writer_.write(frame);
}
void Mp4Sink::finish() {
  writer_.finish();
}
void Mp4Sink::abort() noexcept {
  writer_.abort();
}
std::int64_t Mp4Sink::frames_written() const {
  return writer_.frames_written();
}

std::string Mp4Sink::summary() const {
  const double seconds = static_cast<double>(writer_.frames_written()) * fps_.den / fps_.num;
  char text[96];
  std::snprintf(text, sizeof text, " (%lld frames, %.3f s at %d/%d fps)",
                static_cast<long long>(writer_.frames_written()), seconds, fps_.num, fps_.den);
  return writer_.path().string() + text;
}

TeeSink::TeeSink(std::vector<std::unique_ptr<FrameSink>> sinks) : sinks_(std::move(sinks)) {}

void TeeSink::write(Image frame) {
  for (std::size_t i = 0; i + 1 < sinks_.size(); ++i) sinks_[i]->write_borrowed(frame);
  if (!sinks_.empty()) sinks_.back()->write(std::move(frame));
}

void TeeSink::write_borrowed(const Image& frame) {
  for (auto& sink : sinks_) sink->write_borrowed(frame);
}

Image TeeSink::take_spent_frame() {
  return sinks_.empty() ? Image() : sinks_.back()->take_spent_frame();
}

void TeeSink::finish() {
  try {
    for (auto& sink : sinks_) sink->finish();
  } catch (...) {
    abort();  // a finished MP4 stays; the ones not yet finished leave nothing behind
    throw;
  }
}

void TeeSink::abort() noexcept {
  for (auto& sink : sinks_) sink->abort();
}

std::int64_t TeeSink::frames_written() const {
  return sinks_.empty() ? 0 : sinks_.front()->frames_written();
}

std::string TeeSink::summary() const {
  std::string text;
  for (const auto& sink : sinks_) text += (text.empty() ? "" : "; ") + sink->summary();
  return text;
}

}  // namespace toptrace::media
