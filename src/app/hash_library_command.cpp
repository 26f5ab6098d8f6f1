#include "app/hash_library_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <ostream>
#include <set>

#include "app/exit_codes.hpp"
#include "media/hash_folders.hpp"
#include "media/hash_library.hpp"
#include "media/mp4_writer.hpp"
#include "render/gl_info.hpp"
#include "toptrace/version.hpp"
#include "util/error.hpp"

namespace toptrace::app {
namespace {

std::vector<std::filesystem::path> folders(const HashOptions& options) {
  return {options.images.begin(), options.images.end()};
}

// "N files could not be read: A: why; B: why": the InputError of --record and --check.
std::string unreadable_message(const std::vector<std::string>& errors) {
  std::string text =
      fmt::format("{} {} could not be read", errors.size(), errors.size() == 1 ? "file" : "files");
  for (std::size_t i = 0; i < errors.size(); ++i) text += (i ? "; " : ": ") + errors[i];
  return text;
}

std::string line_of(const media::CheckedEntry& e) {
  const std::string kind =
      e.check ? fmt::format(" ({} check)", media::check_kind_name(e.check->best.kind)) : "";
  return fmt::format("{:<10} {}{}: {}\n", media::status_name(e.status), e.id, kind, e.message);
}

}  // namespace

media::Environment current_environment() {
  if (const auto gl = render::probe_gl(options::Backend::OSMesa))
    return media::environment_from_gl(kVersion, gl->backend, gl->renderer, gl->version);
  return media::environment_without_gl(kVersion);
}

int run_hash_record(const HashOptions& options, std::ostream& out) {
  media::silence_libav_log();  // a corrupt video is reported by name below
  const std::filesystem::path library = options.record;
  require_input(!std::filesystem::is_directory(library),
                "--record: " + library.string() + " is a folder, expected a library file");
  media::RecordOptions record;
  record.environment = current_environment();
  record.append = options.append;
  const media::RecordResult r = media::record_library(library, folders(options), record);
  if (!r.unreadable.empty()) {
    std::vector<std::string> errors;
    for (const auto& u : r.unreadable) errors.push_back(u.error);
    throw InputError(unreadable_message(errors) + "; nothing was written to " + library.string());
  }
  out << fmt::format("{}: {} entries", library.string(), r.entries);
  if (options.append) {
    out << fmt::format(
        " ({} new, {} with another baseline, {} unchanged, {} kept though not found)",
        r.new_entries, r.new_baselines, r.unchanged, r.kept);
  }
  out << fmt::format("; thumbnails in {}/\nenvironment: {}\n",
                     media::thumbs_folder(library).string(), media::describe(record.environment));
  return kExitSuccess;
}

int run_hash_check(const HashOptions& options, std::ostream& out) {
  media::silence_libav_log();  // a corrupt video is reported by name below
  const std::filesystem::path library_file = options.check;
  require_input(options.report.empty() || !std::filesystem::exists(options.report) ||
                    std::filesystem::is_directory(options.report),
                "--report: " + options.report + " is a file, expected a folder");
  const media::HashLibrary library = media::read_hash_library(library_file);
  media::CheckOptions check;
  check.mode = options.exact ? media::CheckMode::Exact : media::CheckMode::Perceptual;
  check.tolerance.thumbnail_threshold = options.threshold;
  if (options.exact) check.environment = current_environment();
  check.report = options.report;
  const media::FolderCheck result =
      media::check_folders(library_file, library, folders(options), check);

  std::vector<std::string> unreadable;
  std::size_t exact = 0;
  for (const media::CheckedEntry& e : result.entries) {
    if (e.status == media::EntryStatus::Unreadable) unreadable.push_back(e.message);
    if (e.status == media::EntryStatus::Match && e.check->best.kind == media::CheckKind::Exact)
      ++exact;
    if (e.status != media::EntryStatus::Match) out << line_of(e);
  }
  const std::size_t matches = result.count(media::EntryStatus::Match);
  out << fmt::format(
      "{}: {} entries: {} match ({} exact, {} perceptual), {} differ, {} missing, {} new, {} "
      "unreadable\n",
      library_file.string(), result.entries.size(), matches, exact, matches - exact,
      result.count(media::EntryStatus::Differs), result.count(media::EntryStatus::Missing),
      result.count(media::EntryStatus::New), unreadable.size());
  if (options.exact) {
    std::set<int> elsewhere;
    for (std::size_t i = 0; i < library.environments.size(); ++i)
      if (!media::exact_applies(library.environments[i], check.environment))
        elsewhere.insert(static_cast<int>(i));
    if (!elsewhere.empty()) {
      out << "environment: " << media::describe(check.environment)
          << "; baselines recorded elsewhere were checked perceptually:";
      for (const int i : elsewhere)
        out << (i == *elsewhere.begin() ? " " : "; ")
            << media::describe(library.environments[static_cast<std::size_t>(i)]);
      out << "\n";
    }
  }
  if (!options.report.empty())
    out << "report: " << (std::filesystem::path(options.report) / "index.html").string() << "\n";
  if (!unreadable.empty()) throw InputError(unreadable_message(unreadable));
  return result.exit_code();
}

}  // namespace toptrace::app
