#pragma once
// The --record and --check modes of `toptrace hash` (README "Image hashes"): the command-line
// side of regression/folder_check.hpp, and the environment a library records.
#include <iosfwd>

#include "app/hash_command.hpp"

namespace toptrace::app {

// `hash --record LIB DIR... [--append]`: writes LIB and LIB.thumbs/, prints what it recorded.
// Returns 0; throws InputError (nothing written) for a bad folder or library, or files that do
// not decode (all named).
int run_hash_record(const HashOptions& options, std::ostream& out);

// `hash --check LIB DIR... [--exact] [--threshold N] [--report OUT]`: one line per entry that
// does not match, then a summary. Returns 0 when every entry matches, 1 otherwise; throws
// InputError for a bad library or folder, and, after printing, for files that do not decode.
int run_hash_check(const HashOptions& options, std::ostream& out);

}  // namespace toptrace::app
