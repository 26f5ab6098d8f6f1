// The physics::State overloads of build_frame.hpp. Eigen stays out of viz's headers (they
// forward-declare physics' types, tests/architecture checks it): this file, like the other .cpp
// files that read physics' states and models, includes it.
#include "physics/state.hpp"
#include "viz/build_frame.hpp"

namespace toptrace::viz {

glm::dmat3 rotation_of(const physics::State& state) {
  glm::dmat3 m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = state.R(r, c);
  return m;
}

FrameScene build_frame(const physics::State& state, const glm::dvec3& k,
                       std::span<const glm::dvec3> trace, const options::ViewOptions& options,
                       std::span<const double> trace_times, const AxisView& axis) {
  return build_frame(rotation_of(state), k, trace, options, trace_times, axis);
}

}  // namespace toptrace::viz
