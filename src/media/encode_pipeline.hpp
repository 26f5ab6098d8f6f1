#pragma once
// Render and encode overlap: frames go through a bounded queue to a sink running on its own
// thread. The one consumer takes frames strictly in push order, so the output does not
// depend on how the threads interleave (the MP4 is byte-identical to a direct encode).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "media/frame_sink.hpp"

namespace toptrace::media {

class AsyncSink final : public FrameSink {
 public:
  // Frames wait in the queue up to `queue_bytes` of RGBA: at 720p (3.7 MB a frame) 2 frames.
  // A frame larger than that (1080p: 8.3 MB, 4K: 33 MB) is handed over when the encoder thread
  // is idle, so the renderer draws frame k + 1 while the encoder takes frame k, with no third
  // frame waiting between them: that is all the overlap needs, and a queue only absorbs jitter.
  explicit AsyncSink(std::unique_ptr<FrameSink> inner,
                     std::size_t queue_bytes = std::size_t{8} << 20);
  ~AsyncSink() override;  // without finish(): abort()
  AsyncSink(const AsyncSink&) = delete;
  AsyncSink& operator=(const AsyncSink&) = delete;

  // Blocks while the queue is full. Rethrows an error the encoder thread hit earlier.
  void write(Image frame) override;
  // Frames the inner sink has finished with (it borrows each frame), for the caller to reuse.
  Image take_spent_frame() override;
  // Waits until every queued frame is written, then finishes the inner sink. Rethrows an
  // encoder-thread error (the inner sink is then already aborted).
  void finish() override;
  // Drops queued frames, stops the thread, aborts the inner sink.
  void abort() noexcept override;
  // Frames the inner sink has taken so far (not those still queued).
  std::int64_t frames_written() const override;
  std::string summary() const override;

 private:
  void run();
  void stop_worker(bool drop_queue) noexcept;
  void rethrow_if_failed();

  bool has_room(const Image& frame) const;  // with mutex_ held

  std::unique_ptr<FrameSink> inner_;
  std::size_t queue_bytes_;
  std::size_t queued_bytes_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable not_empty_;
  std::condition_variable not_full_;
  std::deque<Image> queue_;
  std::vector<Image> spent_;  // a written frame's buffer, at most one
  bool waiting_ = false;      // the encoder thread waits for a frame
  bool closed_ = false;       // no more frames will be pushed
  bool dropping_ = false;     // abort: stop without writing the rest
  bool done_ = false;         // finished or aborted
  std::exception_ptr error_;
  std::atomic<std::int64_t> written_{0};
  std::jthread worker_;  // last member: started after, and joined before, everything above
};

}  // namespace toptrace::media
