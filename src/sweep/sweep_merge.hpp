#pragma once
// Gathering a sweep's job folders: summary.csv (one row per complete job: `job`, the varied keys,
// then the results) and index.html (a thumbnail per job), and the jobs that are missing or
// failed, by number, so that `--jobs 3,7` can complete the set.
#include <filesystem>
#include <string>
#include <vector>

#include "scene/sweep_file.hpp"

namespace toptrace::sweep {

struct MergeResult {
  std::size_t complete = 0;
  std::vector<std::size_t> missing;                         // no result, no failure
  std::vector<std::pair<std::size_t, std::string>> failed;  // job and its error
  // A result.json that is not a job result, another job's or another scene's, or reached through
  // a link: job and why (naming the file).
  std::vector<std::pair<std::size_t, std::string>> unreadable;
};

// Writes DIR/summary.csv, DIR/index.html and DIR/thumbs/ (atomically, each file, confined to
// DIR: no link inside it is followed, for reading either). Every job's folder is the one the
// sweep names, whatever its result.json says; every text on the page is escaped.
MergeResult merge_sweep(const scene::Sweep& sweep, const std::filesystem::path& dir);

// The summary's header: "job,<keys>,folder,energy_rel_drift,...".
std::string summary_header(const scene::Sweep& sweep);

}  // namespace toptrace::sweep
