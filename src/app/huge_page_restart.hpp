#pragma once
// Drawing commands on huge pages. They allocate frames, GL buffers and encoder state of tens of
// MB; a first touch of fresh memory costs a page fault per 4 KiB page, ~16 µs each on the virtual
// machines toptrace is measured on (~130 ms of CPU for one 4K frame's 33 MB), and a 2 MiB page
// makes it ~1/20 of that. Where transparent huge pages are given only to memory that asks for
// them (the kernel's "madvise" mode, Debian's default), glibc's malloc asks when its tunable
// glibc.malloc.hugetlb is 1 — read once, as the process starts. So before loading the drawing
// module, `toptrace` starts itself once more with that tunable added to GLIBC_TUNABLES
// (docs/performance.md: 4K ~8 % faster, 50 000 page faults fewer; 1080p half the system time).
// TOPTRACE_HUGE_PAGES=0 turns it off.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace toptrace::app {

// The GLIBC_TUNABLES value to start again with, or none when there is no point: `tunables` (the
// current value, nullptr when unset) already names glibc.malloc.hugetlb (the user's own choice,
// or this is the restarted process), `opt_out` (TOPTRACE_HUGE_PAGES) is "0", or `thp_mode` (the
// kernel's /sys/kernel/mm/transparent_hugepage/enabled) is not "[madvise]": "[always]" gives
// huge pages without asking, "[never]" or an unknown kernel gives none.
std::optional<std::string> huge_page_tunables(const char* tunables, const char* opt_out,
                                              std::string_view thp_mode);

// Replaces this process with `self` started on `argv` again and GLIBC_TUNABLES set as
// huge_page_tunables() says, when it says so; otherwise, or when exec fails, returns and the
// command runs here as it is.
void restart_with_huge_pages(const std::filesystem::path& self, const char* const* argv);

}  // namespace toptrace::app
