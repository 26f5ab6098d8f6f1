#pragma once
// The state of the body: rotation R (body axes R_i as columns, (fp6)) and body angular velocity Ω.
#include <Eigen/Core>

namespace toptrace::physics {

struct State {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // columns R1, R2, R3 in lab axes
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  // Ω, angular velocity in the body, rad/s
};

}  // namespace toptrace::physics
