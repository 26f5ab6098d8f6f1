// libFuzzer target: the scene loader and validator on arbitrary bytes. The one expected failure
// is InputError (a refusal naming file, line and key); anything else escaping, a crash, a hang, a
// leak or a sanitizer report is a bug. A scene that is accepted must keep the validator's promise
// that nothing downstream re-validates: the physics model builds from it (make_model throws
// std::invalid_argument otherwise) and the state to integrate from is finite.
// Build and run: scripts/fuzz.sh scene SECONDS (docs/robustness.md).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "physics/body.hpp"
#include "scene/scene.hpp"
#include "util/error.hpp"

namespace {

void check_accepted(const toptrace::scene::Scene& s) {
  const toptrace::physics::Model model = toptrace::physics::make_model(s.body, s.gravity);
  if (!(s.simulation.duration > 0) || !s.initial.omega.allFinite() ||
      !model.inertia_inv.allFinite() || !(model.b >= 0) || !(s.simulation.integrator.tolerance > 0))
    __builtin_trap();  // accepted, but not what the physics can take
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    check_accepted(toptrace::scene::parse_scene(text, "fuzz.toml"));
  } catch (const toptrace::InputError&) {
    // refused: the expected outcome for almost every input
  }
  return 0;
}
