// [initial]: R(0) and Ω(0), given as Ω(0) directly (R(0) = 1), by one of the paper's motions
// (R(0) = 1), or by the textbook's Euler angles and their rates (motion = "euler").
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "options/names.hpp"
#include "physics/body.hpp"
#include "physics/euler_angles.hpp"
#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 11> kInitialKeys = {
    "omega",     "motion",  "omega3",  "theta", "phi",        "psi",
    "theta_dot", "phi_dot", "psi_dot", "gamma", "inclination"};
// How close k must be to what a preset needs (it is typed as exact numbers, or set by us).
constexpr double kDirectionTolerance = 1e-9;

// The [initial] keys each motion reads, in the order of kPresetMotions.
struct PresetSpec {
  Motion motion;
  std::array<std::string_view, 6> parameters;  // keys of [initial] it reads ("" = unused)
  std::string_view parameter_list;             // for messages
  bool reads(std::string_view key) const {
    for (std::string_view p : parameters)
      if (!p.empty() && p == key) return true;
    return false;
  }
};

constexpr std::array<PresetSpec, kPresetMotions.size()> kPresets = {
    PresetSpec{Motion::Sleeping, {"omega3"}, "omega3"},
    PresetSpec{Motion::Awakened, {"psi_dot", "theta_dot"}, "psi_dot, theta_dot"},
    PresetSpec{Motion::Horizontal, {"psi_dot"}, "psi_dot"},
    PresetSpec{Motion::Inclined, {"gamma", "inclination"}, "gamma, inclination"},
    PresetSpec{Motion::Euler,
               {"theta", "phi", "psi", "theta_dot", "phi_dot", "psi_dot"},
               "theta, phi, psi, theta_dot, phi_dot, psi_dot"},
};

// The motion named in the table, if it names one: what "did you mean" suggests from.
const PresetSpec* named_preset(const TableReader& t) {
  const toml::node* n = t.node("motion");
  if (!n || !n->is_string()) return nullptr;
  for (std::size_t i = 0; i < kPresetNames.size(); ++i)
    if (kPresetNames[i] == *n->value<std::string_view>()) return &kPresets[i];
  return nullptr;
}

std::string vector_text(const Eigen::Vector3d& v) {
  std::string out(1, '[');  // appended: GCC 12 warns falsely on "[" + string&& (bug 105329)
  out += format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
  return out;
}

// Refuses preset parameters that the chosen way of giving Ω(0) does not read.
void refuse_foreign_parameters(const TableReader& t, const PresetSpec* spec) {
  for (std::string_view key : kInitialKeys) {
    if (key == "omega" || key == "motion" || !t.has(key)) continue;
    if (spec && spec->reads(key)) continue;
    if (!spec)
      t.fail(key, "found '" + std::string(key) +
                      "' with omega = [..], expected no preset parameters (they belong to "
                      "motion = \"...\")");
    t.fail(key, "found '" + std::string(key) + "', which is not a parameter of motion \"" +
                    std::string(motion_name(spec->motion)) +
                    "\" (expected: " + std::string(spec->parameter_list) + ")");
  }
}

// The Lagrange top the presets need: I = diag(I2, I2, I3), z(0) = e3.
physics::LagrangeParams lagrange_or_fail(const TableReader& t, const Scene& scene,
                                         std::string_view motion) {
  const physics::Model model = physics::make_model(scene.body, scene.gravity);
  if (!physics::is_lagrange_top(model))
    t.fail("motion", "motion \"" + std::string(motion) +
                         "\" needs a Lagrange top, expected inertia diag(I2, I2, I3) about the "
                         "fixed point and the centre of mass on the +e3 axis (com = [0, 0, L]); "
                         "found principal moments " +
                         vector_text(model.principal_moments) + " and com " +
                         vector_text(scene.body.com) + " (a cone = {..} is one)");
  return physics::lagrange_params(model);
}

// Sets k to what the preset needs, or refuses a k written in [gravity] that contradicts it.
void require_k(const GravityInput& gravity, Scene& scene, const Eigen::Vector3d& needed,
               std::string_view motion, std::string_view why) {
  if (gravity.k_given && (scene.gravity.k - needed).norm() > kDirectionTolerance)
    gravity.table->fail("k", "found k = " + vector_text(scene.gravity.k) + ", but motion \"" +
                                 std::string(motion) + "\" needs k = " + vector_text(needed) +
                                 " (" + std::string(why) +
                                 "); expected k = " + vector_text(needed) + " or no k");
  scene.gravity.k = needed;
}

double nonzero(const TableReader& t, std::string_view key, std::string_view why) {
  const double x = t.required_number(key, Quantity::AngularVelocity);
  if (x == 0)
    t.fail(key, "found 0, expected a non-zero angular velocity (" + std::string(why) + ")");
  return x;
}

void read_sleeping(const TableReader& t, const GravityInput& g, Scene& scene) {
  require_k(g, scene, Eigen::Vector3d::UnitZ(), "sleeping", "the axis starts along k: z(0) = k");
  lagrange_or_fail(t, scene, "sleeping");
  physics::SleepingTop top;
  top.omega0 = t.required_number("omega3", Quantity::AngularVelocity);
  scene.closed_form = top;
  scene.initial = top.initial();
}

void read_awakened(const TableReader& t, const GravityInput& g, Scene& scene) {
  require_k(g, scene, Eigen::Vector3d::UnitZ(), "awakened", "the axis starts along k: z(0) = k");
  physics::AwakenedTop top;
  top.p = lagrange_or_fail(t, scene, "awakened");
  if (!(2 * top.p.I2 - top.p.I3 > 1e-9 * top.p.I2))
    t.fail("motion",
           "motion \"awakened\" needs 2 I2 > I3 ((an10) divides by 2 I2 - I3), found "
           "a flat disc with I2 = " +
               format_number(top.p.I2) + ", I3 = " + format_number(top.p.I3));
  top.psi_dot0 = t.required_number("psi_dot", Quantity::AngularVelocity);
  top.theta_dot0 = t.required_number("theta_dot", Quantity::AngularVelocity);
  scene.closed_form = top;
  scene.initial = top.initial();
}

void read_horizontal(const TableReader& t, const GravityInput& g, Scene& scene) {
  require_k(g, scene, Eigen::Vector3d::UnitY(), "horizontal",
            "the axis starts horizontal, k = e2 as in (an20)");
  physics::HorizontalTop top;
  top.p = lagrange_or_fail(t, scene, "horizontal");
  top.psi_dot0 = nonzero(t, "psi_dot", "(an24) divides by it");
  scene.closed_form = top;
  scene.initial = top.initial();
}

// The presets other than "sleeping" are motions driven by gravity's torque, and their formulas
// divide by b = a μ L or degenerate without it: (an19) divides by b, (an24) gives θ̇0 = 0, and
// the inclined analysis (an33) has A = b/I3 = 0. A free body (g = 0 or com at the fixed point)
// is a fine custom scene, and a sleeping top (an4) needs no torque; the rest are refused here,
// at the key that made b zero.
void require_torque(const TableReader& root, const GravityInput& g, const Scene& scene,
                    std::string_view motion, std::string_view why) {
  const double b = scene.gravity.a * scene.body.mass * scene.body.com.norm();  // (hb1)
  if (b > 0) return;
  const std::string needs = "motion \"" + std::string(motion) +
                            "\" needs gravity's torque, b = a mu L > 0 (" + std::string(why) + ")";
  if (!(scene.gravity.a > 0))
    g.table->fail("g", "found 0, but " + needs +
                           "; expected 0 < g <= 1000 m/s^2 (g = 0 suits omega = [..] or "
                           "motion = \"sleeping\")");
  // A cone always has L = 3h/4 > 0, so L = 0 comes from a written com.
  root.required_table("body", "the body")
      .fail("com", "found the centre of mass at the fixed point (L = 0), but " + needs +
                       "; expected com = [0, 0, L] with L > 0");
}

// An inclination within kHorizontalK3 of 90° is the horizontal case: k3 exactly 0 (cos 90° is
// 6e-17 in doubles), so the analysis and the closed form see k = (0, ±1, 0).
Eigen::Vector3d snap_horizontal(const Eigen::Vector3d& k) {
  if (std::abs(k.z()) > physics::kHorizontalK3) return k;
  return Eigen::Vector3d(0, k.y() > 0 ? 1 : -1, 0);
}

void read_inclined(const TableReader& t, const GravityInput& g, Scene& scene) {
  if (t.has("inclination") && g.k_given)
    t.fail("inclination", "found both 'inclination' and [gravity].k, expected one of them");
  if (const std::optional<double> beta = t.optional_number("inclination", Quantity::Angle)) {
    if (!(*beta > 1e-6 && *beta < std::numbers::pi - 1e-6))
      t.fail("inclination", "found " + format_number(*beta) +
                                " rad, expected an angle strictly between 0 and 180 deg (the "
                                "angle from k to the top's axis)");
    scene.gravity.k = snap_horizontal(Eigen::Vector3d(0, std::sin(*beta), std::cos(*beta)));
  } else if (!g.k_given) {
    t.fail("motion",
           "motion \"inclined\" needs the inclination, expected [initial].inclination "
           "= \"30 deg\" or [gravity].k = [0, k2, k3]");
  } else {
    const Eigen::Vector3d& k = scene.gravity.k;
    if (std::abs(k.x()) > kDirectionTolerance)
      g.table->fail("k", "found k = " + vector_text(k) +
                             ", but motion \"inclined\" needs k in "
                             "the e2-e3 plane, expected k = [0, k2, k3] (Fig. 5 of the paper)");
    if (std::abs(k.y()) <= kDirectionTolerance)
      g.table->fail("k", "found k = " + vector_text(k) +
                             ", which is along the top's axis; "
                             "motion \"inclined\" expects k2 != 0 (use motion = \"sleeping\")");
    scene.gravity.k = snap_horizontal(Eigen::Vector3d(0, k.y(), k.z()).normalized());
  }
  physics::InclinedTop top;
  top.p = lagrange_or_fail(t, scene, "inclined");
  top.k2 = scene.gravity.k.y();
  top.k3 = scene.gravity.k.z();
  top.gamma = nonzero(t, "gamma", "the precession frequency; (an32) divides by it");
  scene.closed_form = top;
  scene.initial = top.initial();
}

// motion = "euler": R(0) = Rz(φ) Rx(θ) Rz(ψ) (6.3) in the lab frame whose e3 is k, and Ω(0)
// from the rates by (6.3): the textbook's start (ss7.1), for any body.
void read_euler(const TableReader& t, const GravityInput& g, Scene& scene) {
  require_k(g, scene, Eigen::Vector3d::UnitZ(), "euler",
            "its Euler angles are taken in the lab frame whose e3 is k");
  // Checked in deg, so that a plain number meant as degrees is caught with the hint; the value
  // used is the exact SI one.
  const auto angle = [&](std::string_view key, const options::Range& r, bool required) {
    if (required && !t.has(key))
      t.fail_missing(key, "an angle (a plain number in rad, or a string like \"30 deg\")");
    optional_bounded(t, key, Quantity::Angle, r);
    return t.optional_number(key, Quantity::Angle).value_or(0.0);
  };
  physics::EulerAngles e;
  e.theta = angle("theta", {0, 180, false, false, "deg"}, true);
  e.phi = angle("phi", {-360, 360, false, false, "deg"}, false);
  e.psi = angle("psi", {-360, 360, false, false, "deg"}, false);
  physics::EulerRates r;
  r.theta_dot = t.required_number("theta_dot", Quantity::AngularVelocity);
  r.phi_dot = t.required_number("phi_dot", Quantity::AngularVelocity);
  r.psi_dot = t.required_number("psi_dot", Quantity::AngularVelocity);
  scene.initial.R = physics::rotation_from_euler(e);            // (6.3)
  scene.initial.omega = physics::omega_from_euler_rates(e, r);  // (6.3)
}

}  // namespace

void read_initial(const TableReader& root, const GravityInput& gravity, Scene& scene) {
  const TableReader t =
      root.required_table("initial", "omega = [..] or motion = \"...\" with its parameters");
  // A misspelt key is matched against the keys the chosen way of starting reads.
  if (const PresetSpec* named = named_preset(t)) {
    std::vector<std::string_view> context = {"motion"};
    for (std::string_view p : named->parameters)
      if (!p.empty()) context.push_back(p);
    t.refuse_unknown_keys(kInitialKeys, context);
  } else if (t.has("omega") && !t.has("motion")) {
    constexpr std::array<std::string_view, 2> kOmegaForm = {"omega", "motion"};
    t.refuse_unknown_keys(kInitialKeys, kOmegaForm);
  } else {
    t.refuse_unknown_keys(kInitialKeys);
  }
  scene.initial = physics::State{};  // R(0) = 1 but for motion = "euler"

  if (t.has("omega") && t.has("motion"))
    t.fail("motion", "found both 'omega' and 'motion', expected one of them");
  if (t.has("omega")) {
    refuse_foreign_parameters(t, nullptr);
    const Vector3 w = *t.optional_vector3("omega", Quantity::AngularVelocity);
    scene.motion = Motion::Custom;
    scene.initial.omega = Eigen::Vector3d(w[0], w[1], w[2]);
    return;
  }
  if (!t.has("motion"))
    t.fail_missing("omega", "omega = [Ω1, Ω2, Ω3] (rad/s, body axes) or motion = one of " +
                                options::quoted_list(kPresetNames));

  if (const toml::node* n = t.node("motion"); n && !n->is_string())
    t.fail_found("motion", "one of: " + options::quoted_list(kPresetNames));
  const PresetSpec* spec = &kPresets[*optional_choice(t, "motion", kPresetNames)];
  refuse_foreign_parameters(t, spec);
  scene.motion = spec->motion;
  switch (spec->motion) {
    case Motion::Sleeping:
      read_sleeping(t, gravity, scene);
      break;
    case Motion::Awakened:
      require_torque(root, gravity, scene, "awakened", "(an19) divides by b");
      read_awakened(t, gravity, scene);
      break;
    case Motion::Horizontal:
      require_torque(root, gravity, scene, "horizontal",
                     "(an24): the precession rate is b/(I3 psi_dot)");
      read_horizontal(t, gravity, scene);
      break;
    case Motion::Inclined:
      require_torque(root, gravity, scene, "inclined", "(an33): A = b/I3");
      read_inclined(t, gravity, scene);
      break;
    case Motion::Euler:
      read_euler(t, gravity, scene);
      break;
    case Motion::Custom:
      break;
  }
}

}  // namespace toptrace::scene
