#include "options/names.hpp"

namespace toptrace::options {

std::string_view backend_name(Backend backend) {
  for (std::size_t i = 0; i < kBackends.size(); ++i)
    if (kBackends[i] == backend) return kBackendNames[i];
  return "?";
}

std::optional<Backend> backend_named(std::string_view name) {
  for (std::size_t i = 0; i < kBackendNames.size(); ++i)
    if (kBackendNames[i] == name) return kBackends[i];
  return std::nullopt;
}

std::optional<std::size_t> plot_index(std::string_view name) {
  for (std::size_t i = 0; i < kPlotNames.size(); ++i)
    if (kPlotNames[i] == name) return i;
  return std::nullopt;
}

std::string quoted_list(std::span<const std::string_view> names) {
  std::string list;
  for (std::string_view name : names) {
    if (!list.empty()) list += ", ";
    ((list += '"') += name) += '"';
  }
  return list;
}

}  // namespace toptrace::options
