#include "plot/svg_ids.hpp"

#include <cctype>
#include <map>
#include <string_view>
#include <utility>

namespace toptrace::plot {

std::string normalise_svg_ids(const std::string& svg) {
  static constexpr std::string_view kPrefixes[] = {"surface", "image"};
  std::map<std::pair<std::string_view, std::string>, int> renumbered;
  std::map<std::string_view, int> next;
  std::string out;
  out.reserve(svg.size());
  std::size_t i = 0;
  while (i < svg.size()) {
    // An id is referenced as id="NAME" or "#NAME": look for a prefix after '"' or '#'.
    bool replaced = false;
    if (i > 0 && (svg[i - 1] == '"' || svg[i - 1] == '#')) {
      for (std::string_view prefix : kPrefixes) {
        if (svg.compare(i, prefix.size(), prefix) != 0) continue;
        std::size_t end = i + prefix.size();
        while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
        if (end == i + prefix.size()) continue;
        const auto key =
            std::make_pair(prefix, svg.substr(i + prefix.size(), end - i - prefix.size()));
        auto [it, fresh] = renumbered.try_emplace(key, 0);
        if (fresh) it->second = ++next[prefix];
        out += prefix;
        out += std::to_string(it->second);
        i = end;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += svg[i++];
  }
  return out;
}

}  // namespace toptrace::plot
