#include "util/same_file.hpp"

#include <sys/stat.h>

#include "util/error.hpp"

namespace toptrace {
namespace {

bool identity(const std::filesystem::path& p, struct stat& st) {
  return ::stat(p.c_str(), &st) == 0;
}

}  // namespace

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  struct stat sa {
  }, sb{};
  return identity(a, sa) && identity(b, sb) && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

bool same_or_inside(const std::filesystem::path& inner, const std::filesystem::path& outer) {
  struct stat so {};
  if (!identity(outer, so)) return false;
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(inner, ec);
  if (ec) p = std::filesystem::absolute(inner);
  for (;; p = p.parent_path()) {
    struct stat sp {};
    if (identity(p, sp) && sp.st_dev == so.st_dev && sp.st_ino == so.st_ino) return true;
    if (p == p.parent_path()) return false;
  }
}

void refuse_output_among_inputs(const std::filesystem::path& output,
                                const std::vector<std::filesystem::path>& inputs,
                                const std::string& what) {
  for (const std::filesystem::path& input : inputs)
    if (same_file(output, input))
      throw InputError(what + ": " + output.string() + " is also an input (" + input.string() +
                       "); choose another output");
}

}  // namespace toptrace
