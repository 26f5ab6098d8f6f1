#include "physics/body.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace toptrace::physics {

BodyDef cone_body(double mass, double height, double radius) {
  BodyDef body;
  const double I12 = 0.6 * mass * (radius * radius / 4 + height * height);  // (an17)
  const double I3 = 0.3 * mass * radius * radius;                           // (an17)
  body.inertia = Eigen::Vector3d(I12, I12, I3).asDiagonal();
  body.mass = mass;
  body.com = Eigen::Vector3d(0, 0, 0.75 * height);  // L = 3h/4 (an17)
  return body;
}

Model make_model(const BodyDef& body, const Gravity& gravity) {
  if (!(body.mass > 0)) throw std::invalid_argument("make_model: mass must be positive");
  if (!((body.inertia - body.inertia.transpose()).norm() <= 1e-12 * body.inertia.norm()))
    throw std::invalid_argument("make_model: inertia tensor is not symmetric");
  if (std::abs(gravity.k.norm() - 1) > 1e-9)
    throw std::invalid_argument("make_model: k must be a unit vector");

  Model m;
  m.inertia = 0.5 * (body.inertia + body.inertia.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.inertia);
  if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0))
    throw std::invalid_argument("make_model: inertia tensor is not positive definite");
  m.principal_moments = eig.eigenvalues();
  m.principal_axes = eig.eigenvectors();
  if (m.principal_axes.determinant() < 0) m.principal_axes.col(2) *= -1;  // keep right-handed
  m.inertia_inv = m.inertia.inverse();
  m.mass = body.mass;
  m.L = body.com.norm();
  m.z0 = m.L > 0 ? Eigen::Vector3d(body.com / m.L) : Eigen::Vector3d::UnitZ();
  m.a = gravity.a;
  m.k = gravity.k.normalized();
  m.b = m.a * m.mass * m.L;  // (hb1)
  return m;
}

bool moments_equal(double a, double b, double largest) {
  return std::abs(a - b) <= kEqualMomentsTolerance * largest;
}

bool is_lagrange_top(const Model& model) {
  const Eigen::Matrix3d& I = model.inertia;
  const double largest = model.principal_moments.maxCoeff();
  const bool diagonal = moments_equal(I(0, 1), 0, largest) && moments_equal(I(0, 2), 0, largest) &&
                        moments_equal(I(1, 2), 0, largest);
  const bool symmetric = moments_equal(I(0, 0), I(1, 1), largest);
  const bool on_axis = (model.z0 - Eigen::Vector3d::UnitZ()).norm() <= 1e-12;
  return diagonal && symmetric && on_axis;
}

LagrangeParams lagrange_params(const Model& model) {
  if (!is_lagrange_top(model))
    throw std::invalid_argument(
        "not a Lagrange top: needs inertia diag(I2, I2, I3) and the centre of mass on e3");
  return {model.inertia(1, 1), model.inertia(2, 2), model.b};
}

}  // namespace toptrace::physics
