// Every refusal names the file, the line, the key path, what was found and what was expected.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "refusal_case.hpp"

namespace toptrace::scene {
namespace {

const std::string kRefuseCone = "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n";
const std::string kOmega = "[initial]\nomega = [0.2, 0.0, 66.76]\n";
const std::string kRefuseSim = "[simulation]\nduration = 5.0\n";
const std::string kRefuseAsym =
    "[body]\ninertia = [2e-3, 3e-3, 4e-3]\nmass = 0.1\ncom = [0.01, 0, 0.05]\n";

class SceneRefuse : public ::testing::TestWithParam<Refusal> {};

TEST_P(SceneRefuse, NamesFileLineKeyAndExpectation) {
  expect_refused(GetParam());
}

std::vector<Refusal> scene_refusals() {
  return {
      // TOML syntax
      {"syntax_unclosed_header", "[body\ncone = 1\n", "", "", {"TOML syntax error"}},
      {"syntax_duplicate_key",
       kRefuseCone + kOmega + "[simulation]\nduration = 5\nduration = 6\n",
       "duration = 6",
       "",
       {"TOML syntax error"}},
      {"syntax_unterminated_string",
       "title = \"top\n" + kRefuseCone,
       "",
       "",
       {"TOML syntax error"}},
      // wrong types
      {"type_string_for_mass",
       "[body]\ncone = { mass = \"heavy\", height = 0.12, radius = 0.06 }\n" + kOmega + kRefuseSim,
       "cone",
       "body.cone.mass",
       {"found the string \"heavy\"", "does not start with a number", "expected a mass"}},
      {"type_number_for_vector",
       kRefuseCone + "[initial]\nomega = 5\n" + kRefuseSim,
       "omega = 5",
       "initial.omega",
       {"found the integer 5", "expected an array of 3 numbers"}},
      {"type_short_vector",
       kRefuseCone + "[initial]\nomega = [1, 2]\n" + kRefuseSim,
       "omega = [1, 2]",
       "initial.omega",
       {"found an array of 2 elements", "expected an array of 3 numbers"}},
      {"type_bool_for_duration",
       kRefuseCone + kOmega + "[simulation]\nduration = true\n",
       "duration = true",
       "simulation.duration",
       {"found true", "expected a time"}},
      {"type_number_for_table",
       "body = 5\n" + kOmega + kRefuseSim,
       "body = 5",
       "body",
       {"found the integer 5", "expected a table"}},
      {"type_title_not_string",
       "title = 3\n" + kRefuseCone + kOmega + kRefuseSim,
       "title = 3",
       "title",
       {"found the integer 3", "expected a string"}},
      {"type_matrix_row",
       "[body]\ninertia_tensor = [[1e-3, 0, 0], [0, 1e-3], [0, 0, 1e-3]]\n"
       "mass = 0.1\ncom = [0, 0, 0.01]\n" +
           kOmega + kRefuseSim,
       "inertia_tensor",
       "body.inertia_tensor[1]",
       {"expected a row of 3 numbers"}},
      // missing keys and tables
      {"missing_body", kOmega + kRefuseSim, "", "body", {"missing required table [body]"}},
      {"missing_initial",
       kRefuseCone + kRefuseSim,
       "",
       "initial",
       {"missing required table [initial]"}},
      {"missing_simulation",
       kRefuseCone + kOmega,
       "",
       "simulation",
       {"missing required table [simulation]"}},
      {"missing_duration",
       kRefuseCone + kOmega + "[simulation]\nintegrator = \"rk4\"\n",
       "[simulation]",
       "simulation.duration",
       {"missing required key 'duration'", "expected a time"}},
      {"missing_cone_height",
       "[body]\ncone = { mass = 0.1, radius = 0.06 }\n" + kOmega + kRefuseSim,
       "cone",
       "body.cone.height",
       {"missing required key 'height'"}},
      {"missing_mass",
       "[body]\ninertia = [1e-3, 1e-3, 1e-3]\ncom = [0, 0, 0.01]\n" + kOmega + kRefuseSim,
       "[body]",
       "body.mass",
       {"missing required key 'mass'"}},
      {"missing_com",
       "[body]\ninertia = [1e-3, 1e-3, 1e-3]\nmass = 0.1\n" + kOmega + kRefuseSim,
       "[body]",
       "body.com",
       {"missing required key 'com'"}},
      {"missing_body_description",
       "[body]\nmass = 0.1\n" + kOmega + kRefuseSim,
       "[body]",
       "body",
       {"expected cone = { mass, height, radius }, or inertia"}},
      {"missing_omega_and_motion",
       kRefuseCone + "[initial]\n" + kRefuseSim,
       "[initial]",
       "initial.omega",
       {"missing required key 'omega'", "motion = one of \"sleeping\", \"awakened\""}},
      // contradictions in the body
      {"both_cone_and_inertia",
       kRefuseCone + "inertia = [1e-3, 1e-3, 1e-3]\n" + kOmega + kRefuseSim,
       "inertia =",
       "body.inertia",
       {"found both 'cone' and 'inertia'"}},
      {"both_inertia_forms",
       "[body]\ninertia = [1e-3, 1e-3, 1e-3]\ninertia_tensor = [[1e-3, 0, 0], [0, 1e-3, 0], "
       "[0, 0, 1e-3]]\nmass = 0.1\ncom = [0, 0, 0.01]\n" +
           kOmega + kRefuseSim,
       "inertia_tensor",
       "body.inertia_tensor",
       {"found both 'inertia' and 'inertia_tensor'"}},
      // non-positive sizes
      {"negative_mass",
       "[body]\ncone = { mass = -0.1, height = 0.12, radius = 0.06 }\n" + kOmega + kRefuseSim,
       "cone",
       "body.cone.mass",
       {"found -0.1", "expected a positive mass"}},
      {"zero_height",
       "[body]\ncone = { mass = 0.1, height = 0, radius = 0.06 }\n" + kOmega + kRefuseSim,
       "cone",
       "body.cone.height",
       {"found 0", "expected a positive height"}},
      {"negative_radius_with_unit",
       "[body]\ncone = { mass = 0.1, height = 0.12, radius = \"-6 cm\" }\n" + kOmega + kRefuseSim,
       "cone",
       "body.cone.radius",
       {"found -0.06", "expected a positive radius"}},
      {"zero_general_mass",
       "[body]\ninertia = [1e-3, 1e-3, 1e-3]\nmass = 0\ncom = [0, 0, 0.01]\n" + kOmega + kRefuseSim,
       "mass = 0",
       "body.mass",
       {"found 0", "expected a positive mass"}},
      // inertia that no body has
      {"tensor_not_symmetric",
       "[body]\ninertia_tensor = [[1e-3, 1e-4, 0], [0, 1e-3, 0], [0, 0, 1e-3]]\nmass = 0.1\n"
       "com = [0, 0, 0.01]\n" +
           kOmega + kRefuseSim,
       "inertia_tensor",
       "body.inertia_tensor",
       {"not symmetric", "[0][1] = 0.0001 but [1][0] = 0"}},
      {"tensor_not_positive_definite",
       "[body]\ninertia_tensor = [[1e-3, 0, 0], [0, 1e-3, 0], [0, 0, -1e-3]]\nmass = 0.1\n"
       "com = [0, 0, 0.01]\n" +
           kOmega + kRefuseSim,
       "inertia_tensor",
       "body.inertia_tensor",
       {"expected a positive definite tensor"}},
      {"principal_moments_not_positive",
       "[body]\ninertia = [1e-3, 0, 1e-3]\nmass = 0.1\ncom = [0, 0, 0.01]\n" + kOmega + kRefuseSim,
       "inertia =",
       "body.inertia",
       {"expected three positive moments"}},
      {"principal_moments_break_triangle",
       "[body]\ninertia = [1e-4, 1e-4, 5e-4]\nmass = 0.1\ncom = [0, 0, 0.01]\n" + kOmega +
           kRefuseSim,
       "inertia =",
       "body.inertia",
       {"I1 + I2 = 0.0002 < I3 = 0.0005", "no real body"}},
      {"tensor_breaks_triangle",
       "[body]\ninertia_tensor = [[1e-4, 0, 0], [0, 1e-4, 0], [0, 0, 3e-4]]\nmass = 0.1\n"
       "com = [0, 0, 0.01]\n" +
           kOmega + kRefuseSim,
       "inertia_tensor",
       "body.inertia_tensor",
       {"no real body", "I1 + I2 >= I3"}},
      {"inertia_too_small_for_com",
       "[body]\ninertia = [1e-4, 1e-4, 1e-4]\nmass = 1\ncom = [0, 0, 0.5]\n" + kOmega + kRefuseSim,
       "inertia =",
       "body.inertia",
       {"inertia about the centre of mass", "no real body"}},
      // vectors
      {"zero_k",
       kRefuseCone + "[gravity]\nk = [0, 0, 0]\n" + kOmega + kRefuseSim,
       "k = [0, 0, 0]",
       "gravity.k",
       {"found the zero vector", "expected a unit vector"}},
      {"k_not_unit",
       kRefuseCone + "[gravity]\nk = [0, 0, 2]\n" + kOmega + kRefuseSim,
       "k = [0, 0, 2]",
       "gravity.k",
       {"found a vector of length 2", "within 1e-06 of 1", "[0, 0, 1]"}},
      {"k_slightly_off_unit",
       kRefuseCone + "[gravity]\nk = [0, 0, 1.00001]\n" + kOmega + kRefuseSim,
       "k = [",
       "gravity.k",
       {"length 1.00001"}},
      // non-finite numbers
      {"nan_g",
       kRefuseCone + "[gravity]\ng = nan\n" + kOmega + kRefuseSim,
       "g = nan",
       "gravity.g",
       {"found the number nan", "expected a finite number"}},
      {"inf_in_omega",
       kRefuseCone + "[initial]\nomega = [0, inf, 0]\n" + kRefuseSim,
       "omega =",
       "initial.omega[1]",
       {"found the number inf", "expected a finite number"}},
      {"negative_g",
       kRefuseCone + "[gravity]\ng = -9.8\n" + kOmega + kRefuseSim,
       "g = -9.8",
       "gravity.g",
       {"found -9.8", "expected 0 <= g <= 1000"}},
      // units
      {"unknown_unit",
       kRefuseCone +
           "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/sec\"\n"
           "theta_dot = 0.2\n" +
           kRefuseSim,
       "psi_dot",
       "initial.psi_dot",
       {"unknown unit 'rev/sec'", "did you mean 'rev/s'", "expected an angular velocity"}},
      {"unit_of_wrong_quantity",
       kRefuseCone + kOmega + "[simulation]\nduration = \"5 rad/s\"\n",
       "duration =",
       "simulation.duration",
       {"'rad/s' is a unit of an angular velocity", "expected a time"}},
      // simulation limits
      {"duration_zero",
       kRefuseCone + kOmega + "[simulation]\nduration = 0\n",
       "duration = 0",
       "simulation.duration",
       {"found 0 s", "expected 0 < duration <= 3600 s"}},
      {"duration_too_long",
       kRefuseCone + kOmega +
           "[simulation]\nduration = \"2 min\"\nstep = 1e-7\n"
           "integrator = \"rk4\"\n",
       "step = 1e-7",
       "simulation.step",
       {"1200000000 steps", "at most 1000000000"}},
      {"duration_beyond_limit",
       kRefuseCone + kOmega + "[simulation]\nduration = 7200\n",
       "duration = 7200",
       "simulation.duration",
       {"found 7200 s", "<= 3600 s"}},
      {"dt_negative",
       kRefuseCone + kOmega + "[simulation]\nduration = 5\ndt = -0.01\n",
       "dt = -0.01",
       "simulation.dt",
       {"found -0.01 s", "expected 1e-06 s <= dt"}},
      {"dt_too_small",
       kRefuseCone + kOmega + "[simulation]\nduration = 5\ndt = 1e-7\n",
       "dt = 1e-7",
       "simulation.dt",
       {"found 1e-07 s"}},
      {"too_many_samples",
       kRefuseCone + kOmega + "[simulation]\nduration = 3600\ndt = 1e-5\n",
       "dt = 1e-5",
       "simulation.dt",
       {"360000001 samples", "at most 10000000"}},
      {"unknown_integrator",
       kRefuseCone + kOmega + "[simulation]\nduration = 5\nintegrator = \"rk45\"\n",
       "integrator",
       "simulation.integrator",
       {"found \"rk45\"", "did you mean \"rk4\""}},
      {"tolerance_out_of_range",
       kRefuseCone + kOmega + "[simulation]\nduration = 5\ntolerance = 0.1\n",
       "tolerance",
       "simulation.tolerance",
       {"found 0.1", "1e-14 <= tolerance <= 0.001"}},
      {"order_three",
       kRefuseCone + kOmega + "[simulation]\nduration = 5\norder = 3\n",
       "order = 3",
       "simulation.order",
       {"found 3", "expected 2 (Strang splitting) or 4"}},
      // unknown keys
      {"unknown_key_suggests",
       "[body]\ncone = { mas = 0.1, height = 0.12, radius = 0.06 }\n" + kOmega + kRefuseSim,
       "cone",
       "body.cone.mas",
       {"unknown key 'mas'", "did you mean 'mass'?"}},
      {"unknown_section_suggests",
       kRefuseCone + kOmega + "[simulaton]\nduration = 5\n",
       "[simulaton]",
       "simulaton",
       {"unknown key 'simulaton'", "did you mean 'simulation'?"}},
      // motion presets
      {"omega_and_motion",
       kRefuseCone + "[initial]\nomega = [0, 0, 1]\nmotion = \"sleeping\"\n" + kRefuseSim,
       "motion =",
       "initial.motion",
       {"found both 'omega' and 'motion'"}},
      {"unknown_motion",
       kRefuseCone + "[initial]\nmotion = \"awake\"\n" + kRefuseSim,
       "motion =",
       "initial.motion",
       {"found \"awake\"", "did you mean \"awakened\"?"}},
      {"awakened_missing_psi_dot",
       kRefuseCone + "[initial]\nmotion = \"awakened\"\ntheta_dot = 0.2\n" + kRefuseSim,
       "[initial]",
       "initial.psi_dot",
       {"missing required key 'psi_dot'"}},
      {"sleeping_missing_omega3",
       kRefuseCone + "[initial]\nmotion = \"sleeping\"\n" + kRefuseSim,
       "[initial]",
       "initial.omega3",
       {"missing required key 'omega3'"}},
      {"awakened_needs_lagrange_top",
       kRefuseAsym +
           "[initial]\nmotion = \"awakened\"\npsi_dot = 10\n"
           "theta_dot = 0.2\n" +
           kRefuseSim,
       "motion =",
       "initial.motion",
       {"needs a Lagrange top", "diag(I2, I2, I3)"}},
      {"awakened_contradicting_k",
       kRefuseCone +
           "[gravity]\nk = [0, 1, 0]\n[initial]\n"
           "motion = \"awakened\"\npsi_dot = 10\ntheta_dot = 0.2\n" +
           kRefuseSim,
       "k = [0, 1, 0]",
       "gravity.k",
       {"motion \"awakened\" needs k = [0, 0, 1]"}},
      {"horizontal_contradicting_k",
       kRefuseCone +
           "[gravity]\nk = [0, 0, 1]\n[initial]\n"
           "motion = \"horizontal\"\npsi_dot = 10\n" +
           kRefuseSim,
       "k = [0, 0, 1]",
       "gravity.k",
       {"motion \"horizontal\" needs k = [0, 1, 0]"}},
      {"horizontal_zero_spin",
       kRefuseCone + "[initial]\nmotion = \"horizontal\"\npsi_dot = 0\n" + kRefuseSim,
       "psi_dot = 0",
       "initial.psi_dot",
       {"found 0", "non-zero angular velocity"}},
      {"inclined_without_inclination",
       kRefuseCone + "[initial]\nmotion = \"inclined\"\ngamma = 2\n" + kRefuseSim,
       "motion =",
       "initial.motion",
       {"needs the inclination"}},
      {"inclined_k_out_of_plane",
       kRefuseCone +
           "[gravity]\nk = [0.6, 0, 0.8]\n[initial]\n"
           "motion = \"inclined\"\ngamma = 2\n" +
           kRefuseSim,
       "k = [0.6",
       "gravity.k",
       {"expected k = [0, k2, k3]"}},
      {"inclined_k_along_axis",
       kRefuseCone +
           "[gravity]\nk = [0, 0, -1]\n[initial]\n"
           "motion = \"inclined\"\ngamma = 2\n" +
           kRefuseSim,
       "k = [0, 0, -1]",
       "gravity.k",
       {"expects k2 != 0"}},
      {"inclined_both_inclinations",
       kRefuseCone +
           "[gravity]\nk = [0, 0.6, 0.8]\n[initial]\nmotion = \"inclined\"\ngamma = 2\n"
           "inclination = \"30 deg\"\n" +
           kRefuseSim,
       "inclination =",
       "initial.inclination",
       {"found both 'inclination' and [gravity].k"}},
      {"inclined_zero_inclination",
       kRefuseCone +
           "[initial]\nmotion = \"inclined\"\ngamma = 2\n"
           "inclination = \"0 deg\"\n" +
           kRefuseSim,
       "inclination =",
       "initial.inclination",
       {"strictly between 0 and 180 deg"}},
      {"inclined_missing_gamma",
       kRefuseCone +
           "[initial]\nmotion = \"inclined\"\n"
           "inclination = \"30 deg\"\n" +
           kRefuseSim,
       "[initial]",
       "initial.gamma",
       {"missing required key 'gamma'"}},
      {"foreign_preset_parameter",
       kRefuseCone +
           "[initial]\nmotion = \"sleeping\"\nomega3 = 100\n"
           "psi_dot = 10\n" +
           kRefuseSim,
       "psi_dot",
       "initial.psi_dot",
       {"not a parameter of motion \"sleeping\"", "omega3"}},
      {"preset_parameter_with_omega",
       kRefuseCone + "[initial]\nomega = [0, 0, 1]\ngamma = 2\n" + kRefuseSim,
       "gamma",
       "initial.gamma",
       {"with omega = [..]", "expected no preset parameters"}},
  };
}

INSTANTIATE_TEST_SUITE_P(Cases, SceneRefuse, ::testing::ValuesIn(scene_refusals()),
                         [](const ::testing::TestParamInfo<Refusal>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace toptrace::scene
