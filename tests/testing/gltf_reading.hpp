#pragma once
// Reading glTF files back in tests: an accessor's values from a model tinygltf loaded, and the
// rotation a viewer shows between two keys, slerp as the glTF specification defines it (written
// out here, not taken from the code under test), with the angle between two rotations.
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

namespace toptrace::testing {

// The values of accessor `index` (tightly packed, in buffer 0, as toptrace writes them).
template <typename T>
std::vector<T> read_accessor(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(index));
  const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  std::vector<T> out(a.count * static_cast<std::size_t>(tinygltf::GetNumComponentsInType(
                                   static_cast<std::uint32_t>(a.type))));
  std::memcpy(out.data(), m.buffers.at(0).data.data() + v.byteOffset + a.byteOffset,
              out.size() * sizeof(T));
  return out;
}

// slerp(a, b, s) = (sin((1 − s)ω) a + sin(sω) b) / sin ω with cos ω = a · b, for unit
// quaternions within 90° of each other (a · b ≥ 0).
inline Eigen::Quaterniond spec_slerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                     double s) {
  const double omega = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  if (omega < 1e-12) return a;
  const double wa = std::sin((1 - s) * omega) / std::sin(omega);
  const double wb = std::sin(s * omega) / std::sin(omega);
  return Eigen::Quaterniond(wa * a.w() + wb * b.w(), wa * a.x() + wb * b.x(),
                            wa * a.y() + wb * b.y(), wa * a.z() + wb * b.z());
}

// The angle of the rotation taking `a` to `b`, degrees.
inline double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1) / 2, -1.0, 1.0);
  return std::acos(c) * 180 / std::numbers::pi;
}

}  // namespace toptrace::testing
