// PngSequenceSink: frames encoded on worker threads, files written strictly in order.
//
// A frame k goes through: `pending` (accepted, not yet taken) → a worker encodes it →
// `encoded` (waiting for frames < k) → written by whichever worker holds the writer turn, which
// writes every frame that is next in order, so files appear as 0, 1, 2, ... and the folder never
// has a gap. Only one thread writes at a time; encoding runs on all of them.
#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "media/frame_sink.hpp"
#include "media/png.hpp"
#include "util/error.hpp"
#include "util/file_record.hpp"

namespace toptrace::media {

struct PngSequenceSink::Impl {
  std::filesystem::path folder;
  std::filesystem::path root;  // confined to it, when not empty
  FileRecord record;           // the frames an earlier sequence wrote here
  std::size_t queue_bytes;
  std::size_t threads;

  mutable std::mutex mutex;
  std::condition_variable work;   // workers: a frame to encode, or stop
  std::condition_variable moved;  // producer: a frame was written, or an error
  std::deque<std::pair<std::int64_t, Image>> pending;
  std::map<std::int64_t, std::vector<std::uint8_t>> encoded;
  std::vector<Image> spent;   // encoded frames' buffers, for take_spent_frame()
  std::int64_t accepted = 0;  // frames write() took
  std::int64_t written = 0;   // frames 0 .. written-1 are in place
  bool writing = false;       // a worker holds the writer turn
  bool closing = false;       // finish(): no more frames; workers leave when idle
  bool dropping = false;      // abort() or an error: write nothing more
  bool done = false;          // finished or aborted
  std::exception_ptr error;
  std::vector<std::jthread> workers;  // last: joined before the members above go

  Impl(std::filesystem::path dir, const PngSequenceOptions& o, std::filesystem::path confined_to)
      : folder(std::move(dir)),
        root(std::move(confined_to)),
        record(root, folder),
        queue_bytes(o.queue_bytes),
        threads(o.threads > 0 ? static_cast<std::size_t>(o.threads)
                              : std::max(1u, std::thread::hardware_concurrency())) {}

  // Frames that may be accepted and not yet written: the byte budget, at least one per thread.
  std::int64_t window(const Image& frame) const {
    const std::size_t bytes = std::max<std::size_t>(frame.rgba.size(), 1);
    return static_cast<std::int64_t>(std::max(threads, queue_bytes / bytes));
  }

  void fail(std::exception_ptr e) {  // with the lock held
    if (!error) error = std::move(e);
    dropping = true;
    pending.clear();
    encoded.clear();
    moved.notify_all();
    work.notify_all();
  }

  void run() {
    std::optional<PngEncoder> encoder;
    try {
      encoder.emplace();
    } catch (...) {
      std::lock_guard lock(mutex);
      fail(std::current_exception());
      return;
    }
    std::unique_lock lock(mutex);
    for (;;) {
      work.wait(lock, [this] { return !pending.empty() || closing || dropping; });
      if (dropping || pending.empty()) return;
      auto [index, frame] = std::move(pending.front());
      pending.pop_front();
      lock.unlock();
      std::vector<std::uint8_t> png;
      std::exception_ptr failed;
      try {
        png = encoder->encode(frame);
      } catch (...) {
        failed = std::current_exception();
      }
      lock.lock();
      if (failed) {
        fail(failed);
        return;
      }
      if (dropping) return;
      if (spent.size() < threads) spent.push_back(std::move(frame));
      encoded.emplace(index, std::move(png));
      if (!writing) write_in_order(lock);
    }
  }

  // After a write error: every frame already written is a complete PNG (each went through a
  // temporary and a rename), so they stay, and the message says which.
  std::string kept() const {
    const std::string where = " in " + folder.string();
    if (written == 0) return "no frames were written" + where;
    return "kept the " + std::to_string(written) + " complete frames " + frame_name(0) + " .. " +
           frame_name(written - 1) + where;
  }

  // Writes every encoded frame that is next in order. Called with the lock held; releases it
  // while a file is written.
  void write_in_order(std::unique_lock<std::mutex>& lock) {
    writing = true;
    while (!dropping && !encoded.empty() && encoded.begin()->first == written) {
      auto node = encoded.extract(encoded.begin());
      lock.unlock();
      std::exception_ptr failed;
      try {
        write_png_bytes(folder / frame_name(node.key()), node.mapped(), root);
      } catch (const RuntimeError& e) {
        failed = std::make_exception_ptr(RuntimeError(std::string(e.what()) + "; " + kept()));
      } catch (const InputError& e) {  // a folder or a link where the frame goes
        failed = std::make_exception_ptr(InputError(std::string(e.what()) + "; " + kept()));
      } catch (...) {
        failed = std::current_exception();
      }
      lock.lock();
      if (failed) {
        fail(failed);
        break;
      }
      ++written;
      moved.notify_all();
    }
    writing = false;
  }

  // The frames an earlier sequence left beyond this one's (their record says so) go, and the
  // record lists this sequence's: a rerun that writes fewer frames leaves none of the old ones.
  void settle_record() {
    bool changed = false;
    for (const std::string& name : std::set<std::string>(record.names())) {
      long long k = -1;
      char end = 0;
      if (std::sscanf(name.c_str(), "frame_%lld.pn%c", &k, &end) == 2 && end == 'g' &&
          name == frame_name(k) && k >= written) {
        record.remove(name);
        changed = true;
      }
    }
    for (std::int64_t k = 0; k < written; ++k) {
      const std::string name = frame_name(k);
      if (!record.holds(name)) {
        record.add(name);
        changed = true;
      }
    }
    if (changed) record.save();
  }

  void stop(bool drop) noexcept {
    {
      std::lock_guard lock(mutex);
      closing = true;
      if (drop) {
        dropping = true;
        pending.clear();
        encoded.clear();
      }
    }
    work.notify_all();
    for (auto& worker : workers)
      if (worker.joinable()) worker.join();
  }
};

PngSequenceSink::PngSequenceSink(std::filesystem::path folder, PngSequenceOptions options,
                                 std::filesystem::path confined_to)
    : impl_(std::make_unique<Impl>(std::move(folder), options, std::move(confined_to))) {
  const std::filesystem::path& dir = impl_->folder;
  // Confined: the folders are made with the first frame, without following a link inside the
  // root (AtomicFile). As written: the folder is made now, in a folder that exists.
  if (impl_->root.empty()) {
    const auto parent = dir.parent_path();
    require_input(
        parent.empty() || std::filesystem::is_directory(parent),
        dir.string() + ": cannot write PNG frames: folder " + parent.string() + " does not exist");
    std::error_code ec;
    std::filesystem::create_directory(dir, ec);
    require_input(!ec && std::filesystem::is_directory(dir),
                  dir.string() + ": cannot create the PNG frame folder" +
                      (ec ? ": " + ec.message() : std::string(" (a file of that name exists)")));
  }
  for (std::size_t i = 0; i < impl_->threads; ++i)
    impl_->workers.emplace_back([impl = impl_.get()] { impl->run(); });
}

PngSequenceSink::~PngSequenceSink() {
  abort();
}

std::string PngSequenceSink::frame_name(std::int64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05lld.png", static_cast<long long>(index));
  return name;
}

void PngSequenceSink::write(Image frame) {
  Impl& m = *impl_;
  std::unique_lock lock(m.mutex);
  if (m.done || m.closing) throw RuntimeError("PNG sequence is already finished or aborted");
  const std::int64_t window = m.window(frame);
  m.moved.wait(lock, [&] { return m.accepted - m.written < window || m.error; });
  if (m.error) std::rethrow_exception(m.error);
  m.pending.emplace_back(m.accepted++, std::move(frame));
  lock.unlock();
  m.work.notify_one();
}

void PngSequenceSink::write_borrowed(const Image& frame) {
  Image copy = take_spent_frame();
  copy.width = frame.width;
  copy.height = frame.height;
  copy.rgba.assign(frame.rgba.begin(), frame.rgba.end());  // reuses the spent buffer's memory
  write(std::move(copy));
}

Image PngSequenceSink::take_spent_frame() {
  std::lock_guard lock(impl_->mutex);
  if (impl_->spent.empty()) return {};
  Image image = std::move(impl_->spent.back());
  impl_->spent.pop_back();
  return image;
}

void PngSequenceSink::finish() {
  Impl& m = *impl_;
  {
    std::lock_guard lock(m.mutex);
    if (m.done) throw RuntimeError("PNG sequence is already finished or aborted");
  }
  m.stop(false);  // the workers encode and write what is pending, then leave
  std::lock_guard lock(m.mutex);
  m.done = true;
  if (m.error) {
    try {
      m.settle_record();
    } catch (...) {  // the write error says more
    }
    std::rethrow_exception(m.error);
  }
  if (m.written != m.accepted)  // a worker left early without recording why: ours to fix
    throw RuntimeError(m.folder.string() + ": " + std::to_string(m.accepted - m.written) +
                       " PNG frames were not written");
  m.settle_record();
}

void PngSequenceSink::abort() noexcept {
  impl_->stop(true);
  std::lock_guard lock(impl_->mutex);
  if (!impl_->done) {
    try {
      impl_->settle_record();
    } catch (...) {  // abort() never throws; the next sequence here settles it
    }
  }
  impl_->done = true;
}

std::int64_t PngSequenceSink::frames_written() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->written;
}

std::string PngSequenceSink::summary() const {
  const std::int64_t frames = frames_written();
  const std::string& folder = impl_->folder.string();
  if (frames == 0) return folder + " (no frames)";
  return folder + " (" + std::to_string(frames) + " frames, " + frame_name(0) + " .. " +
         frame_name(frames - 1) + ")";
}

std::uint64_t png_sequence_memory_bytes(int width, int height, const PngSequenceOptions& options,
                                        int cores) {
  const double workers = options.threads > 0 ? options.threads : std::max(cores, 1);
  const double frame = 4.0 * width * height;  // RGBA
  const double queue = std::max(static_cast<double>(options.queue_bytes), workers * frame);
  // Each worker's filtered rows and compressed bytes (~5 bytes a pixel measured; 8 counted),
  // the spent frames kept for reuse (one a worker), 15 MB of threads and state.
  return static_cast<std::uint64_t>(queue + workers * 3 * frame + 15e6);
}

}  // namespace toptrace::media
