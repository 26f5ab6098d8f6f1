#include "util/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <string>
#include <system_error>

#include "util/error.hpp"

namespace toptrace {
namespace {
std::filesystem::path temp_name_for(const std::filesystem::path& final_path) {
  // A per-process counter keeps names unique across threads; the pid across processes.
  static std::atomic<unsigned> counter{0};
  std::string name = final_path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                     std::to_string(counter++);
  return final_path.parent_path() / name;
}
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path)
    : final_(std::move(final_path)), temp_(temp_name_for(final_)) {}

AtomicFile::~AtomicFile() {
  if (!done_) discard();
}

void AtomicFile::commit() {
  std::error_code ec;
  std::filesystem::rename(temp_, final_, ec);
  if (ec) {
    discard();
    throw RuntimeError("cannot move " + temp_.string() + " to " + final_.string() + ": " +
                       ec.message());
  }
  done_ = true;
}

void AtomicFile::discard() noexcept {
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  done_ = true;
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write,
                           const std::string& where) {
  const std::string prefix = where.empty() ? "" : where + ": ";
  AtomicFile file(path);
  std::ofstream out(file.temp_path(), std::ios::binary);
  if (!out)
    throw InputError(prefix + "cannot create " + path.string() +
                     " (does its folder exist and is it writable?)");
  write(out);
  out.close();
  if (!out) throw RuntimeError(prefix + "cannot write " + path.string());
  file.commit();
}

}  // namespace toptrace
