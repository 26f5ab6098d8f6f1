#pragma once
// The library against what the scenes ask for now: one case per id found in either
// (regression::match_ids), and the bookkeeping problems (a stale entry, a missing one, a moved
// time, a missing thumbnail) that need an update.
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "golden_entries.hpp"
#include "golden_library.hpp"

namespace toptrace::golden {

struct Case {
  std::string id;
  std::optional<EntrySpec> spec;                     // what the scenes ask for now
  std::optional<regression::LibraryEntry> baseline;  // what the library holds
};

// gtest prints parameters in failure lines and ctest names: the id, not the bytes.
inline void PrintTo(const Case& c, std::ostream* os) {
  *os << c.id;
}

// Sorted by id.
std::vector<Case> reconcile(const regression::HashLibrary& library,
                            const std::vector<EntrySpec>& specs);

// Why this case cannot be compared, telling the maintainer to run the update; empty when it
// can. `golden_dir` holds the thumbnails, `source_dir` the scenes.
std::string bookkeeping_problem(const Case& c, const std::filesystem::path& source_dir,
                                const std::filesystem::path& golden_dir);

}  // namespace toptrace::golden
