#pragma once
// The environment (hash_environment.hpp) of the GL this machine renders with, asked of the
// render layer: what `hash --record` stores with a new baseline, what `hash --check --exact`
// and the golden tests compare a baseline's environment with.
#include <string>

#include "regression/hash_environment.hpp"

namespace toptrace::render {
class Renderer;
}

namespace toptrace::regression {

// This toptrace's version and the GL that `toptrace render` would use (OSMesa), read from a
// 2x2 renderer; the GL fields are kUnknown when no context can be made.
Environment current_environment();

// The GL `renderer` runs on and this CPU's vendor, recorded as made by `toptrace_version` (the
// golden library records none: it belongs to the source tree it sits in).
Environment renderer_environment(const render::Renderer& renderer, std::string toptrace_version);

}  // namespace toptrace::regression
