#pragma once
// How much memory this process may still use: the kernel's estimate of what can be allocated
// without swapping (MemAvailable in /proc/meminfo), lowered to what the memory cgroups the process
// is in leave (a Slurm job's --mem, a container's limit): memory.max − memory.current in cgroup
// v2, memory.limit_in_bytes − memory.usage_in_bytes in v1, the least over the cgroup and its
// ancestors. Renders are checked against it before they start, instead of being killed for
// memory half way.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace toptrace {

struct AvailableMemory {
  std::uint64_t bytes = 0;
  std::string source;  // where the figure came from, for messages: "MemAvailable in /proc/meminfo"
};

// The smaller of the two; nullopt when neither can be read (not Linux, /proc not mounted).
std::optional<AvailableMemory> available_memory();

// The parts, for tests: MemAvailable of a /proc/meminfo text, in bytes.
std::optional<std::uint64_t> parse_meminfo_available(std::string_view meminfo);
// This process's cgroup from a /proc/self/cgroup text: the v2 one ("0::/user.slice/x") for an
// empty `controller`, else the v1 hierarchy holding it ("4:memory:/slurm/uid_1/job_7").
std::optional<std::string> parse_cgroup_path(std::string_view proc_self_cgroup,
                                             std::string_view controller = "");
// What a cgroup with this limit and usage leaves; nullopt for no limit ("max" in v2, a value
// near 2^63 in v1).
std::optional<std::uint64_t> cgroup_headroom(std::string_view limit, std::string_view usage);

}  // namespace toptrace
