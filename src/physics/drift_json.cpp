#include "physics/drift_json.hpp"

#include <limits>
#include <nlohmann/json.hpp>

namespace toptrace::physics {
namespace {

double number_or_nan(const nlohmann::ordered_json& json, const char* key) {
  const nlohmann::ordered_json& v = json.at(key);
  return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
}

}  // namespace

nlohmann::ordered_json drift_json(const InvariantDrift& drift) {
  return {{"energy_rel", drift.energy_rel},
          {"k_dot_m_abs", drift.k_dot_m_abs},
          {"K_norm_abs", drift.K_norm_abs},
          {"orthogonality", drift.orthogonality},
          {"omega3_abs", drift.omega3_abs},
          {"omega3_invariant", drift.omega3_invariant}};  // false: omega3_abs is motion, no drift
}

InvariantDrift drift_from_json(const nlohmann::ordered_json& json) {
  return {number_or_nan(json, "energy_rel"), number_or_nan(json, "k_dot_m_abs"),
          number_or_nan(json, "K_norm_abs"), number_or_nan(json, "orthogonality"),
          number_or_nan(json, "omega3_abs"),
          json.value("omega3_invariant", true)};  // files written before the key: a top's Ω3
}

}  // namespace toptrace::physics
