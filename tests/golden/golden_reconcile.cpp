#include "golden_reconcile.hpp"

#include <fmt/format.h>

namespace toptrace::golden {

std::vector<Case> reconcile(const regression::HashLibrary& library,
                            const std::vector<EntrySpec>& specs) {
  std::vector<std::string> ids;
  for (const EntrySpec& spec : specs) ids.push_back(spec.id);
  std::vector<Case> cases;
  for (const regression::IdMatch& m : regression::match_ids(library, ids)) {
    Case c{m.id, std::nullopt, std::nullopt};
    if (m.current) c.spec = specs[*m.current];
    if (m.entry) c.baseline = *m.entry;
    cases.push_back(std::move(c));
  }
  return cases;
}

std::string bookkeeping_problem(const Case& c, const std::filesystem::path& source_dir,
                                const std::filesystem::path& golden_dir) {
  if (!c.spec) {
    const std::string& scene = c.baseline->file;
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
  const regression::LibraryEntry& b = *c.baseline;
  const double t = b.t.value_or(-1);
  if (b.file != spec.scene || b.kind != spec.kind || !b.t || t != spec.t || b.frame != spec.frame)
    return fmt::format(
        "the entry shows {} ({}, t = {} s, frame {}), the scene now asks for {} ({}, t = {} s, "
        "frame {}): {}",
        b.file, b.kind, t, b.frame, spec.scene, spec.kind, spec.t, spec.frame, kUpdateHint);
  for (const regression::Baseline& baseline : b.baselines)
    if (!std::filesystem::exists(golden_dir / baseline.thumbnail))
      return fmt::format("thumbnail {} is missing: {}", baseline.thumbnail, kUpdateHint);
  return {};
}

}  // namespace toptrace::golden
