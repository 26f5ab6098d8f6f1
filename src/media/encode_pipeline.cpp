#include "media/encode_pipeline.hpp"

#include <utility>

#include "util/error.hpp"

namespace toptrace::media {

AsyncSink::AsyncSink(std::unique_ptr<FrameSink> inner, std::size_t queue_bytes)
    : inner_(std::move(inner)), queue_bytes_(queue_bytes) {
  worker_ = std::jthread([this] { run(); });
}

AsyncSink::~AsyncSink() {
  abort();
}

void AsyncSink::run() {
  for (;;) {
    Image frame;
    {
      std::unique_lock lock(mutex_);
      if (queue_.empty()) {
        waiting_ = true;  // a producer may hand a frame over even with no room in the queue
        not_full_.notify_one();
        not_empty_.wait(lock, [this] { return !queue_.empty() || closed_ || dropping_; });
        waiting_ = false;
      }
      if (dropping_ || queue_.empty()) return;  // aborted, or closed and drained
      frame = std::move(queue_.front());
      queue_.pop_front();
      queued_bytes_ -= frame.rgba.size();
    }
    not_full_.notify_one();
    try {
      inner_->write_borrowed(frame);
      written_.fetch_add(1, std::memory_order_relaxed);
      std::lock_guard lock(mutex_);
      if (spent_.empty()) spent_.push_back(std::move(frame));
    } catch (...) {
      inner_->abort();
      {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        queue_.clear();
        queued_bytes_ = 0;
      }
      not_full_.notify_all();
      return;
    }
  }
}

void AsyncSink::rethrow_if_failed() {
  // Called with the producer's view; error_ is only set, never cleared.
  std::exception_ptr error;
  {
    std::lock_guard lock(mutex_);
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

void AsyncSink::write(Image frame) {
  std::unique_lock lock(mutex_);
  if (done_ || closed_) throw RuntimeError("frame sink is already finished or aborted");
  not_full_.wait(lock, [&] { return has_room(frame) || error_; });
  if (error_) std::rethrow_exception(error_);
  queued_bytes_ += frame.rgba.size();
  queue_.push_back(std::move(frame));
  lock.unlock();
  not_empty_.notify_one();
}

bool AsyncSink::has_room(const Image& frame) const {
  return queued_bytes_ + frame.rgba.size() <= queue_bytes_ || (queue_.empty() && waiting_);
}

Image AsyncSink::take_spent_frame() {
  std::lock_guard lock(mutex_);
  if (spent_.empty()) return {};
  Image image = std::move(spent_.back());
  spent_.pop_back();
  return image;
}

void AsyncSink::stop_worker(bool drop_queue) noexcept {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
    if (drop_queue) {
      dropping_ = true;
      queue_.clear();
      queued_bytes_ = 0;
    }
  }
  not_empty_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void AsyncSink::finish() {
  {
    std::lock_guard lock(mutex_);
    if (done_) throw RuntimeError("frame sink is already finished or aborted");
  }
  stop_worker(false);
  rethrow_if_failed();
  done_ = true;
  inner_->finish();
}

void AsyncSink::abort() noexcept {
  stop_worker(true);
  if (!done_) inner_->abort();
  done_ = true;
}

std::int64_t AsyncSink::frames_written() const {
  return written_.load(std::memory_order_relaxed);
}

std::string AsyncSink::summary() const {
  return inner_->summary();
}

}  // namespace toptrace::media
