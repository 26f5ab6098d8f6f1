#include "util/file_record.hpp"

#include <nlohmann/json.hpp>

#include "util/atomic_file.hpp"
#include "util/confined_dir.hpp"
#include "util/error.hpp"
#include "util/json_input.hpp"
#include "util/relative_path.hpp"

namespace toptrace {
namespace {

// At most kMaxNames names of up to 255 bytes, quoted, with commas.
constexpr std::size_t kMaxRecordBytes = FileRecord::kMaxNames * 260;

std::filesystem::path root_of(const std::filesystem::path& root,
                              const std::filesystem::path& folder) {
  return root.empty() ? folder : root;
}

std::optional<std::string> name_problem(const std::string& name) {
  if (name.find('/') != std::string::npos || name == ".")
    return std::string("expected a file name in the folder (no '/')");
  return relative_path_problem(name);
}

}  // namespace

FileRecord::FileRecord(std::filesystem::path root, std::filesystem::path folder,
                       std::string file_name)
    : root_(root_of(root, folder)), folder_(std::move(folder)), file_name_(std::move(file_name)) {
  const std::filesystem::path file = folder_ / file_name_;
  const std::filesystem::path relative = file.lexically_relative(root_);
  if (!confined_file_exists(root_, relative)) return;
  const JsonInput in(read_confined_file(root_, relative, file, kMaxRecordBytes), file.string());
  const JsonInput::Json& names = in.array(in.root(), "files", "", kMaxNames);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string where = JsonInput::at("files", i);
    const std::string name = in.string_value(names[i], where, kMaxNameBytes);
    if (const auto problem = name_problem(name))
      in.fail(where, "found \"" + name + "\", " + *problem);
    names_.insert(name);
  }
}

void FileRecord::add(const std::string& name) {
  if (const auto problem = name_problem(name))
    throw InputError((folder_ / name).string() + ": " + *problem);
  names_.insert(name);
}

bool FileRecord::remove(const std::string& name) {
  if (!holds(name)) return false;
  names_.erase(name);
  return remove_confined_file(root_, (folder_ / name).lexically_relative(root_));
}

void FileRecord::save() const {
  nlohmann::json files = nlohmann::json::array();
  for (const std::string& name : names_) files.push_back(name);
  const nlohmann::json json = {
      {"written_by", "toptrace: the files it wrote into this folder under names of its own"},
      {"files", files}};
  write_file_atomically(folder_ / file_name_, root_,
                        [&](std::ostream& out) { out << json.dump(1) << "\n"; });
}

}  // namespace toptrace
