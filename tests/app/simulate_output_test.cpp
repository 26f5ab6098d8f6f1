// `toptrace simulate`: the CSV header, sample times and count, -o, and the JSON shape.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "csv_rows.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

using testing::Csv;
using testing::parse_csv;
constexpr const char* kHeader =
    "t,R11,R12,R13,R21,R22,R23,R31,R32,R33,Omega1,Omega2,Omega3,energy,k_dot_m";
// The cone of (an17) with the issue's Ω(0).
constexpr double kI2 = 918e-6, kI3 = 108e-6, kB = 9.8 * 0.1 * 0.09;
constexpr double kW1 = 0.2, kW3 = 66.76;

std::string cone_scene_text(const std::string& simulation_extra) {
  return "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n[gravity]\ng = 9.8\n"
         "[initial]\nomega = [0.2, 0.0, 66.76]\n[simulation]\nduration = 1.0\n"
         "tolerance = 1e-10\n" +
         simulation_extra;
}

class SimulateOutput : public ::testing::Test {
 protected:
  TempDir dir{"simulate_output"};
  std::string scene = dir.write("top.toml", cone_scene_text("")).string();
};

TEST_F(SimulateOutput, CsvHeaderTimesAndFirstRow) {
  const RunResult r = run_toptrace("simulate " + scene + " --dt 0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = parse_csv(r.out);
  EXPECT_EQ(csv.header, kHeader);
  ASSERT_EQ(csv.rows.size(), 11u);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    ASSERT_EQ(csv.rows[i].size(), 15u) << i;
    EXPECT_DOUBLE_EQ(csv.rows[i][0], 0.1 * static_cast<double>(i));
  }
  const std::vector<double>& r0 = csv.rows[0];
  for (int k = 0; k < 9; ++k) EXPECT_EQ(r0[1 + k], k % 4 == 0 ? 1.0 : 0.0) << k;  // R(0) = 1
  EXPECT_EQ(r0[10], kW1);
  EXPECT_EQ(r0[11], 0.0);
  EXPECT_EQ(r0[12], kW3);
  // (hb13) at t = 0 with K = k = e3 = z(0): E = ½ Ωᵀ I Ω + b, (k, m) = I3 Ω3.
  EXPECT_NEAR(r0[13], 0.5 * (kI2 * kW1 * kW1 + kI3 * kW3 * kW3) + kB, 1e-15);
  EXPECT_NEAR(r0[14], kI3 * kW3, 1e-17);
  // The invariants stay put (adaptive, tolerance 1e-10) and the last row has moved.
  for (const auto& row : csv.rows) {
    EXPECT_NEAR(row[13], r0[13], 1e-8 * r0[13]);
    EXPECT_NEAR(row[14], r0[14], 1e-8 * r0[14]);
  }
  EXPECT_GT(std::abs(csv.rows.back()[1] - 1.0), 1e-3);
  EXPECT_NE(r.err.find("invariant drift over 11 samples"), std::string::npos) << r.err;
}

TEST_F(SimulateOutput, SampleCountFollowsDtAndDuration) {
  const auto rows = [&](const std::string& args) {
    const RunResult r = run_toptrace("simulate " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return parse_csv(r.out).rows;
  };
  EXPECT_EQ(rows(scene).size(), 101u);  // default dt = 0.01 s
  EXPECT_EQ(rows(scene + " --dt 0.1 --duration 0.5").size(), 6u);
  const auto uneven = rows(scene + " --dt 0.3");  // 0, 0.3, 0.6, 0.9 <= 1
  ASSERT_EQ(uneven.size(), 4u);
  EXPECT_DOUBLE_EQ(uneven.back()[0], 0.9);
  const std::string with_dt = dir.write("dt.toml", cone_scene_text("dt = \"250 ms\"\n")).string();
  EXPECT_EQ(rows(with_dt).size(), 5u);                // the scene's dt
  EXPECT_EQ(rows(with_dt + " --dt 0.5").size(), 3u);  // --dt wins
}

TEST_F(SimulateOutput, OutputFileIsWrittenWholeAndMatchesStdout) {
  const std::filesystem::path file = dir.path() / "samples.csv";
  const RunResult to_file = run_toptrace("simulate " + scene + " --dt 0.1 -o " + file.string());
  ASSERT_EQ(to_file.exit_code, 0) << to_file.err;
  EXPECT_EQ(to_file.out, "");
  const RunResult to_stdout = run_toptrace("simulate " + scene + " --dt 0.1");
  EXPECT_EQ(read_file(file), to_stdout.out);  // same scene, same bytes
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
        << "left behind: " << entry.path();
}

TEST_F(SimulateOutput, OutputIntoMissingFolderIsBadInput) {
  const std::filesystem::path file = dir.path() / "no" / "such" / "samples.csv";
  const RunResult r = run_toptrace("simulate " + scene + " -o " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("-o: cannot create"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST_F(SimulateOutput, JsonHasTheDocumentedShapeAndTheCsvNumbers) {
  const RunResult json_run = run_toptrace("simulate " + scene + " --dt 0.1 --format json");
  ASSERT_EQ(json_run.exit_code, 0) << json_run.err;
  const nlohmann::json doc = nlohmann::json::parse(json_run.out);
  ASSERT_TRUE(doc.is_object());
  EXPECT_EQ(doc.at("scene"), scene);
  EXPECT_EQ(doc.at("title"), "top");
  EXPECT_EQ(doc.at("motion"), "custom");
  EXPECT_EQ(doc.at("integrator"), "adaptive");
  EXPECT_EQ(doc.at("dt"), 0.1);
  EXPECT_EQ(doc.at("duration"), 1.0);
  std::string columns;
  for (const nlohmann::json& c : doc.at("columns")) {
    if (!columns.empty()) columns += ',';
    columns += c.get<std::string>();
  }
  EXPECT_EQ(columns, kHeader);

  const Csv csv = parse_csv(run_toptrace("simulate " + scene + " --dt 0.1").out);
  const nlohmann::json& rows = doc.at("rows");
  ASSERT_EQ(rows.size(), csv.rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 15u);
    for (std::size_t j = 0; j < 15; ++j) EXPECT_EQ(rows[i][j].get<double>(), csv.rows[i][j]);
  }
  const nlohmann::json& drift = doc.at("drift");
  for (const char* key :
       {"energy_rel", "k_dot_m_abs", "K_norm_abs", "orthogonality", "omega3_abs"}) {
    ASSERT_TRUE(drift.at(key).is_number()) << key;
    EXPECT_GE(drift.at(key).get<double>(), 0.0) << key;
    EXPECT_LT(drift.at(key).get<double>(), 1e-6) << key;
  }
}

// --columns: the header is exactly the names given, in that order, with the values of each; a
// textbook start reads back as given at t = 0 (θ = 30°, φ̇ = 0.5 rev/s, ψ̇ = 12 rev/s).
TEST_F(SimulateOutput, ColumnsAreTheNamesGivenInTheirOrder) {
  const std::string euler =
      dir.write("euler.toml",
                "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n[initial]\n"
                "motion = \"euler\"\ntheta = \"30 deg\"\ntheta_dot = 0.1\nphi_dot = \"0.5 rev/s\"\n"
                "psi_dot = \"12 rev/s\"\n[simulation]\nduration = 1.0\ntolerance = 1e-12\n")
          .string();
  const RunResult r = run_toptrace("simulate " + euler +
                                   " --dt 0.25 --columns psi_dot,t,theta,phi_dot,energy_error,R33");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = parse_csv(r.out);
  EXPECT_EQ(csv.header, "psi_dot,t,theta,phi_dot,energy_error,R33");
  ASSERT_EQ(csv.rows.size(), 5u);
  const std::vector<double>& r0 = csv.rows[0];
  ASSERT_EQ(r0.size(), 6u);
  constexpr double kPi = 3.14159265358979323846;
  EXPECT_NEAR(r0[0], 24 * kPi, 1e-11);
  EXPECT_EQ(r0[1], 0.0);
  EXPECT_NEAR(r0[2], kPi / 6, 1e-15);
  EXPECT_NEAR(r0[3], kPi, 1e-12);
  EXPECT_EQ(r0[4], 0.0);
  EXPECT_NEAR(r0[5], std::cos(kPi / 6), 1e-15);
  for (const auto& row : csv.rows) EXPECT_LT(row[4], 1e-9);  // tolerance 1e-12
  // The same columns in JSON; spaces after the commas are fine.
  const RunResult j =
      run_toptrace("simulate " + euler + " --dt 0.25 --format json --columns \"t, theta_dot\"");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc.at("columns"), (nlohmann::json{"t", "theta_dot"}));
  EXPECT_NEAR(doc.at("rows")[0][1].get<double>(), 0.1, 1e-14);
  // Without --columns the header is the default one, byte for byte.
  EXPECT_EQ(parse_csv(run_toptrace("simulate " + euler + " --dt 0.5").out).header, kHeader);
}

TEST_F(SimulateOutput, BadColumnsAreBadInputNamingTheColumn) {
  struct Case {
    std::string list, says;
  };
  for (const Case& c : {Case{"t,tehta", "--columns: found 'tehta' (did you mean 'theta'?)"},
                        Case{"t,omega1", "did you mean 'Omega1'?"},
                        Case{"t,theta,t", "found 't' twice"}, Case{"t,,theta", "found ''"}}) {
    const RunResult r = run_toptrace("simulate " + scene + " --columns '" + c.list + "'");
    EXPECT_EQ(r.exit_code, 2) << c.list << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << c.list;  // refused before anything is written
  }
  const RunResult r = run_toptrace("simulate " + scene + " --columns t,psi_dto");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected comma-separated names from: t, theta, phi, psi, theta_dot"),
            std::string::npos)
      << r.err;
}

// The drift summary reports |ΔΩ3| only where Ω3 is an invariant.
TEST_F(SimulateOutput, DriftSaysWhenOmega3IsNoInvariant) {
  const std::string asym =
      dir.write("asym.toml",
                "[body]\ninertia = [2e-3, 3e-3, 1.6e-3]\nmass = 0.2\ncom = [0.01, -0.02, 0.05]\n"
                "[initial]\nomega = [1.5, -0.8, 25.0]\n[simulation]\nduration = 0.5\n")
          .string();
  const RunResult a = run_toptrace("simulate " + asym + " --format json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.err.find("Omega3 is not an invariant of this body"), std::string::npos) << a.err;
  EXPECT_FALSE(nlohmann::json::parse(a.out).at("drift").at("omega3_invariant").get<bool>());
  const RunResult top = run_toptrace("simulate " + scene + " --format json");
  EXPECT_NE(top.err.find("max |dOmega3|"), std::string::npos) << top.err;
  EXPECT_TRUE(nlohmann::json::parse(top.out).at("drift").at("omega3_invariant").get<bool>());
}

// --events: the header exactly, events in time order, the same in JSON; refused with samples'
// flags and unknown rules (exit 2, naming the flag).
TEST_F(SimulateOutput, EventsHaveTheirHeaderAndTheirJson) {
  const RunResult r =
      run_toptrace("simulate " + scene + " --events turning:theta,crossing:Omega2 --duration 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t newline = r.out.find('\n');
  ASSERT_NE(newline, std::string::npos);
  EXPECT_EQ(r.out.substr(0, newline), "t,event,observable,value");
  std::vector<std::string> lines;
  for (std::size_t at = newline + 1; at < r.out.size();) {
    const std::size_t end = r.out.find('\n', at);
    lines.push_back(r.out.substr(at, end - at));
    at = end + 1;
  }
  ASSERT_GE(lines.size(), 4u);
  double t_prev = 0;
  bool max = false, min = false, crossing = false;
  for (const std::string& line : lines) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
    ASSERT_NE(c, std::string::npos) << line;
    const double t = std::stod(line.substr(0, a));
    const std::string event = line.substr(a + 1, b - a - 1), name = line.substr(b + 1, c - b - 1);
    EXPECT_GT(t, t_prev) << line;
    EXPECT_LE(t, 2.0) << line;
    t_prev = t;
    if (name == "theta") {
      EXPECT_TRUE(event == "max" || event == "min") << line;
      max = max || event == "max";
      min = min || event == "min";
    } else {
      EXPECT_EQ(name, "Omega2") << line;
      EXPECT_EQ(event, "crossing") << line;
      EXPECT_LT(std::abs(std::stod(line.substr(c + 1))), 1e-9) << line;
      crossing = true;
    }
  }
  EXPECT_TRUE(max && min && crossing);
  EXPECT_NE(r.err.find(std::to_string(lines.size()) + " events over 2 s"), std::string::npos)
      << r.err;

  const RunResult j = run_toptrace(
      "simulate " + scene + " --events turning:theta,crossing:Omega2 --duration 2 --format json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["columns"], nlohmann::json::parse(R"(["t","event","observable","value"])"));
  EXPECT_EQ(doc["rules"], nlohmann::json::parse(R"(["turning:theta","crossing:Omega2"])"));
  ASSERT_EQ(doc["events"].size(), lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const std::size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
    EXPECT_EQ(doc["events"][i]["t"].get<double>(), std::stod(line.substr(0, a))) << line;
    EXPECT_EQ(doc["events"][i]["event"], line.substr(a + 1, b - a - 1)) << line;
    EXPECT_EQ(doc["events"][i]["observable"], line.substr(b + 1, c - b - 1)) << line;
  }
}

TEST_F(SimulateOutput, EventsRefuseWhatIsNotOne) {
  const RunResult unknown = run_toptrace("simulate " + scene + " --events peak:theta");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(
      unknown.err.find("--events: found 'peak:theta', expected turning:NAME or crossing:NAME"),
      std::string::npos)
      << unknown.err;
  const RunResult no_rate = run_toptrace("simulate " + scene + " --events turning:energy");
  EXPECT_EQ(no_rate.exit_code, 2);
  EXPECT_NE(no_rate.err.find("no exact rate of energy"), std::string::npos) << no_rate.err;
  const RunResult twice =
      run_toptrace("simulate " + scene + " --events crossing:Omega1,crossing:Omega1");
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("found 'crossing:Omega1' twice"), std::string::npos) << twice.err;
  const RunResult columns =
      run_toptrace("simulate " + scene + " --events crossing:Omega1 --columns t,theta");
  EXPECT_EQ(columns.exit_code, 2);
  EXPECT_NE(columns.err.find("--columns does not go with it"), std::string::npos) << columns.err;
  EXPECT_TRUE(columns.out.empty());
}

}  // namespace
}  // namespace toptrace::app
