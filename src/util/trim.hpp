#pragma once
// Text without the blanks around it, for values read from lines (a scene's caption comment,
// /proc/cpuinfo's vendor_id).
#include <string>
#include <string_view>

namespace toptrace {

// `text` without leading and trailing spaces, tabs, CRs and LFs.
std::string trimmed(std::string_view text);

}  // namespace toptrace
