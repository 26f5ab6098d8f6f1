#include "app/hash_library_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <ostream>
#include <set>

#include "app/exit_codes.hpp"
#include "media/mp4_writer.hpp"
#include "regression/folder_check.hpp"
#include "regression/gl_environment.hpp"
#include "regression/hash_library.hpp"
#include "regression/library_record.hpp"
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

std::string line_of(const regression::CheckedEntry& e) {
  const std::string kind =
      e.check ? fmt::format(" ({} check)", regression::check_kind_name(e.check->best.kind)) : "";
  return fmt::format("{:<10} {}{}: {}\n", regression::status_name(e.status), e.id, kind, e.message);
}

}  // namespace

int run_hash_record(const HashOptions& options, std::ostream& out) {
  media::silence_libav_log();  // a corrupt video is reported by name below
  const std::filesystem::path library = options.record;
  require_input(!std::filesystem::is_directory(library),
                "--record: " + library.string() + " is a folder, expected a library file");
  regression::RecordOptions record;
  record.environment = regression::current_environment();
  record.append = options.append;
  const regression::RecordResult r = regression::record_library(library, folders(options), record);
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
                     regression::thumbs_folder(library).string(),
                     regression::describe(record.environment));
  return kExitSuccess;
}

int run_hash_check(const HashOptions& options, std::ostream& out) {
  media::silence_libav_log();  // a corrupt video is reported by name below
  const std::filesystem::path library_file = options.check;
  require_input(options.report.empty() || !std::filesystem::exists(options.report) ||
                    std::filesystem::is_directory(options.report),
                "--report: " + options.report + " is a file, expected a folder");
  const regression::HashLibrary library = regression::read_hash_library(library_file);
  regression::CheckOptions check;
  check.mode = options.exact ? regression::CheckMode::Exact : regression::CheckMode::Perceptual;
  check.tolerance.thumbnail_threshold = options.threshold;
  if (options.exact) check.environment = regression::current_environment();
  check.report = options.report;
  const regression::FolderCheck result =
      regression::check_folders(library_file, library, folders(options), check);

  std::vector<std::string> unreadable;
  std::size_t exact = 0;
  for (const regression::CheckedEntry& e : result.entries) {
    if (e.status == regression::EntryStatus::Unreadable) unreadable.push_back(e.message);
    if (e.status == regression::EntryStatus::Match &&
        e.check->best.kind == regression::CheckKind::Exact)
      ++exact;
    if (e.status != regression::EntryStatus::Match) out << line_of(e);
  }
  const std::size_t matches = result.count(regression::EntryStatus::Match);
  out << fmt::format(
      "{}: {} entries: {} match ({} exact, {} perceptual), {} differ, {} missing, {} new, {} "
      "unreadable\n",
      library_file.string(), result.entries.size(), matches, exact, matches - exact,
      result.count(regression::EntryStatus::Differs),
      result.count(regression::EntryStatus::Missing), result.count(regression::EntryStatus::New),
      unreadable.size());
  if (options.exact) {
    std::set<int> elsewhere;
    for (std::size_t i = 0; i < library.environments.size(); ++i)
      if (!regression::exact_applies(library.environments[i], check.environment))
        elsewhere.insert(static_cast<int>(i));
    if (!elsewhere.empty()) {
      out << "environment: " << regression::describe(check.environment)
          << "; baselines recorded elsewhere were checked perceptually:";
      for (const int i : elsewhere)
        out << (i == *elsewhere.begin() ? " " : "; ")
            << regression::describe(library.environments[static_cast<std::size_t>(i)]);
      out << "\n";
    }
  }
  if (!options.report.empty())
    out << "report: " << (std::filesystem::path(options.report) / "index.html").string() << "\n";
  if (!unreadable.empty()) throw InputError(unreadable_message(unreadable));
  return result.exit_code();
}

}  // namespace toptrace::app
