// motion = "euler": the textbook start, R(0) = Rz(φ) Rx(θ) Rz(ψ) and Ω(0) from the rates; the
// same motion as the hand-made start (omega with a tilted k); θ, φ̇, ψ̇ read back as given; its
// refusals. Also the keys that describe such a scene: [view.camera].about, [view.trace].axis and
// .bounds, and "did you mean" that never proposes a key of another meaning.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "physics/euler_angles.hpp"
#include "physics/invariants.hpp"
#include "physics/observable_registry.hpp"
#include "physics/sampling.hpp"
#include "refusal_case.hpp"
#include "scene/scene.hpp"
#include "util/error.hpp"

namespace toptrace::scene {
namespace {

constexpr double kPi = std::numbers::pi;
const std::string kCone = "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n";
const std::string kSim = "[simulation]\nduration = 2.0\ntolerance = 1e-12\n";
const std::string kEulerAsym =
    "[body]\ninertia_tensor = [[2.0e-3, 1.0e-4, -5.0e-5], [1.0e-4, 3.0e-3, 2.0e-4], "
    "[-5.0e-5, 2.0e-4, 1.6e-3]]\nmass = 0.2\ncom = [0.01, -0.02, 0.05]\n";

std::string euler_initial(const std::string& extra = "") {
  return "[initial]\nmotion = \"euler\"\ntheta = \"30 deg\"\nphi = \"50 deg\"\npsi = \"-20 deg\"\n"
         "theta_dot = 0.4\nphi_dot = \"1.5 rev/s\"\npsi_dot = \"9 rev/s\"\n" +
         extra;
}

// "[a, b, c]" with every digit, so the vector reads back exactly.
std::string exact(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
  return text;
}

std::string message_of(const std::string& text) {
  try {
    parse_scene(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

TEST(EulerStart, SetsRotationAndOmegaByTheTextbookConvention) {
  const Scene s = parse_scene(kCone + euler_initial() + kSim, "e.toml");
  EXPECT_EQ(s.motion, Motion::Euler);
  EXPECT_EQ(motion_name(s.motion), "euler");
  EXPECT_EQ(s.gravity.k, Eigen::Vector3d::UnitZ());  // set: the frame's e3 is k
  const double th = kPi / 6, ph = 50 * kPi / 180, ps = -20 * kPi / 180;
  // Rz(φ) Rx(θ) Rz(ψ), composed here from the elementary rotations, not from (6.3).
  const auto Rz = [](double a) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
  };
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_LT((s.initial.R - Rz(ph) * Rx * Rz(ps)).cwiseAbs().maxCoeff(), 1e-15);
  const double td = 0.4, pd = 3 * kPi, sd = 18 * kPi;
  const Eigen::Vector3d omega(pd * std::sin(th) * std::sin(ps) + td * std::cos(ps),
                              pd * std::sin(th) * std::cos(ps) - td * std::sin(ps),
                              pd * std::cos(th) + sd);  // the Ω(0), body axes
  EXPECT_LT((s.initial.omega - omega).cwiseAbs().maxCoeff(), 1e-13);
  // φ and ψ default to 0; any body may be started so.
  const Scene plain =
      parse_scene(kEulerAsym +
                      "[initial]\nmotion = \"euler\"\ntheta = 0.5\ntheta_dot = 0\nphi_dot = 1\n"
                      "psi_dot = 2\n" +
                      kSim,
                  "p.toml");
  EXPECT_LT((plain.initial.R - physics::rotation_from_euler({0, 0.5, 0})).norm(), 1e-15);
}

// θ, φ̇, ψ̇ (and θ̇, φ, ψ) of the sample at t = 0 are the ones the scene gave.
TEST(EulerStart, ReadsBackTheGivenAnglesAndRatesAtTheStart) {
  for (const std::string& body : {kCone, kEulerAsym}) {
    const Scene s = parse_scene(body + euler_initial() + kSim, "e.toml");
    const physics::Model m = physics::make_model(s.body, s.gravity);
    std::vector<std::size_t> cols;
    for (const char* n : {"theta", "phi", "psi", "theta_dot", "phi_dot", "psi_dot"})
      cols.push_back(*physics::find_observable(n));
    physics::ObservableReader reader(m, s.initial, cols);
    std::vector<double> v;
    reader.read(0, s.initial, v);
    EXPECT_NEAR(v[0], kPi / 6, 1e-14);
    EXPECT_NEAR(v[1], 50 * kPi / 180, 1e-14);
    EXPECT_NEAR(v[2], -20 * kPi / 180, 1e-14);
    EXPECT_NEAR(v[3], 0.4, 1e-13);
    EXPECT_NEAR(v[4], 3 * kPi, 1e-12);
    EXPECT_NEAR(v[5], 18 * kPi, 1e-12);
  }
}

// The hand-made start of the issue: R(0) = 1, k = R_E(0)ᵀ e3 typed to 17 digits, the same Ω(0).
// Relative to k both are one motion: K = Rᵀk and Ω agree along the run (adaptive at 1e-12, so
// to ~1e-9 over 2 s), and so do θ, φ̇, ψ̇ about k.
TEST(EulerStart, SameMotionRelativeToKAsOmegaWithATiltedK) {
  for (const std::string& body : {kCone, kEulerAsym}) {
    SCOPED_TRACE(body);
    const Scene e = parse_scene(body + euler_initial() + kSim, "e.toml");
    const Eigen::Vector3d k = e.initial.R.transpose() * Eigen::Vector3d::UnitZ();
    const std::string hand = body + "[gravity]\nk = " + exact(k) +
                             "\n[initial]\nomega = " + exact(e.initial.omega) + "\n" + kSim;
    const Scene o = parse_scene(hand, "o.toml");
    EXPECT_EQ(o.initial.R, Eigen::Matrix3d::Identity());
    const physics::Model me = physics::make_model(e.body, e.gravity);
    const physics::Model mo = physics::make_model(o.body, o.gravity);
    auto ie = physics::make_integrator(me, e.initial, e.simulation.integrator);
    auto io = physics::make_integrator(mo, o.initial, o.simulation.integrator);
    std::vector<double> times;
    for (int i = 0; i <= 200; ++i) times.push_back(0.01 * i);
    const auto se = physics::sample_at(*ie, times), so = physics::sample_at(*io, times);
    std::vector<std::size_t> cols;
    for (const char* n : {"theta", "theta_dot", "phi_dot", "psi_dot", "energy"})
      cols.push_back(*physics::find_observable(n));
    physics::ObservableReader re(me, e.initial, cols), ro(mo, o.initial, cols);
    std::vector<double> ve, vo;
    double worst_K = 0, worst_omega = 0, worst_angles = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      worst_K = std::max(
          worst_K, (se[i].R.transpose() * me.k - so[i].R.transpose() * mo.k).cwiseAbs().maxCoeff());
      worst_omega = std::max(
          worst_omega, (se[i].omega - so[i].omega).cwiseAbs().maxCoeff() / e.initial.omega.norm());
      re.read(times[i], se[i], ve);
      ro.read(times[i], so[i], vo);
      for (std::size_t c = 0; c < ve.size(); ++c)
        worst_angles =
            std::max(worst_angles, std::abs(ve[c] - vo[c]) / std::max(1.0, std::abs(ve[c])));
    }
    EXPECT_LT(worst_K, 1e-9);
    EXPECT_LT(worst_omega, 1e-9);
    EXPECT_LT(worst_angles, 1e-8);
  }
}

TEST(EulerStart, Refusals) {
  const std::vector<Refusal> cases = {
      {"euler_contradicting_k",
       kCone + "[gravity]\nk = [0, 1, 0]\n" + euler_initial() + kSim,
       "k = [0, 1, 0]",
       "gravity.k",
       {"motion \"euler\" needs k = [0, 0, 1]", "e3 is k", "expected k = [0, 0, 1] or no k"}},
      {"euler_missing_theta",
       kCone + "[initial]\nmotion = \"euler\"\ntheta_dot = 0\nphi_dot = 0\npsi_dot = 1\n" + kSim,
       "[initial]",
       "initial.theta",
       {"missing required key 'theta'"}},
      {"euler_missing_phi_dot",
       kCone + "[initial]\nmotion = \"euler\"\ntheta = 0.5\ntheta_dot = 0\npsi_dot = 1\n" + kSim,
       "[initial]",
       "initial.phi_dot",
       {"missing required key 'phi_dot'"}},
      {"euler_theta_in_rad_meant_deg",
       kCone +
           "[initial]\nmotion = \"euler\"\ntheta = 30\ntheta_dot = 0\nphi_dot = 0\n"
           "psi_dot = 1\n" +
           kSim,
       "theta = 30",
       "initial.theta",
       {"expected 0 <= theta <= 180 deg", "write \"30 deg\""}},
      {"euler_with_preset_parameter",
       kCone + euler_initial("omega3 = 3\n") + kSim,
       "omega3",
       "initial.omega3",
       {"not a parameter of motion \"euler\"", "theta, phi, psi, theta_dot"}},
      {"awakened_with_euler_parameter",
       kCone + "[initial]\nmotion = \"awakened\"\npsi_dot = 10\ntheta_dot = 0.2\ntheta = 0.3\n" +
           kSim,
       "theta = 0.3",
       "initial.theta",
       {"not a parameter of motion \"awakened\""}},
  };
  for (const Refusal& c : cases) {
    SCOPED_TRACE(c.name);
    expect_refused(c);
  }
}

// "Did you mean" proposes only keys the input could be a misspelling of, among those the chosen
// motion reads: phi_dot is not psi_dot misspelt, nor theta theta_dot; both are named where two
// are equally near.
TEST(EulerStart, DidYouMeanNeverProposesAKeyOfAnotherMeaning) {
  const std::string awakened = "[initial]\nmotion = \"awakened\"\npsi_dot = 10\n";
  // A real word of another meaning: no suggestion at all (the list still says what is known).
  std::string m = message_of(kCone + awakened + "theta_rate = 0.2\n" + kSim);
  EXPECT_NE(m.find("unknown key 'theta_rate'"), std::string::npos) << m;
  m = message_of(kCone + "[initial]\nmotion = \"sleeping\"\nomega_3 = 3\n" + kSim);
  EXPECT_NE(m.find("did you mean 'omega3'?"), std::string::npos) << m;  // the same words
  m = message_of(kCone + awakened + "theta_dto = 0.2\n" + kSim);
  EXPECT_NE(m.find("did you mean 'theta_dot'?"), std::string::npos) << m;
  m = message_of(kCone + awakened + "thetadot = 0.2\n" + kSim);
  EXPECT_NE(m.find("did you mean 'theta_dot'?"), std::string::npos) << m;
  // Of the keys this motion reads only: psi_dto is psi_dot for the awakened top.
  m = message_of(kCone + "[initial]\nmotion = \"awakened\"\ntheta_dot = 0.2\npsi_dto = 1\n" + kSim);
  EXPECT_NE(m.find("did you mean 'psi_dot'?"), std::string::npos) << m;
  // Two equally near: both named.
  m = message_of(kCone + euler_initial("pi_dot = 1\n") + kSim);
  EXPECT_NE(m.find("did you mean 'phi_dot' or 'psi_dot'?"), std::string::npos) << m;
  // Names of another meaning: theta (an angle) for theta_dot, phi_dot for psi_dot, omega2 for
  // omega3, chi_dot for phi_dot.
  for (const std::string& text : {kCone + "[initial]\nmotion = \"sleeping\"\nomega2 = 3\n" + kSim,
                                  kCone + euler_initial("chi_dot = 1\n") + kSim}) {
    m = message_of(text);
    EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
    EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
  }
  // With omega = [..] only omega and motion make sense: no motion's parameter is proposed.
  m = message_of(kCone + "[initial]\nomega = [0, 0, 3]\nthetadot = 1\n" + kSim);
  EXPECT_NE(m.find("unknown key 'thetadot'"), std::string::npos) << m;
  EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
  // A known key of another motion is refused as such, never "corrected".
  m = message_of(kCone + awakened + "phi_dot = 1\n" + kSim);
  EXPECT_NE(m.find("'phi_dot', which is not a parameter of motion \"awakened\""), std::string::npos)
      << m;
  EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
}

// [view.camera].about = "k": azimuth about k, elevation above the plane ⟂ k, k up, target along
// k — one key instead of a hand-computed position.
TEST(CameraAboutK, OrbitsAboutK) {
  const std::string k = "[gravity]\nk = [0.0, 0.3420201433256687, 0.9396926207859084]\n";
  const std::string omega = "[initial]\nomega = [0, 0, 30]\n";
  const Scene s = parse_scene(
      kCone + k + omega + kSim + "[view.camera]\nabout = \"k\"\nelevation = \"90 deg\"\n",
      "c.toml");
  const options::CameraOptions& c = s.rendering.view.camera;
  const glm::dvec3 kk(0.0, 0.3420201433256687, 0.9396926207859084);
  EXPECT_LT(glm::length(c.up - kk), 1e-15);
  EXPECT_LT(glm::length(c.target - 0.22 * kk), 1e-15);
  EXPECT_LT(glm::length(c.orbit_frame[2] - kk), 1e-15);  // its third axis is k
  const Scene level = parse_scene(
      kCone + k + omega + kSim + "[view.camera]\nabout = \"k\"\nelevation = 0\nazimuth = 1.0\n",
      "c.toml");
  const glm::dmat3 f = level.rendering.view.camera.orbit_frame;
  EXPECT_NEAR(glm::dot(f[0], kk), 0.0, 1e-15);  // azimuth measured in the plane ⟂ k
  EXPECT_NEAR(glm::dot(f[1], kk), 0.0, 1e-15);
  // The default (and about = "e3") stays the lab frame.
  const Scene plain =
      parse_scene(kCone + k + omega + kSim + "[view.camera]\nabout = \"e3\"\n", "c.toml");
  EXPECT_EQ(plain.rendering.view.camera.orbit_frame, glm::dmat3(1.0));
  EXPECT_EQ(plain.rendering.view.camera.up, glm::dvec3(0, 0, 1));
  // A position is no orbit; a wrong value names the choices.
  expect_refused({"about_with_position",
                  kCone + omega + kSim + "[view.camera]\nabout = \"k\"\nposition = [3, 0, 1]\n",
                  "about",
                  "view.camera.about",
                  {"found both 'position' and 'about'"}});
  expect_refused({"about_unknown",
                  kCone + omega + kSim + "[view.camera]\nabout = \"K\"\n",
                  "about",
                  "view.camera.about",
                  {"\"e3\", \"k\""}});
}

TEST(TraceKeys, AxisAndBounds) {
  const std::string omega = "[initial]\nomega = [0, 0, 30]\n";
  const Scene s =
      parse_scene(kCone + omega + kSim + "[view.trace]\naxis = \"R1\"\nbounds = true\n", "t.toml");
  EXPECT_EQ(s.rendering.view.trace.axis, options::TraceAxis::R1);
  EXPECT_TRUE(s.rendering.view.trace.bounds);
  const Scene d = parse_scene(kCone + omega + kSim, "t.toml");
  EXPECT_EQ(d.rendering.view.trace.axis, options::TraceAxis::Automatic);
  EXPECT_FALSE(d.rendering.view.trace.bounds);
  expect_refused({"axis_unknown",
                  kCone + omega + kSim + "[view.trace]\naxis = \"R4\"\n",
                  "axis",
                  "view.trace.axis",
                  {"\"R1\", \"R2\", \"R3\", \"com\""}});
  expect_refused({"axis_com_without_com",
                  "[body]\ninertia = [1e-3, 1e-3, 2e-4]\nmass = 0.1\ncom = [0, 0, 0]\n" + omega +
                      kSim + "[view.trace]\naxis = \"com\"\n",
                  "axis",
                  "view.trace.axis",
                  {"centre of mass is the fixed point"}});
  expect_refused({"bounds_not_bool",
                  kCone + omega + kSim + "[view.trace]\nbounds = \"yes\"\n",
                  "bounds",
                  "view.trace.bounds",
                  {"expected true or false"}});
}

}  // namespace
}  // namespace toptrace::scene
