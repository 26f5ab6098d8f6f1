#pragma once
// The heavy body and its constant model: inertia about the fixed point, centre of mass, gravity.
#include <Eigen/Core>

namespace toptrace::physics {

// A rigid body with one fixed point at the origin, given in body axes: the lab axes at t = 0
// where R(0) = 1 (every start but motion = "euler", where R(0) places the body).
struct BodyDef {
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // I about the fixed point (s2), kg m²
  double mass = 1.0;                                      // μ, kg
  Eigen::Vector3d com = Eigen::Vector3d::UnitZ();         // centre of mass, m (body axes)
};

// Solid cone of (an17) with the fixed point at its vertex and its axis along e3:
// L = 3h/4, I1 = I2 = 3/5 μ (r²/4 + h²), I3 = 3/10 μ r².
BodyDef cone_body(double mass, double height, double radius);

struct Gravity {
  double a = 9.8;                                // the paper's a, m/s²
  Eigen::Vector3d k = Eigen::Vector3d::UnitZ();  // unit vector against gravity, lab axes
};

// Everything the equations of motion need, derived once from a BodyDef and Gravity.
// Constant during a run (MuJoCo's mjModel split): integrators hold a copy.
struct Model {
  Eigen::Matrix3d inertia;            // I, kg m², symmetric positive definite
  Eigen::Matrix3d inertia_inv;        // I⁻¹, 1/(kg m²)
  double mass = 0;                    // μ, kg
  double L = 0;                       // |com|, distance fixed point → centre of mass, m
  Eigen::Vector3d z0;                 // z(0) = com/L, unit (e3 when L = 0)
  double a = 0;                       // gravity, m/s²
  Eigen::Vector3d k;                  // unit vector against gravity
  double b = 0;                       // b = a μ L (hb1), J
  Eigen::Vector3d principal_moments;  // eigenvalues of I, ascending, kg m²
  Eigen::Matrix3d principal_axes;     // eigenvectors of I as columns (right-handed), body axes
};

// Throws std::invalid_argument for a non-SPD inertia, non-positive mass, non-unit k: the scene
// layer validates user input first, so reaching this is a programming error.
Model make_model(const BodyDef& body, const Gravity& gravity);

// The Lagrange top's parameters, when the model is one: I = diag(I2, I2, I3) and z(0) = e3.
struct LagrangeParams {
  double I2 = 0;  // I1 = I2, kg m²
  double I3 = 0;  // kg m²
  double b = 0;   // a μ L, J
};

// Two moments of inertia count as equal (a symmetric body; case E's I2 = I3) when they differ by
// at most this fraction of the largest: the one definition of "equal moments".
inline constexpr double kEqualMomentsTolerance = 1e-12;
bool moments_equal(double a, double b, double largest);

// True when inertia is diag(I2, I2, I3) (off-diagonal terms and I1 − I2 within
// kEqualMomentsTolerance of the largest moment) and z(0) = e3 to 1e-12.
bool is_lagrange_top(const Model& model);
// Throws std::invalid_argument unless is_lagrange_top(model).
LagrangeParams lagrange_params(const Model& model);

}  // namespace toptrace::physics
