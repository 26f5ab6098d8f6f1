// [view.show]: which parts a frame draws, and how the trace sphere looks.
#include <array>

#include "scene/value_readers.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

struct SwitchKey {
  std::string_view key;
  bool options::ShowOptions::*field;
};
constexpr std::array kSwitches = {
    SwitchKey{"cone", &options::ShowOptions::cone},
    SwitchKey{"fixed_point", &options::ShowOptions::fixed_point},
    SwitchKey{"ground", &options::ShowOptions::ground},
    SwitchKey{"lab_axes", &options::ShowOptions::lab_axes},
    SwitchKey{"k_vector", &options::ShowOptions::k_vector},
    SwitchKey{"gravity_vector", &options::ShowOptions::gravity_vector},
    SwitchKey{"body_axes", &options::ShowOptions::body_axes},
    SwitchKey{"center_of_mass", &options::ShowOptions::center_of_mass},
    SwitchKey{"r3_axis", &options::ShowOptions::r3_axis},
    SwitchKey{"trace", &options::ShowOptions::trace},
    SwitchKey{"labels", &options::ShowOptions::labels},
};

constexpr auto kShowKeys = [] {
  std::array<std::string_view, kSwitches.size() + 1> keys{};
  for (std::size_t i = 0; i < kSwitches.size(); ++i) keys[i] = kSwitches[i].key;
  keys.back() = "sphere";
  return keys;
}();

constexpr std::array<std::string_view, 3> kSphereNames = {"grid", "shell", "none"};
constexpr std::array kSphereStyles = {options::SphereStyle::Grid, options::SphereStyle::Shell,
                                      options::SphereStyle::None};

}  // namespace

void read_view_show(const TableReader& t, options::ShowOptions& show) {
  t.refuse_unknown_keys(kShowKeys);
  for (const SwitchKey& s : kSwitches)
    if (auto on = t.optional_bool(s.key)) show.*s.field = *on;
  if (auto i = optional_choice(t, "sphere", kSphereNames)) show.sphere = kSphereStyles[*i];
}

}  // namespace toptrace::scene
