#include "util/available_memory.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace toptrace {
namespace {

std::optional<std::uint64_t> parse_number(std::string_view text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.remove_suffix(1);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::string> read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One cgroup hierarchy: where it is mounted, which line of /proc/self/cgroup names ours, and
// the files holding the limit and the usage.
struct Hierarchy {
  const char* mount;
  const char* controller;
  const char* limit_file;
  const char* usage_file;
};
constexpr Hierarchy kHierarchies[] = {
    {"/sys/fs/cgroup", "", "memory.max", "memory.current"},
    {"/sys/fs/cgroup/memory", "memory", "memory.limit_in_bytes", "memory.usage_in_bytes"}};

// The least headroom of our cgroup and its ancestors, in each hierarchy (a container sees its
// own cgroup as the mount's root, so the root is read too).
std::optional<AvailableMemory> cgroup_memory() {
  const auto self = read_file("/proc/self/cgroup");
  if (!self) return std::nullopt;
  std::optional<AvailableMemory> least;
  for (const Hierarchy& h : kHierarchies) {
    const auto path = parse_cgroup_path(*self, h.controller);
    if (!path) continue;
    for (std::filesystem::path group = *path;; group = group.parent_path()) {
      const std::filesystem::path dir = std::filesystem::path(h.mount) / group.relative_path();
      const auto limit = read_file(dir / h.limit_file), usage = read_file(dir / h.usage_file);
      const auto headroom = limit && usage ? cgroup_headroom(*limit, *usage) : std::nullopt;
      if (headroom && (!least || *headroom < least->bytes))
        least = AvailableMemory{*headroom, "the memory limit of cgroup " + dir.string()};
      if (!group.has_relative_path()) break;
    }
  }
  return least;
}

}  // namespace

std::optional<std::uint64_t> parse_meminfo_available(std::string_view meminfo) {
  constexpr std::string_view key = "MemAvailable:";
  std::size_t at = meminfo.find(key);
  if (at == std::string_view::npos || (at > 0 && meminfo[at - 1] != '\n')) return std::nullopt;
  std::string_view rest = meminfo.substr(at + key.size());
  rest = rest.substr(0, rest.find('\n'));
  const std::size_t first = rest.find_first_not_of(' ');
  if (first == std::string_view::npos) return std::nullopt;
  rest.remove_prefix(first);
  if (rest.size() < 3 || rest.substr(rest.size() - 3) != " kB") return std::nullopt;
  const auto kib = parse_number(rest.substr(0, rest.size() - 3));
  if (!kib) return std::nullopt;
  return *kib * 1024;
}

std::optional<std::string> parse_cgroup_path(std::string_view proc_self_cgroup,
                                             std::string_view controller) {
  std::size_t line = 0;
  while (line < proc_self_cgroup.size()) {
    const std::size_t end = std::min(proc_self_cgroup.find('\n', line), proc_self_cgroup.size());
    const std::string_view text = proc_self_cgroup.substr(line, end - line);
    line = end + 1;
    // "hierarchy-id:controller,controller:/path"
    const std::size_t first = text.find(':'), second = text.find(':', first + 1);
    if (first == std::string_view::npos || second == std::string_view::npos) continue;
    const std::string_view list = text.substr(first + 1, second - first - 1);
    const std::string_view path = text.substr(second + 1);
    if (path.empty() || path.front() != '/') continue;
    bool ours = controller.empty() ? text.substr(0, first) == "0" && list.empty() : false;
    for (std::size_t at = 0; !controller.empty() && at <= list.size();) {
      const std::size_t comma = std::min(list.find(',', at), list.size());
      ours = ours || list.substr(at, comma - at) == controller;
      at = comma + 1;
    }
    if (ours) return std::string(path);
  }
  return std::nullopt;
}

std::optional<std::uint64_t> cgroup_headroom(std::string_view limit, std::string_view usage) {
  constexpr std::uint64_t kUnlimited = std::uint64_t{1} << 60;  // v1 writes ~2^63 for none
  const auto max = parse_number(limit), current = parse_number(usage);
  if (!max || !current || *max >= kUnlimited) return std::nullopt;  // "max": no limit
  return *max > *current ? *max - *current : 0;
}

std::optional<AvailableMemory> available_memory() {
  std::optional<AvailableMemory> least;
  if (const auto meminfo = read_file("/proc/meminfo"))
    if (const auto bytes = parse_meminfo_available(*meminfo))
      least = AvailableMemory{*bytes, "MemAvailable in /proc/meminfo"};
  if (const auto group = cgroup_memory(); group && (!least || group->bytes < least->bytes))
    least = group;
  return least;
}

}  // namespace toptrace
