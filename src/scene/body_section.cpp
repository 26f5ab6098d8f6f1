// [body]: the rigid body, in lab axes at t = 0 (R(0) = 1), inertia about the fixed point.
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <string>

#include "scene/sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 5> kBodyKeys = {"cone", "inertia", "inertia_tensor", "mass",
                                                       "com"};
constexpr std::array<std::string_view, 3> kConeKeys = {"mass", "height", "radius"};
// Relative slack for equalities users type by hand (a symmetric tensor, I1 + I2 = I3 of a disc).
constexpr double kSlack = 1e-9;

std::string list3(const Eigen::Vector3d& v) {
  std::string out(1, '[');  // appended: GCC 12 warns falsely on "[" + string&& (bug 105329)
  out += format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
  return out;
}

double positive(const TableReader& t, std::string_view key, Quantity q, std::string_view what) {
  const double x = t.required_number(key, q);
  if (!(x > 0))
    t.fail(key, "found " + format_number(x) + ", expected a positive " + std::string(what));
  return x;
}

// No real body has principal moments that break I1 + I2 ≥ I3 (and cyclic): each is a sum of
// two of Σm x², Σm y², Σm z².
std::string triangle_problem(const Eigen::Vector3d& m) {
  const double slack = kSlack * m.sum();
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (m[i] + m[j] < m[k] - slack) {
      std::string text = "I";  // appended: GCC 12 warns falsely on "I" + string&& (bug 105329)
      text += std::to_string(i + 1) + " + I" + std::to_string(j + 1) + " = " +
              format_number(m[i] + m[j]) + " < I" + std::to_string(k + 1) + " = " +
              format_number(m[k]) + ", which no real body has (expected I1 + I2 >= I3 and cyclic)";
      return text;
    }
  }
  return {};
}

physics::BodyDef read_cone(const TableReader& body, Scene& scene) {
  const TableReader cone = *body.optional_table("cone");
  cone.refuse_unknown_keys(kConeKeys);
  for (std::string_view other : {"inertia", "inertia_tensor", "mass", "com"})
    if (body.has(other))
      body.fail(other, "found both 'cone' and '" + std::string(other) +
                           "', expected one: cone = {...} already sets the inertia, mass and "
                           "centre of mass");
  const double mass = positive(cone, "mass", Quantity::Mass, "mass in kg");
  const double height = positive(cone, "height", Quantity::Length, "height in m");
  const double radius = positive(cone, "radius", Quantity::Length, "radius in m");
  scene.cone = ConeShape{mass, height, radius};
  return physics::cone_body(mass, height, radius);  // (an17)
}

Eigen::Matrix3d read_inertia(const TableReader& body, std::string_view& key) {
  const bool principal = body.has("inertia");
  const bool tensor = body.has("inertia_tensor");
  if (principal && tensor)
    body.fail("inertia_tensor", "found both 'inertia' and 'inertia_tensor', expected one of them");
  if (!principal && !tensor)
    body.fail_table(
        "missing the body: expected cone = { mass, height, radius }, or inertia = [I1, I2, I3] "
        "(or inertia_tensor = [[..], [..], [..]]) with mass and com");

  if (principal) {
    key = "inertia";
    const Vector3 v = *body.optional_vector3(key, Quantity::Inertia);
    const Eigen::Vector3d m(v[0], v[1], v[2]);
    if (!(m.minCoeff() > 0))
      body.fail(key, "found principal moments " + list3(m) +
                         ", expected three positive moments "
                         "in kg m^2");
    if (const std::string p = triangle_problem(m); !p.empty())
      body.fail(key, "found principal moments " + list3(m) + ": " + p);
    return m.asDiagonal();
  }

  key = "inertia_tensor";
  const Matrix3 a = *body.optional_matrix3(key, Quantity::Inertia);
  Eigen::Matrix3d I;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) I(i, j) = a[i][j];
  const double scale = I.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (std::abs(I(i, j) - I(j, i)) > kSlack * scale)
        body.fail(key, "found a tensor that is not symmetric: element [" + std::to_string(i) +
                           "][" + std::to_string(j) + "] = " + format_number(I(i, j)) + " but [" +
                           std::to_string(j) + "][" + std::to_string(i) +
                           "] = " + format_number(I(j, i)) + ", expected a symmetric tensor");
  I = 0.5 * (I + I.transpose());
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  if (!(m.minCoeff() > kSlack * scale))
    body.fail(key, "found a tensor with principal moments " + list3(m) +
                       ", expected a positive definite tensor (all principal moments > 0)");
  if (const std::string p = triangle_problem(m); !p.empty())
    body.fail(key, "found a tensor with principal moments " + list3(m) + ": " + p);
  return I;
}

physics::BodyDef read_general(const TableReader& body) {
  std::string_view inertia_key;
  physics::BodyDef def;
  def.inertia = read_inertia(body, inertia_key);
  def.mass = positive(body, "mass", Quantity::Mass, "mass in kg");
  const std::optional<Vector3> c = body.optional_vector3("com", Quantity::Length);
  if (!c) body.fail_missing("com", "the centre of mass [x, y, z] in m, lab axes at t = 0");
  def.com = Eigen::Vector3d((*c)[0], (*c)[1], (*c)[2]);

  // The inertia about the fixed point contains μ(|c|²1 − c cᵀ) (parallel axes); what is left is
  // the inertia about the centre of mass, which must itself be a real body's.
  const Eigen::Matrix3d shift = def.mass * (def.com.squaredNorm() * Eigen::Matrix3d::Identity() -
                                            def.com * def.com.transpose());
  const Eigen::Matrix3d I_cm = def.inertia - shift;
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_cm).eigenvalues();
  const double slack = kSlack * def.inertia.trace();
  std::string problem;
  if (m.minCoeff() < -slack)
    problem = "has a negative principal moment";
  else if (!triangle_problem(m).empty())
    problem = "breaks I1 + I2 >= I3";
  if (!problem.empty())
    body.fail(inertia_key,
              "the inertia about the centre of mass, I - mass (|com|^2 1 - com com^T), has "
              "principal moments " +
                  list3(m) + " and " + problem +
                  ", which no real body has; expected an inertia about the fixed point at least "
                  "mass (|com|^2 1 - com com^T) (is it about the centre of mass instead?)");
  return def;
}

}  // namespace

void read_body(const TableReader& root, Scene& scene) {
  const TableReader body =
      root.required_table("body", "the rigid body: cone or inertia, mass, com");
  body.refuse_unknown_keys(kBodyKeys);
  scene.cone.reset();
  scene.body = body.has("cone") ? read_cone(body, scene) : read_general(body);
}

}  // namespace toptrace::scene
