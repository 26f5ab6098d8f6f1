#pragma once
// The invariants' drift as JSON, in the one form that `simulate --format json`, a sweep job's
// result.json and the figure set's figures.json write: {"energy_rel": …, "k_dot_m_abs": …,
// "K_norm_abs": …, "orthogonality": …, "omega3_abs": …}, a non-finite value as null (JSON has no
// NaN). Only nlohmann's forward declarations here; the library stays in the .cpp files.
#include <nlohmann/json_fwd.hpp>

#include "physics/invariants.hpp"

namespace toptrace::physics {

nlohmann::ordered_json drift_json(const InvariantDrift& drift);

// That form read back, null as NaN. A missing key or a value that is neither a number nor null
// throws nlohmann::json::exception (callers name the file).
InvariantDrift drift_from_json(const nlohmann::ordered_json& json);

}  // namespace toptrace::physics
