#include "golden_reconcile.hpp"

#include <fmt/format.h>

#include <map>

namespace toptrace::golden {

std::vector<Case> reconcile(const Library& library, const std::vector<EntrySpec>& specs) {
  std::map<std::string, Case> by_id;
  for (const auto& [id, entry] : library.images) by_id[id].baseline = entry;
  for (const EntrySpec& spec : specs) by_id[spec.id].spec = spec;
  std::vector<Case> cases;
  for (auto& [id, one] : by_id) {
    one.id = id;
    cases.push_back(std::move(one));
  }
  return cases;
}

std::string bookkeeping_problem(const Case& c, const std::filesystem::path& source_dir,
                                const std::filesystem::path& golden_dir) {
  if (!c.spec) {
    const std::string& scene = c.baseline->scene;
    return std::filesystem::exists(source_dir / scene)
               ? fmt::format("the library has this entry but {} no longer asks for it: {}", scene,
                             kUpdateHint)
               : fmt::format("the library has this entry but scene file {} no longer exists: {}",
                             scene, kUpdateHint);
  }
  const EntrySpec& spec = *c.spec;
  if (!spec.error.empty())
    return fmt::format("{} does not load, so its pictures cannot be checked: {}", spec.scene,
                       spec.error);
  if (!c.baseline)
    return fmt::format("no golden entry for this picture of {} (t = {} s): {}", spec.scene, spec.t,
                       kUpdateHint);
  const Entry& b = *c.baseline;
  if (b.scene != spec.scene || b.kind != spec.kind || b.t != spec.t || b.frame != spec.frame)
    return fmt::format(
        "the entry shows {} ({}, t = {} s, frame {}), the scene now asks for {} ({}, t = {} s, "
        "frame {}): {}",
        b.scene, b.kind, b.t, b.frame, spec.scene, spec.kind, spec.t, spec.frame, kUpdateHint);
  if (!std::filesystem::exists(golden_dir / b.thumbnail))
    return fmt::format("thumbnail {} is missing: {}", b.thumbnail, kUpdateHint);
  return {};
}

}  // namespace toptrace::golden
