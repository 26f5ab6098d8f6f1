#include "gltf/rotation_keys.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "physics/sampling.hpp"
#include "util/error.hpp"

namespace toptrace::gltf {
namespace {

using Quat = Eigen::Quaterniond;

// physics::Trajectory's own sample spacing at the fastest rotation (its max_angle_per_sample):
// keys are never placed closer than the samples they are compared with.
constexpr double kTrajectoryStepRad = 0.02;

constexpr double kDegPerRad = 180 / std::numbers::pi;

// A key as the file holds it: the time and the quaternion rounded to float32.
struct Key {
  double t = 0;  // exactly a float32
  Quat q;        // the float32 components, renormalised as a viewer does before slerp
};

double as_float_time(double t) {
  return static_cast<double>(static_cast<float>(t));
}

Quat rounded(const Quat& q) {
  return Quat(static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
              static_cast<float>(q.z()))
      .normalized();
}

// The angle between two rotations, accurate also when it is tiny (acos of the dot is not).
double angle_deg(const Quat& a, const Quat& b) {
  const Quat d = a.conjugate() * b;
  return 2 * std::atan2(d.vec().norm(), std::abs(d.w())) * kDegPerRad;
}

class KeyMaker {
 public:
  KeyMaker(const physics::Trajectory& trajectory, double min_interval)
      : trajectory_(trajectory), min_interval_(min_interval) {}

  // R(t) at the float32 time t, on the same side of the 4-sphere as `near`.
  Key key(double t, const Quat* near) const {
    Quat q(trajectory_.at(t).R);
    if (near && q.dot(*near) < 0) q.coeffs() = -q.coeffs();
    return {t, rounded(q)};
  }

  // Emits the keys after `a` up to and including `b`, halving [a, b] while slerp misses R(t).
  void refine(const Key& a, const Key& b, RotationKeys& out) {
    double worst = 0, worst_t = a.t;
    for (int j = 1; j <= kErrorChecksPerInterval; ++j) {
      const double s = static_cast<double>(j) / (kErrorChecksPerInterval + 1);
      const double t = a.t + s * (b.t - a.t);
      const double e = angle_deg(a.q.slerp(s, b.q), Quat(trajectory_.at(t).R));
      if (e > worst) worst = e, worst_t = t;
    }
    const double mid = as_float_time(0.5 * (a.t + b.t));
    if (worst > kMaxSlerpErrorDeg && 0.5 * (b.t - a.t) >= min_interval_ && mid > a.t && mid < b.t) {
      const Key m = key(mid, &a.q);
      refine(a, m, out);
      refine(m, b, out);
      return;
    }
    if (worst > out.worst_error_deg) out.worst_error_deg = worst, out.worst_error_t = worst_t;
    push(b, out);
  }

  static void push(const Key& k, RotationKeys& out) {
    out.times.push_back(static_cast<float>(k.t));
    out.rotations.push_back({static_cast<float>(k.q.x()), static_cast<float>(k.q.y()),
                             static_cast<float>(k.q.z()), static_cast<float>(k.q.w())});
  }

 private:
  const physics::Trajectory& trajectory_;
  double min_interval_;
};

}  // namespace

RotationKeys rotation_keys(const physics::Trajectory& trajectory, double duration) {
  RotationKeys out;
  duration = std::clamp(duration, 0.0, trajectory.duration());
  for (std::size_t i = 0; i < trajectory.times().size() && trajectory.times()[i] <= duration; ++i)
    out.max_omega = std::max(out.max_omega, trajectory.states()[i].omega.norm());
  // At least kMinKeysPerRevolution keys per turn of the fastest rotation: each interval turns
  // the body by at most 45°, so consecutive quaternions are within 22.5° and slerp cannot take
  // the long way round.
  const double revolution = 2 * std::numbers::pi;
  // Less twice the float32 rounding of the times, so that no interval comes out longer.
  const double rounding = 2 * duration * std::numeric_limits<float>::epsilon();
  const double longest = out.max_omega > 0
                             ? revolution / (kMinKeysPerRevolution * out.max_omega) - rounding
                             : duration;
  if (!(longest > 0))
    throw RuntimeError("glTF: the body turns too fast for float32 key times over " +
                       std::to_string(duration) + " s");
  const auto intervals = static_cast<std::int64_t>(std::max(1.0, std::ceil(duration / longest)));
  const double shortest = out.max_omega > 0 ? kTrajectoryStepRad / out.max_omega : duration;
  KeyMaker maker(trajectory, shortest);

  Key previous = maker.key(0, nullptr);
  KeyMaker::push(previous, out);
  for (std::int64_t i = 1; i <= intervals; ++i) {
    const double t =
        as_float_time(duration * static_cast<double>(i) / static_cast<double>(intervals));
    if (!(t > previous.t))
      throw RuntimeError("glTF: the keys of R(t) are closer than float32 times resolve at t = " +
                         std::to_string(t) + " s");
    const Key next = maker.key(t, &previous.q);
    maker.refine(previous, next, out);
    previous = next;
  }
  return out;
}

double rotation_keys_bound(double duration, double omega_bound) {
  const double turned = std::max(duration, 0.0) * std::max(omega_bound, 0.0);  // rad
  return turned / kTrajectoryStepRad + turned * kMinKeysPerRevolution / (2 * std::numbers::pi) + 2;
}

}  // namespace toptrace::gltf
