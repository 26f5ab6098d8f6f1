// [view.hud]: how the HUD and the inset chart write their numbers; the units come from the
// registry of observables (physics::unit_choices), the one place a unit is named.
#include <array>
#include <string_view>
#include <vector>

#include "physics/observable_registry.hpp"
#include "scene/value_readers.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 1> kHudKeys = {"units"};

}  // namespace

void read_view_hud(const TableReader& t, options::HudOptions& hud) {
  t.refuse_unknown_keys(kHudKeys);
  std::vector<std::string_view> names;
  for (const physics::UnitChoice& u : physics::unit_choices(physics::ObservableKind::Rate))
    names.push_back(u.name);
  if (const std::optional<std::size_t> i = optional_choice(t, "units", names))
    hud.rate_unit = std::string(names[*i]);
}

}  // namespace toptrace::scene
