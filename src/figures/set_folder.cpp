#include "figures/set_folder.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>

#include "util/confined_dir.hpp"
#include "util/error.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;

// What is at `name` in the folder `dir` (no link followed): nullopt when nothing.
std::optional<struct stat> entry_at(int dir, const std::string& name) {
  struct stat st {};
  if (::fstatat(dir, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return std::nullopt;
  return st;
}

// A folder made for this run inside `dir`: a name no entry had (mkdir fails on any that exists,
// a file, a folder or a link), so that it and what this run puts in it are this run's alone.
std::string make_staging_folder(int dir, const fs::path& shown) {
  const std::string prefix =
      std::string(SetFolder::kRecordName) + ".tmp-" + std::to_string(::getpid()) + "-";
  for (unsigned n = 0;; ++n) {
    const std::string name = prefix + std::to_string(n);
    if (::mkdirat(dir, name.c_str(), 0777) == 0) return name;
    if (errno != EEXIST || n >= 1000)
      throw InputError(shown.string() + ": cannot write into the output folder (" +
                       std::strerror(errno) + ")");
  }
}

UniqueFd open_folder_at(int dir, const std::string& name) {
  return UniqueFd(::openat(dir, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
}

// Empties a staging folder this run made (every entry in it is this run's) and removes it.
void remove_staging_folder(int dir, const std::string& name) noexcept {
  const int fd = ::openat(dir, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) {
    if (DIR* d = ::fdopendir(fd)) {
      std::vector<std::string> names;
      while (const dirent* e = ::readdir(d))
        if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0)
          names.emplace_back(e->d_name);
      for (const std::string& n : names) ::unlinkat(::dirfd(d), n.c_str(), 0);
      ::closedir(d);  // closes fd
    } else {
      ::close(fd);
    }
  }
  ::unlinkat(dir, name.c_str(), AT_REMOVEDIR);
}

// rename(2) with a flag; where the file system takes no flags (EINVAL), the plain rename that
// keeps the promise as far as it can: NOREPLACE checks first, EXCHANGE replaces.
int rename_with(int from_dir, const std::string& name, int to_dir, unsigned flags) {
  if (::renameat2(from_dir, name.c_str(), to_dir, name.c_str(), flags) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS) return -1;
  if (flags == RENAME_NOREPLACE && entry_at(to_dir, name)) {
    errno = EEXIST;
    return -1;
  }
  return ::renameat(from_dir, name.c_str(), to_dir, name.c_str());
}

std::string joined_paths(const std::vector<std::string>& paths) {
  return fmt::format("{}", fmt::join(paths, ", "));
}

}  // namespace

SetFolder::SetFolder(fs::path out, const std::vector<std::string>& planned,
                     const std::vector<std::string>& subfolders)
    : out_(std::move(out)) {
  // The plan, by folder: each subfolder's in its order, OUT's own (the page last) at the end.
  std::map<std::string, std::vector<std::string>> by_sub;
  std::vector<std::string> subs;
  std::set<std::string> seen;
  for (const std::string& path : planned) {
    if (!seen.insert(path).second)
      throw InputError(fmt::format("{}: two files of the figure set would be {}", out_.string(),
                                   (out_ / path).string()));
    const std::size_t slash = path.find('/');
    const std::string sub = slash == std::string::npos ? "" : path.substr(0, slash);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    if (name.empty() || name.find('/') != std::string::npos)
      throw RuntimeError("figures: " + path + " is not a file of a set's folder");
    if (!by_sub.count(sub) && !sub.empty()) subs.push_back(sub);
    by_sub[sub].push_back(name);
  }
  for (const std::string& sub : subfolders)
    if (!by_sub.count(sub)) subs.push_back(sub);
  subs.push_back("");

  std::error_code ec;
  if (!fs::exists(fs::symlink_status(out_, ec))) {
    for (fs::path p = out_; !p.empty() && !fs::exists(fs::symlink_status(p, ec));
         p = p.parent_path()) {
      made_.push_back(p);
      if (p == p.parent_path()) break;
    }
    fs::create_directories(out_, ec);
  }
  if (ec || !fs::is_directory(out_, ec)) {
    discard();
    throw InputError(out_.string() + ": cannot create the output folder (" +
                     (ec ? ec.message() : std::string("not a folder")) + ")");
  }
  try {
    const UniqueFd out_fd(::open(out_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (out_fd.get() < 0)
      throw InputError(out_.string() + ": cannot open the output folder (" + std::strerror(errno) +
                       ")");
    // What is at each planned path and not the set's own: refused, all of them at once.
    std::vector<std::string> foreign;
    for (const std::string& sub : subs) {
      Part part;
      part.sub = sub;
      part.dir = sub.empty() ? out_ : out_ / sub;
      part.names = by_sub[sub];
      if (sub.empty()) {
        part.fd = UniqueFd(::dup(out_fd.get()));
      } else if (const auto st = entry_at(out_fd.get(), sub)) {
        if (!S_ISDIR(st->st_mode)) {  // a file or a link of the user's where the folder goes
          if (!part.names.empty()) foreign.push_back(part.dir.string());
          continue;
        }
        part.fd = open_folder_at(out_fd.get(), sub);
      } else if (part.names.empty()) {
        continue;  // nothing there, nothing to write
      }
      if (part.fd.get() >= 0) {
        if (const auto st = entry_at(part.fd.get(), kRecordName); st && !S_ISREG(st->st_mode)) {
          foreign.push_back((part.dir / kRecordName).string());
        } else {
          try {
            part.record.emplace(out_, part.dir, kRecordName);
          } catch (const InputError&) {  // a file of the user's under the record's name
            foreign.push_back((part.dir / kRecordName).string());
          }
          for (const std::string& name : part.names)
            if (const auto at = entry_at(part.fd.get(), name))
              if (!part.record || !part.record->holds(name) || !S_ISREG(at->st_mode))
                foreign.push_back((part.dir / name).string());
        }
      }
      parts_.push_back(std::move(part));
    }
    if (!foreign.empty())
      throw InputError(fmt::format(
          "figures: {} holds {} at paths the figure set writes that no figure set recorded "
          "there: {}; nothing was written. A set replaces only the files its record ({}) lists "
          "(a set written by a toptrace that kept no record is not told apart from the user's "
          "files): move {} away, or choose another -o",
          out_.string(), foreign.size() == 1 ? "a file" : "files", joined_paths(foreign),
          (out_ / kRecordName).string(), foreign.size() == 1 ? "it" : "them"));
    // The staging folders: the write probe, before any work.
    for (Part& part : parts_) {
      if (part.names.empty()) continue;
      if (part.fd.get() < 0) {  // the subfolder is the set's to make
        if (::mkdirat(out_fd.get(), part.sub.c_str(), 0777) != 0)
          throw InputError(part.dir.string() + ": cannot create the folder (" +
                           std::strerror(errno) + ")");
        part.made = true;
        part.fd = open_folder_at(out_fd.get(), part.sub);
        if (part.fd.get() < 0)
          throw RuntimeError(part.dir.string() + ": cannot open the folder it made (" +
                             std::strerror(errno) + ")");
        part.record.emplace(out_, part.dir, kRecordName);
      }
      part.stage_name = make_staging_folder(part.fd.get(), part.dir);
      part.stage_fd = open_folder_at(part.fd.get(), part.stage_name);
      if (part.stage_fd.get() < 0)
        throw RuntimeError((part.dir / part.stage_name).string() +
                           ": cannot open the folder it made (" + std::strerror(errno) + ")");
    }
  } catch (...) {
    discard();
    throw;
  }
}

SetFolder::~SetFolder() {
  if (!committed_) discard();
}

void SetFolder::discard() noexcept {
  for (auto part = parts_.rbegin(); part != parts_.rend(); ++part) {
    if (part->fd.get() < 0) continue;
    if (!part->stage_name.empty()) remove_staging_folder(part->fd.get(), part->stage_name);
    part->stage_name.clear();
    if (part->made) {
      part->fd = UniqueFd();
      std::error_code ec;
      fs::remove(part->dir, ec);  // an empty folder this run made (a folder with files stays)
    }
  }
  for (const fs::path& dir : made_) {
    std::error_code ec;
    if (!fs::is_directory(fs::symlink_status(dir, ec)) || !fs::is_empty(dir, ec)) break;
    fs::remove(dir, ec);
  }
}

fs::path SetFolder::stage(const std::string& sub) const {
  for (const Part& part : parts_)
    if (part.sub == sub) return part.dir / part.stage_name;
  throw RuntimeError("figures: the set planned no file in " + (out_ / sub).string());
}

void SetFolder::rollback(const std::vector<std::pair<Part*, std::string>>& moved,
                         const std::vector<bool>& exchanged) noexcept {
  for (std::size_t i = moved.size(); i-- > 0;) {
    const auto& [part, name] = moved[i];
    if (exchanged[i])
      ::renameat2(part->stage_fd.get(), name.c_str(), part->fd.get(), name.c_str(),
                  RENAME_EXCHANGE);
    else
      ::renameat2(part->fd.get(), name.c_str(), part->stage_fd.get(), name.c_str(),
                  RENAME_NOREPLACE);
  }
}

void SetFolder::commit(const std::vector<std::string>& written) {
  std::vector<std::string> planned;
  for (const Part& part : parts_)
    for (const std::string& name : part.names)
      planned.push_back(part.sub.empty() ? name : part.sub + "/" + name);
  if (std::multiset<std::string>(written.begin(), written.end()) !=
      std::multiset<std::string>(planned.begin(), planned.end()))
    throw RuntimeError(fmt::format("figures: the set wrote {}, but planned {}",
                                   joined_paths(written), joined_paths(planned)));
  // A file of the user's made at a planned path since the start is not replaced either.
  std::vector<std::string> foreign;
  for (const Part& part : parts_) {
    for (const std::string& name : part.names) {
      const auto staged = entry_at(part.stage_fd.get(), name);
      if (!staged || !S_ISREG(staged->st_mode))
        throw RuntimeError(fmt::format("figures: {} was not written", (part.dir / name).string()));
      if (const auto st = entry_at(part.fd.get(), name))
        if (!part.record->holds(name) || !S_ISREG(st->st_mode))
          foreign.push_back((part.dir / name).string());
    }
  }
  if (!foreign.empty())
    throw InputError(fmt::format(
        "figures: {} appeared while the set was drawn, at the set's paths, and is not replaced",
        joined_paths(foreign)));
  // The record first: staged too, it goes into place before the files it adds, listing what
  // this run may put in place before it does (a run stopped by SIGKILL leaves them recorded).
  std::vector<std::set<std::string>> before;
  for (Part& part : parts_) {
    before.push_back(part.record->names());
    for (const std::string& name : part.names) part.record->add(name);
    if (part.names.empty()) continue;
    const fs::path stage = part.dir / part.stage_name;
    FileRecord staged(stage, stage, kRecordName);
    for (const std::string& name : part.record->names()) staged.add(name);
    staged.save();
  }
  // Every file into place: a file of the earlier set (and the record) is exchanged with the new
  // one (the old one is then in the staging folder), a new name moved where nothing is. A move
  // that fails puts back every one before it.
  std::vector<std::pair<Part*, std::string>> moved;
  std::vector<bool> exchanged;
  for (Part& part : parts_) {
    if (part.names.empty()) continue;
    std::vector<std::string> names = {kRecordName};
    names.insert(names.end(), part.names.begin(), part.names.end());
    for (const std::string& name : names) {
      const bool replace = entry_at(part.fd.get(), name).has_value();
      if (rename_with(part.stage_fd.get(), name, part.fd.get(),
                      replace ? RENAME_EXCHANGE : RENAME_NOREPLACE) != 0) {
        const int error = errno;
        rollback(moved, exchanged);
        for (std::size_t p = 0; p < parts_.size(); ++p)
          for (const std::string& added : parts_[p].names)
            if (!before[p].count(added)) parts_[p].record->forget(added);
        throw RuntimeError(
            fmt::format("figures: cannot move {} into place ({}); every file moved was put back",
                        (part.dir / name).string(), std::strerror(error)));
      }
      moved.emplace_back(&part, name);
      exchanged.push_back(replace);
    }
  }
  committed_ = true;
  // The set is in place; the staging folders (holding the replaced files) go.
  for (auto part = parts_.rbegin(); part != parts_.rend(); ++part) {
    if (!part->stage_name.empty()) remove_staging_folder(part->fd.get(), part->stage_name);
    part->stage_name.clear();
  }
  // The earlier set's files that this one does not write: the record stops listing them, then
  // they go. Where the record cannot be written now, they stay, listed (a later set removes
  // them): the set is whole either way, and a record never lists less than is the set's.
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    Part& part = parts_[p];
    const std::set<std::string> mine(part.names.begin(), part.names.end());
    std::vector<std::string> stale;
    for (const std::string& name : before[p])
      if (!mine.count(name)) stale.push_back(name);
    if (stale.empty()) continue;
    for (const std::string& name : stale) part.record->forget(name);
    const fs::path sub = part.sub;
    try {
      if (part.record->names().empty() && !part.sub.empty())
        remove_confined_file(out_, sub / kRecordName);
      else
        part.record->save();
    } catch (const std::exception&) {
      continue;
    }
    for (const std::string& name : stale) remove_confined_file(out_, sub / name);
    if (part.record->names().empty() && !part.sub.empty()) {
      part.fd = UniqueFd();
      std::error_code ec;
      if (fs::is_empty(part.dir, ec)) fs::remove(part.dir, ec);
    }
  }
}

}  // namespace toptrace::figures
