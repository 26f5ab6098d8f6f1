#pragma once
// The HTML page of `toptrace hash --check --report OUT`: OUT/index.html lists every entry that
// does not match (baseline thumbnail, result, diff, full-size result and the numbers, side by
// side), then every entry that does, each with the kind of check it got (exact or perceptual).
#include <filesystem>
#include <vector>

#include "regression/folder_check.hpp"
#include "regression/hash_library.hpp"
#include "regression/report_folder.hpp"

namespace toptrace::regression {

// Writes the report's index.html into `folder`, last (ReportFolder::finish); the entries'
// pictures are already there (check_folders writes them).
void write_check_report(ReportFolder& folder, const std::filesystem::path& library_file,
                        const HashLibrary& library, const std::vector<std::filesystem::path>& dirs,
                        const FolderCheck& check, const CheckOptions& options);

}  // namespace toptrace::regression
