#include "app/huge_page_restart.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>

namespace toptrace::app {

std::optional<std::string> huge_page_tunables(const char* tunables, const char* opt_out,
                                              std::string_view thp_mode) {
  if (opt_out && std::string_view(opt_out) == "0") return std::nullopt;
  if (thp_mode.find("[madvise]") == std::string_view::npos) return std::nullopt;
  const std::string_view current = tunables ? tunables : "";
  if (current.find("glibc.malloc.hugetlb") != std::string_view::npos) return std::nullopt;
  return std::string(current) + (current.empty() ? "" : ":") + "glibc.malloc.hugetlb=1";
}

void restart_with_huge_pages(const std::filesystem::path& self, const char* const* argv) {
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  const char* before = std::getenv("GLIBC_TUNABLES");
  const std::optional<std::string> tunables =
      huge_page_tunables(before, std::getenv("TOPTRACE_HUGE_PAGES"), mode);
  if (!tunables) return;
  const std::optional<std::string> saved =
      before ? std::optional<std::string>(before) : std::nullopt;
  if (::setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) return;
  ::execv(self.c_str(), const_cast<char* const*>(argv));  // returns only when it fails
  if (saved)
    ::setenv("GLIBC_TUNABLES", saved->c_str(), 1);
  else
    ::unsetenv("GLIBC_TUNABLES");
}

}  // namespace toptrace::app
