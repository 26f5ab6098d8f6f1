#include "media/frame_sink.hpp"

#include <cstdio>
#include <system_error>

#include "media/png.hpp"
#include "util/error.hpp"

namespace toptrace::media {

Mp4Sink::Mp4Sink(const std::filesystem::path& path, const Mp4Options& options)
    : writer_(path, options), fps_(options.fps) {}

void Mp4Sink::write(Image frame) {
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

PngSequenceSink::PngSequenceSink(std::filesystem::path folder) : folder_(std::move(folder)) {
  const auto parent = folder_.parent_path();
  require_input(parent.empty() || std::filesystem::is_directory(parent),
                folder_.string() + ": cannot write PNG frames: folder " + parent.string() +
                    " does not exist");
  std::error_code ec;
  std::filesystem::create_directory(folder_, ec);
  require_input(!ec && std::filesystem::is_directory(folder_),
                folder_.string() + ": cannot create the PNG frame folder" +
                    (ec ? ": " + ec.message() : std::string(" (a file of that name exists)")));
}

std::string PngSequenceSink::frame_name(std::int64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05lld.png", static_cast<long long>(index));
  return name;
}

void PngSequenceSink::write(Image frame) {
  try {
    write_png(folder_ / frame_name(frames_), frame);
  } catch (const RuntimeError& e) {
    // Every frame already written is a complete PNG (each went through a temporary and a
    // rename): they stay, and the message says so.
    throw RuntimeError(std::string(e.what()) + "; " +
                       (frames_ == 0 ? std::string("no frames were written")
                                     : "kept the " + std::to_string(frames_) + " complete frames " +
                                           frame_name(0) + " .. " + frame_name(frames_ - 1)) +
                       " in " + folder_.string());
  }
  ++frames_;
}

std::string PngSequenceSink::summary() const {
  if (frames_ == 0) return folder_.string() + " (no frames)";
  return folder_.string() + " (" + std::to_string(frames_) + " frames, " + frame_name(0) + " .. " +
         frame_name(frames_ - 1) + ")";
}

TeeSink::TeeSink(std::vector<std::unique_ptr<FrameSink>> sinks) : sinks_(std::move(sinks)) {}

void TeeSink::write(Image frame) {
  for (std::size_t i = 0; i + 1 < sinks_.size(); ++i) sinks_[i]->write(frame);
  if (!sinks_.empty()) sinks_.back()->write(std::move(frame));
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
