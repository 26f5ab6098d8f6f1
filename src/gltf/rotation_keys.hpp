#pragma once
// The body's rotation R(t) as glTF animation keys: unit quaternions at increasing times, which a
// glTF viewer interpolates by slerp (LINEAR rotation). Spaced so the spin does not alias (at least
// kMinKeysPerRevolution keys per revolution of the fastest rotation) and closer where slerp
// between two keys would leave R(t) of the dense output by more than kMaxSlerpErrorDeg.
#include <array>
#include <vector>

namespace toptrace::physics {
class Trajectory;
}  // namespace toptrace::physics

namespace toptrace::gltf {

inline constexpr int kMinKeysPerRevolution = 8;
inline constexpr double kMaxSlerpErrorDeg = 0.1;
// Points inside each key interval where the slerp is compared with the dense output.
inline constexpr int kErrorChecksPerInterval = 7;

struct RotationKeys {
  std::vector<float> times;                     // s, strictly increasing as float32, from 0
  std::vector<std::array<float, 4>> rotations;  // R(t) as (x, y, z, w), unit, each within 90°
                                                // of the one before (no sign flips)
  double max_omega = 0;        // rad/s: the fastest |Ω| of the motion (its trajectory samples)
  double worst_error_deg = 0;  // the largest angle between slerp and R(t) found at the checks
  double worst_error_t = 0;    // s: where
};

// Keys for R(t) on [0, duration] (within the trajectory's span). Each interval starts no longer
// than 2π / (kMinKeysPerRevolution · max |Ω|) and is halved while slerp between its ends misses
// R(t) by more than kMaxSlerpErrorDeg at one of its checks; never below the spacing the
// trajectory itself samples the fastest rotation at (0.02 rad), nor below what float32 times
// resolve. The keys are compared as written (float32), at their float32 times.
RotationKeys rotation_keys(const physics::Trajectory& trajectory, double duration);

// At most how many keys rotation_keys gives for `duration` s of a motion turning at most
// `omega_bound` rad/s (physics::speed_bound), for the memory estimate.
double rotation_keys_bound(double duration, double omega_bound);

}  // namespace toptrace::gltf
